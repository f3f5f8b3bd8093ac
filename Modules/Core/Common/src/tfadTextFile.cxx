#include "tfadTextFile.h"

#include <fstream>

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
  // In chunks: memory follows the file (a TF is a few KB), never the bound.
  TextFile file;
  char     chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0)
  {
    file.text.append(chunk, std::size_t(in.gcount()));
    if (file.text.size() > most)
    {
      return { TextFile::Status::TooLarge, {} };
    }
  }
  return file;
}

} // namespace tfad
