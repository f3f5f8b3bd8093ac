#include "tfadTextFile.h"

#include <fstream>
#include <vector>

namespace tfad
{
TextFile
ReadTextFile(const std::string & path, std::size_t most)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return { TextFile::Status::CannotOpen, {} };
  }
  std::vector<char> buffer(most + 1);
  in.read(buffer.data(), std::streamsize(buffer.size()));
  const auto got = std::size_t(in.gcount());
  if (got > most)
  {
    return { TextFile::Status::TooLarge, {} };
  }
  return { TextFile::Status::Read, std::string(buffer.data(), got) };
}

} // namespace tfad
