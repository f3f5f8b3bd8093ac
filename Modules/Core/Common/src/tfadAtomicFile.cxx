#include "tfadAtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace tfad
{
namespace
{
/** The extension ITK and users recognise a file by, double ones (.nii.gz) included. */
std::string
Extension(const fs::path & path)
{
  const std::string name = path.filename().string();
  for (const char * twoPart : { ".nii.gz", ".tar.gz" })
  {
    const std::string suffix = twoPart;
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    {
      return suffix;
    }
  }
  return path.extension().string();
}

void
SyncPath(const std::string & path, int flags)
{
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0)
  {
    throw std::runtime_error(path + ": cannot open to flush (" + std::strerror(errno) + ")");
  }
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0)
  {
    throw std::runtime_error(path + ": cannot flush to disk (" + std::strerror(errno) + ")");
  }
}
} // namespace

AtomicFile::AtomicFile(std::string finalPath)
  : m_FinalPath(std::move(finalPath))
{
  static std::atomic<unsigned> counter{ 0 };
  const fs::path    target(m_FinalPath);
  const std::string extension = Extension(target);
  const std::string name = target.filename().string();
  const std::string stem = name.substr(0, name.size() - extension.size());
  m_TemporaryPath = (target.parent_path() / ("." + stem + ".part" + std::to_string(::getpid()) + "-" +
                                             std::to_string(counter++) + extension))
                      .string();
}

AtomicFile::~AtomicFile()
{
  if (!m_Committed)
  {
    std::error_code ignored;
    fs::remove(m_TemporaryPath, ignored);
  }
}

void
AtomicFile::Commit()
{
  if (!fs::exists(m_TemporaryPath))
  {
    throw std::runtime_error(m_FinalPath + ": nothing was written");
  }
  SyncPath(m_TemporaryPath, O_RDONLY);
  std::error_code error;
  fs::rename(m_TemporaryPath, m_FinalPath, error);
  if (error)
  {
    throw std::runtime_error(m_FinalPath + ": cannot move the finished file into place (" + error.message() + ")");
  }
  m_Committed = true;
  const fs::path folder = fs::path(m_FinalPath).parent_path();
  SyncPath(folder.empty() ? "." : folder.string(), O_RDONLY | O_DIRECTORY);
}

} // namespace tfad
