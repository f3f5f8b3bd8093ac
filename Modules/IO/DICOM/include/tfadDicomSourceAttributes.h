#ifndef tfadDicomSourceAttributes_h
#define tfadDicomSourceAttributes_h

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
 * A DICOM data set in explicit VR little endian holding those of the tags the file has; the
 * pixel data and per-slice attributes are not among them. Throws std::runtime_error naming
 * the file if it cannot be read.
 */
std::vector<std::uint8_t> CaptureSourceAttributes(const std::string & file);

/** \brief Parses what CaptureSourceAttributes made into `dataset` (inserted over what is there).
 *
 * Throws std::runtime_error if the bytes are not such a data set.
 */
void ParseSourceAttributes(const std::vector<std::uint8_t> & bytes, DcmDataset & dataset);

} // namespace tfad

#endif
