#ifndef tfadDicomError_h
#define tfadDicomError_h

#include "tfadCodedError.h"

namespace tfad
{
/** What is wrong with DICOM input or output; every DicomError has one. The message names the
 *  file or folder and what in it (docs/DicomInput.md). */
enum class DicomErrorCode
{
  NotFound,           ///< no such file or folder
  Io,                 ///< a folder that cannot be listed, a file or folder that cannot be written
  NoImages,           ///< an empty folder, or no DICOM images in it
  NoSuchSeries,       ///< no series with the UID asked for
  Damaged,            ///< a truncated or damaged file, pixel data that cannot be decoded or does not match the header
  BadAttribute,       ///< an attribute missing or with a value that cannot be right (orientation, spacing, bits)
  Unsupported,        ///< valid DICOM that TFAD does not read: colour, multi-frame, per-slice rescale, beyond int16
  InconsistentSeries, ///< slices that do not make one volume: sizes, orientations, positions, tilt, too few
  InvalidArgument     ///< a series to write that DICOM cannot hold
};
using DicomError = CodedError<DicomErrorCode>;

} // namespace tfad

#endif
