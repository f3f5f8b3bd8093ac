#ifndef tfadTextFile_h
#define tfadTextFile_h

#include <cstddef>
#include <string>

namespace tfad
{
/** What ReadTextFile found. */
struct TextFile
{
  enum class Status
  {
    Read,
    CannotOpen,
    TooLarge ///< more than the bytes asked for (a wrong file, or /dev/zero): not read to its end
  };
  Status      status = Status::Read;
  std::string text;
};

/** The whole text of a small file (a TF, a scene, a preset list), reading at most `most`
 *  bytes, so that a wrong path never reads without bound. */
TextFile ReadTextFile(const std::string & path, std::size_t most);

/** The bound for the text files TFAD reads: far above any TF, scene or preset list. */
constexpr std::size_t kMostTextFileBytes = std::size_t(16) << 20;

} // namespace tfad

#endif
