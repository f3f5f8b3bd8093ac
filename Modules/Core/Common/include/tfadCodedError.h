#ifndef tfadCodedError_h
#define tfadCodedError_h

#include <stdexcept>
#include <string>

namespace tfad
{
/** \class CodedError
 * \brief An exception with a code a caller can test, beside the message a person reads.
 *
 * Each module that rejects input names its codes (DicomErrorCode, SceneErrorCode,
 * TransferFunctionErrorCode; the codec has CodecError, with the section it concerns). The
 * message says what went wrong and where; the code says which kind of failure it is, so that
 * callers and tests need not parse the text.
 */
template <typename TCode>
class CodedError : public std::runtime_error
{
public:
  CodedError(TCode code, const std::string & message)
    : std::runtime_error(message)
    , m_Code(code)
  {}

  TCode Code() const { return m_Code; }

  /** The same failure with "<context>: " before its message (the file, the field). */
  CodedError In(const std::string & context) const { return CodedError(m_Code, context + ": " + what()); }

private:
  TCode m_Code;
};

} // namespace tfad

#endif
