#include "tfadByteSource.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tfad
{
namespace
{
const char * const kTruncated = "the file ends early (truncated)";

class FileSource final : public ByteSource
{
public:
  explicit FileSource(const std::string & path)
    : m_Path(path)
    , m_File(::open(path.c_str(), O_RDONLY | O_CLOEXEC))
  {
    if (m_File < 0)
    {
      throw CodecError(CodecErrorCode::Io, path, "file", std::string("cannot open (") + std::strerror(errno) + ")");
    }
    struct stat info;
    if (::fstat(m_File, &info) != 0 || !S_ISREG(info.st_mode))
    {
      ::close(m_File);
      throw CodecError(CodecErrorCode::Io, path, "file", "not a regular file");
    }
    m_Size = static_cast<std::uint64_t>(info.st_size);
  }
  ~FileSource() override { ::close(m_File); }
  FileSource(const FileSource &) = delete;
  FileSource & operator=(const FileSource &) = delete;

  const std::string & Name() const override { return m_Path; }
  std::uint64_t       Size() const override { return m_Size; }
  /** A pread from the page cache costs about what copying 4 KiB does. */
  std::uint64_t       ReadThroughGap() const override { return 4096; }
  Failure             ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out) const override
  {
    std::size_t done = 0;
    while (done < length)
    {
      const ssize_t n = ::pread(m_File, out + done, length - done, static_cast<off_t>(offset + done));
      if (n < 0 && errno == EINTR)
      {
        continue;
      }
      if (n == 0)
      {
        return { CodecErrorCode::Truncated, kTruncated };
      }
      if (n < 0)
      {
        return { CodecErrorCode::Io, std::string("read failed: ") + std::strerror(errno) };
      }
      done += static_cast<std::size_t>(n);
    }
    return {};
  }

private:
  std::string   m_Path;
  int           m_File;
  std::uint64_t m_Size = 0;
};

class MemorySource final : public ByteSource
{
public:
  MemorySource(std::vector<std::uint8_t> bytes, std::string name)
    : m_Bytes(std::move(bytes))
    , m_Name(std::move(name))
  {}
  const std::string & Name() const override { return m_Name; }
  std::uint64_t       Size() const override { return m_Bytes.size(); }
  Failure             ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out) const override
  {
    if (offset > m_Bytes.size() || length > m_Bytes.size() - offset)
    {
      return { CodecErrorCode::Truncated, kTruncated };
    }
    if (length > 0) // memcpy from an empty vector's null data is undefined even for 0 bytes
    {
      std::memcpy(out, m_Bytes.data() + offset, length);
    }
    return {};
  }

private:
  std::vector<std::uint8_t> m_Bytes;
  std::string               m_Name;
};
} // namespace

std::unique_ptr<ByteSource>
OpenFileSource(const std::string & path)
{
  return std::make_unique<FileSource>(path);
}

std::unique_ptr<ByteSource>
MakeMemorySource(std::vector<std::uint8_t> bytes, std::string name)
{
  return std::make_unique<MemorySource>(std::move(bytes), std::move(name));
}

} // namespace tfad
