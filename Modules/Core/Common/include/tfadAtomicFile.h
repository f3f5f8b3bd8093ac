#ifndef tfadAtomicFile_h
#define tfadAtomicFile_h

#include <string>

namespace tfad
{
/** \brief An output file that appears complete or not at all.
 *
 * Write to TemporaryPath() (same folder, same extension, so format detection by name still
 * works), then Commit(): the data is flushed to disk and renamed over the final path. If
 * Commit() is never reached, the destructor removes the temporary file and any existing
 * file at the final path is left untouched.
 */
class AtomicFile
{
public:
  explicit AtomicFile(std::string finalPath);
  ~AtomicFile();
  AtomicFile(const AtomicFile &) = delete;
  AtomicFile & operator=(const AtomicFile &) = delete;

  const std::string & TemporaryPath() const { return m_TemporaryPath; }
  /** fsync and rename; throws std::runtime_error naming the file if either fails. */
  void Commit();

private:
  std::string m_FinalPath;
  std::string m_TemporaryPath;
  bool        m_Committed = false;
};

} // namespace tfad

#endif
