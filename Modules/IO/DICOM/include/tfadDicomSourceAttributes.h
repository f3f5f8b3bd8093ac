#ifndef tfadDicomSourceAttributes_h
#define tfadDicomSourceAttributes_h

#include "tfadDicomError.h"
#include <cstdint>
#include <string>
#include <vector>

class DcmDataset;

namespace tfad
{
/** \brief What a series' first file says about the patient, the study, the series, its frame of
 *  reference and the equipment (the tags of docs/SidecarFormat.md, "attributes"), for a sidecar
 *  to keep and a decompressed series to carry again.
 *
 * A DICOM data set in explicit VR little endian holding those of the tags the file has, and a
 * ReferencedInstanceSequence of the series' slices (`instanceUIDs`, in stack order, with the
 * file's SOP class) for a derived series' Source Image Sequence; the pixel data and other
 * per-slice attributes are not among them. Throws DicomError naming the file if it
 * cannot be read.
 */
std::vector<std::uint8_t> CaptureSourceAttributes(const std::string & file, const std::vector<std::string> & instanceUIDs);

/** A slice of the source series, as Source Image Sequence refers to it. */
struct SourceInstance
{
  std::string sopClassUID;
  std::string sopInstanceUID;
};

/** The slices CaptureSourceAttributes listed, in stack order; removes their sequence from `dataset`. */
std::vector<SourceInstance> TakeSourceInstances(DcmDataset & dataset);

/** \brief Parses what CaptureSourceAttributes made into `dataset` (inserted over what is there).
 *
 * Throws DicomError if the bytes are not such a data set.
 */
void ParseSourceAttributes(const std::vector<std::uint8_t> & bytes, DcmDataset & dataset);

} // namespace tfad

#endif
