#include "tfadAtomicFile.h"

#include <fcntl.h>
#include <stdio.h> // renameat2
#include <signal.h>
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

/** Removes the temporaries that killed runs (their process is gone) left for the same output:
 *  ".<stem>.part<pid>-<n><extension>" in `folder`. */
void
RemoveStaleTemporaries(const fs::path & folder, const std::string & stem, const std::string & extension)
{
  const std::string prefix = "." + stem + ".part";
  std::error_code   error;
  for (const auto & entry : fs::directory_iterator(folder.empty() ? fs::path(".") : folder, error))
  {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() + extension.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
    {
      continue;
    }
    const std::string tag = name.substr(prefix.size(), name.size() - prefix.size() - extension.size());
    const auto        dash = tag.find('-');
    if (dash == 0 || dash == std::string::npos || dash > 9 || tag.find_first_not_of("0123456789-") != std::string::npos)
    {
      continue;
    }
    const long pid = std::stol(tag.substr(0, dash));
    if (pid != long(::getpid()) && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH)
    {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
    }
  }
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
  , m_Replaces(fs::exists(fs::symlink_status(m_FinalPath)))
{
  static std::atomic<unsigned> counter{ 0 };
  const fs::path    target(m_FinalPath);
  const std::string extension = Extension(target);
  const std::string name = target.filename().string();
  const std::string stem = name.substr(0, name.size() - extension.size());
  RemoveStaleTemporaries(target.parent_path(), stem, extension);
  m_TemporaryPath = (target.parent_path() / ("." + stem + ".part" + std::to_string(::getpid()) + "-" +
                                             std::to_string(counter++) + extension))
                      .string();
}

AtomicFile::~AtomicFile()
{
  if (!m_Committed)
  {
    std::error_code ignored;
    fs::remove_all(m_TemporaryPath, ignored);
  }
}

void
AtomicFile::Commit()
{
  if (!fs::exists(m_TemporaryPath))
  {
    throw std::runtime_error(m_FinalPath + ": nothing was written");
  }
  if (fs::is_directory(m_TemporaryPath))
  {
    for (const auto & entry : fs::directory_iterator(m_TemporaryPath))
    {
      SyncPath(entry.path().string(), O_RDONLY);
    }
    SyncPath(m_TemporaryPath, O_RDONLY | O_DIRECTORY);
  }
  else
  {
    SyncPath(m_TemporaryPath, O_RDONLY);
  }
  if (m_Replaces)
  {
    std::error_code error;
    fs::rename(m_TemporaryPath, m_FinalPath, error);
    if (error)
    {
      throw std::runtime_error(m_FinalPath + ": cannot move the finished file into place (" + error.message() + ")");
    }
  }
  else
  {
    MoveIntoNewPlace();
  }
  m_Committed = true;
  const fs::path folder = fs::path(m_FinalPath).parent_path();
  SyncPath(folder.empty() ? "." : folder.string(), O_RDONLY | O_DIRECTORY);
}

void
AtomicFile::MoveIntoNewPlace() const
{
  // The final path was new when writing began: it must still be, or another program (a second
  // tfad writing the same output) made it meanwhile, and neither may replace the other's.
  if (::renameat2(AT_FDCWD, m_TemporaryPath.c_str(), AT_FDCWD, m_FinalPath.c_str(), RENAME_NOREPLACE) == 0)
  {
    return;
  }
  int problem = errno;
  if (problem == EINVAL || problem == ENOSYS) // a file system without it: link, then drop the temporary
  {
    problem = fs::is_directory(m_TemporaryPath) ? ENOTSUP : (::link(m_TemporaryPath.c_str(), m_FinalPath.c_str()) == 0 ? 0 : errno);
    if (problem == 0)
    {
      ::unlink(m_TemporaryPath.c_str());
      return;
    }
    if (problem == ENOTSUP && !fs::exists(fs::symlink_status(m_FinalPath)) && ::rename(m_TemporaryPath.c_str(), m_FinalPath.c_str()) == 0)
    {
      return;
    }
  }
  if (problem == EEXIST)
  {
    throw std::runtime_error(m_FinalPath + ": appeared while this output was written (another program writing it?); "
                                           "neither replaces the other");
  }
  throw std::runtime_error(m_FinalPath + ": cannot move the finished file into place (" + std::strerror(problem) + ")");
}

void
RequireNewOrEmptyFolder(const std::string & path, const std::string & remedy)
{
  std::error_code error;
  if (std::filesystem::exists(path, error) &&
      (!std::filesystem::is_directory(path, error) || !std::filesystem::is_empty(path, error)))
  {
    throw std::runtime_error(path + ": exists and is not an empty folder; " + remedy);
  }
}

} // namespace tfad
