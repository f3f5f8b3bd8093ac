#ifndef tfadTransferFunctionError_h
#define tfadTransferFunctionError_h

#include "tfadCodedError.h"

namespace tfad
{
/** What is wrong with a transfer function or its file; every TransferFunctionError has one. */
enum class TransferFunctionErrorCode
{
  Io,          ///< the file cannot be read
  Syntax,      ///< not JSON
  Shape,       ///< a field missing, of the wrong type, or a point or list of the wrong shape
  OutOfRange,  ///< a colour, opacity or shading coefficient outside its range, or no points
  UnknownName  ///< no such Slicer preset, colour space or compositing
};
using TransferFunctionError = CodedError<TransferFunctionErrorCode>;

} // namespace tfad

#endif
