#ifndef tfadAtomicFile_h
#define tfadAtomicFile_h

#include <string>

namespace tfad
{
/** \brief An output file (or folder of files) that appears complete or not at all.
 *
 * Write to TemporaryPath() (same folder, same extension, so format detection by name still
 * works; create it as a folder for a DICOM series), then Commit(): the data is flushed to
 * disk and renamed over the final path: replacing the file that was there when the AtomicFile
 * was made, or, if there was none, only while there still is none (two programs writing the
 * same new output: the second fails, neither replaces the other). If Commit() is never reached, the destructor removes
 * the temporary and any existing file at the final path is left untouched. Temporaries are
 * named ".<stem>.part<pid>-<n><extension>"; those a killed run left for the same output (their
 * process is gone) are removed when the next one is made.
 */
class AtomicFile
{
public:
  explicit AtomicFile(std::string finalPath);
  ~AtomicFile();
  AtomicFile(const AtomicFile &) = delete;
  AtomicFile & operator=(const AtomicFile &) = delete;

  const std::string & FinalPath() const { return m_FinalPath; }
  const std::string & TemporaryPath() const { return m_TemporaryPath; }
  /** fsync and rename; throws std::runtime_error naming the file if either fails. */
  void Commit();

private:
  /** The rename for an output that was new: fails if the final path exists now. */
  void MoveIntoNewPlace() const;

  std::string m_FinalPath;
  bool        m_Replaces; ///< the final path existed when writing began
  std::string m_TemporaryPath;
  bool        m_Committed = false;
};

/** Throws std::runtime_error unless `path` is new or an empty folder: outputs made of many
 *  files (a DICOM series, a report) never mix with what a folder holds. `remedy` ends the message. */
void RequireNewOrEmptyFolder(const std::string & path,
                             const std::string & remedy = "choose a new one (tfad never writes into or deletes a folder "
                                                          "that holds files)");

} // namespace tfad

#endif
