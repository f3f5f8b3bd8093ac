#ifndef tfadFuzzSupport_h
#define tfadFuzzSupport_h

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <string>

namespace tfad::fuzz
{
/** An in-memory file (memfd) holding some bytes, reachable by path for the file-based reader. */
class MemoryFile
{
public:
  MemoryFile()
    : m_Fd(::memfd_create("tfad-fuzz", 0))
  {}
  ~MemoryFile() { ::close(m_Fd); }
  MemoryFile(const MemoryFile &) = delete;
  MemoryFile & operator=(const MemoryFile &) = delete;

  /** Replaces the contents; returns false if the bytes could not be written. */
  bool Assign(const std::uint8_t * data, std::size_t size)
  {
    if (::ftruncate(m_Fd, 0) != 0)
    {
      return false;
    }
    std::size_t done = 0;
    while (done < size)
    {
      const ssize_t n = ::pwrite(m_Fd, data + done, size - done, static_cast<off_t>(done));
      if (n <= 0)
      {
        return false;
      }
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  std::string Path() const { return "/proc/self/fd/" + std::to_string(m_Fd); }

private:
  int m_Fd;
};

} // namespace tfad::fuzz

#endif
