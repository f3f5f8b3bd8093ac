#ifndef tfadDicomVolumeReader_h
#define tfadDicomVolumeReader_h

#include "tfadDicomError.h"
#include "tfadDicomDirectoryScan.h"
#include "tfadImageGeometry.h"
#include "tfadProgress.h"
#include "tfadSliceStack.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tfad
{
/** \brief What a series says about itself besides its pixels. */
struct SeriesMetadata
{
  std::string           seriesInstanceUID;
  std::string           studyInstanceUID;
  std::string           seriesDescription;
  std::string           modality;
  StoredValueEncoding   encoding;
  std::optional<double> windowCenter;
  std::optional<double> windowWidth;
  std::optional<double> gantryTiltTag; ///< as the file says; geometry never uses it
  std::size_t           fileCount = 0;
  std::vector<std::uint8_t> sourceAttributes; ///< the first file's (CaptureSourceAttributes)
};

struct DicomReadOptions
{
  std::string      seriesUID;       ///< empty: the series with the most slices
  bool             strict = false;  ///< refuse non-uniform spacing instead of resampling
  std::size_t      minimumSlices = 2;
  ProgressCallback progress;
};

/** \brief A series read into stored values on an orthogonal grid, with what was done to get there. */
struct DicomVolume
{
  ImageGeometry            geometry; ///< of the voxels given to the allocator
  SeriesMetadata           metadata;
  SliceStackGeometry       stack;  ///< the slices as the files place them
  bool                     resampled = false;
  int                      minimumValue = 0; ///< stored values
  int                      maximumValue = 0;
  std::vector<std::string> notes;    ///< skipped files, which series was chosen
  std::vector<std::string> warnings; ///< geometry corrections
};

/** Where the voxels go: returns room for geometry.VoxelCount() values (x fastest), which the
 *  caller owns; called once, after every check that needs no pixels. */
using VolumeAllocator = std::function<std::int16_t *(const ImageGeometry & geometry)>;

/** \brief Reads a DICOM series (a folder, or a single file) into stored values, without ITK.
 *
 * Pixels are decoded by GDCM slice by slice (in parallel) straight into the allocated voxels:
 * stored values as the files hold them, masked to Bits Stored and sign-extended, never
 * rescaled, so they survive exactly and the volume is held once (twice only while a tilted
 * or unevenly spaced stack is resampled). Geometry comes from
 * ImagePositionPatient and ImageOrientationPatient: tilted stacks are resampled onto the
 * orthogonal grid of their slice planes, and unevenly spaced ones to their median spacing
 * (or refused when `strict`), each with a warning. Throws DicomError with a message
 * naming the file or folder and the problem. ReadDicomSeries (tfadDicomSeriesReader.h) is the
 * same into an ITK image.
 */
DicomVolume ReadDicomVolume(const std::string & path, const DicomReadOptions & options, const VolumeAllocator & allocate);

/** "DCMTK 3.6.7, GDCM 3.0.21": the libraries that read and write DICOM here. */
std::string DicomLibraryVersions();

} // namespace tfad

#endif
