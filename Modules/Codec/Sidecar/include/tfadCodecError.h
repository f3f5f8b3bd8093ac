#ifndef tfadCodecError_h
#define tfadCodecError_h

#include <stdexcept>
#include <string>

namespace tfad
{
/** What went wrong inside the codec; every failure has one. */
enum class CodecErrorCode
{
  Io,                 ///< the file cannot be opened, read or written
  Truncated,          ///< a section or part ends past the end of the file
  BadMagic,           ///< not a .tfad file
  UnsupportedVersion, ///< written by a newer format version
  Checksum,           ///< a CRC-32C does not match
  Corrupt,            ///< a length, count or code that cannot be right
  InvalidArgument     ///< the caller asked for something the file cannot give
};

/** \brief The codec's exception: a code, the section it concerns, and a message naming both.
 *
 * what() reads "<file>: <section>: <problem>".
 */
class CodecError : public std::runtime_error
{
public:
  CodecError(CodecErrorCode code, const std::string & file, const std::string & section, const std::string & problem)
    : std::runtime_error(file + ": " + section + ": " + problem)
    , m_Code(code)
    , m_Section(section)
  {}

  CodecErrorCode      Code() const { return m_Code; }
  const std::string & Section() const { return m_Section; }

private:
  CodecErrorCode m_Code;
  std::string    m_Section;
};

} // namespace tfad

#endif
