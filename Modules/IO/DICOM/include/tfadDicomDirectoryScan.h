#ifndef tfadDicomDirectoryScan_h
#define tfadDicomDirectoryScan_h

#include "tfadDicomError.h"
#include "tfadStoredValueEncoding.h"
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tfad
{
/** \brief The attributes of one DICOM image file that series handling needs, read without its pixels. */
struct SliceHeader
{
  std::string                          path;
  std::string                          sopInstanceUID;
  std::string                          studyInstanceUID;
  std::string                          seriesInstanceUID;
  std::string                          seriesDescription;
  std::string                          modality;
  std::string                          photometricInterpretation;
  int                                  instanceNumber = 0;
  std::size_t                          rows = 0;
  std::size_t                          columns = 0;
  int                                  samplesPerPixel = 1;
  int                                  numberOfFrames = 1;
  std::optional<glm::dvec3>               imagePosition;
  std::optional<std::array<double, 6>> imageOrientation;
  std::optional<std::array<double, 2>> pixelSpacing; ///< DICOM order: between rows, between columns
  double                               sliceThickness = 0;
  StoredValueEncoding                  encoding;
  std::optional<double>                windowCenter;
  std::optional<double>                windowWidth;
  std::optional<double>                gantryTiltTag;
};

/** The image files of one SeriesInstanceUID. */
struct SeriesEntry
{
  std::string              seriesInstanceUID;
  std::vector<SliceHeader> slices;
};

/** \brief What a folder holds: its image series (most slices first) and a note for each file skipped. */
struct DirectoryScan
{
  std::string              path;
  std::vector<SeriesEntry> series;
  std::vector<std::string> notes;
  std::size_t              filesSeen = 0;
};

/** Scans a folder (not recursively) or a single file. Files that are not DICOM images are noted and
 *  skipped; throws DicomError if the path cannot be read or a DICOM file is truncated or damaged. */
DirectoryScan ScanDicomPath(const std::string & path);

/** \brief The series to read: the one with `seriesUID`, or if empty the one with the most slices.
 *
 * Throws DicomError with the reason when there is none (empty folder, no DICOM
 * images, unknown UID). `choiceNote` says which series was chosen and why when there were several.
 */
const SeriesEntry & SelectSeries(const DirectoryScan & scan, const std::string & seriesUID, std::string & choiceNote);

} // namespace tfad

#endif
