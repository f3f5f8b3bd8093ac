#ifndef tfadVolumeInput_h
#define tfadVolumeInput_h

#include "tfadDicomSeriesReader.h"
#include "tfadSidecarWriter.h"

#include <string>
#include <vector>

namespace tfad::cli
{
/** Options for reading a DICOM series, shared by the commands that read one. */
struct SeriesOptions
{
  std::string series;
  bool        strict = false;
};

/** A volume of stored values with its description, from a DICOM folder/file or an ITK image file. */
struct InputVolume
{
  StoredImage::Pointer     image;
  StoredValueEncoding      encoding;
  std::string              modality;
  std::string              seriesInstanceUID;
  std::vector<std::string> warnings;
  bool                     resampled = false; ///< a tilted or unevenly spaced series, not the slices as stored
  std::vector<std::uint8_t> sourceAttributes;  ///< a DICOM series' patient, study and series attributes
};

/** What a sidecar of the input records besides its voxels. */
VolumeDescription DescribeInput(const InputVolume & input);

/** True for the image-file extensions ITK reads for us (.nrrd, .nhdr, .mha, .mhd, .nii, .nii.gz). */
bool IsImageFile(const std::string & path);

/** Reads `path` (DICOM folder or file, or an image file of int16-representable values). */
InputVolume ReadInputVolume(const std::string & path, const SeriesOptions & options,
                            const ProgressCallback & progress);

} // namespace tfad::cli

#endif
