#ifndef tfadDicomSeriesWriter_h
#define tfadDicomSeriesWriter_h

#include "tfadAtomicFile.h"
#include "tfadDicomSourceAttributes.h"
#include "tfadSliceGrid.h"
#include "tfadStoredValueEncoding.h"

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

class DcmDataset;

namespace tfad
{
/** \brief What every slice of a written series shares: identity, encoding, display. */
struct SeriesAttributes
{
  StoredValueEncoding   encoding;
  std::string           modality = "CT";
  std::string           patientName = "TFAD^Phantom";
  std::string           patientID = "TFAD0001";
  std::string           studyDescription = "TFAD synthetic CT";
  std::string           seriesDescription;
  std::string           studyInstanceUID;  ///< empty: a fresh one
  std::string           seriesInstanceUID; ///< empty: a fresh one
  int                   seriesNumber = 1;
  double                sliceThickness = 1.0;
  std::optional<double> gantryTiltTag;     ///< GantryDetectorTilt, informative only
  std::optional<double> windowCenter;
  std::optional<double> windowWidth;
  /** The source series' attributes (CaptureSourceAttributes): its patient, study, frame of
   *  reference and equipment replace the fields above; its SeriesInstanceUID never becomes this
   *  series' (a new series always gets a new UID) but is named as the source. Empty: none. */
  std::vector<std::uint8_t> sourceAttributes;
  /** Not the source's pixels as acquired (resampled, reduced, lossy): ImageType DERIVED\SECONDARY,
   *  a DerivationDescription saying this, and a Source Image Sequence naming the source slice
   *  nearest along the stack (of `sliceCount` slices written). */
  std::optional<std::string> derivation;
  std::size_t                sliceCount = 0;
};

/** \brief Writes a CT series slice by slice with DCMTK (CT Image Storage, explicit little endian).
 *
 * WriteSlice may be called from several threads. The slices go into a hidden folder beside
 * `directory` that Commit() renames to it, so the series appears whole or not at all: a failed
 * run removes it, a killed one leaves it hidden (and the next writer of the same folder removes it).
 */
class DicomSeriesWriter
{
public:
  /** `directory` must not exist or be an empty folder; throws std::runtime_error otherwise. */
  DicomSeriesWriter(std::string directory, SeriesAttributes attributes);
  DicomSeriesWriter(const DicomSeriesWriter &) = delete;
  DicomSeriesWriter & operator=(const DicomSeriesWriter &) = delete;

  /** Writes slice `instanceNumber` (1-based) with its grid; `stored` holds rows * columns values. */
  void WriteSlice(int instanceNumber, const SliceGrid & grid, const std::int16_t * stored);
  void Commit();

  const SeriesAttributes & Attributes() const { return m_Attributes; }

private:
  /** Refuses a stored value outside what Bits Stored holds (padding aside). */
  void RequireStoredRange(int instanceNumber, const std::int16_t * stored, std::size_t count) const;
  /** Patient, study, series, equipment and frame of reference, with the CT IOD's type 2 placeholders. */
  void PutIdentity(DcmDataset & ds, const char * date, const char * time) const;
  /** Image plane, image pixel, rescale and window. */
  void PutImage(DcmDataset & ds, int instanceNumber, const SliceGrid & grid) const;
  /** The source's patient, study and equipment over the placeholders; this series stays itself. */
  void PutSourceAttributes(DcmDataset & ds) const;
  /** DerivationDescription and the Source Image Sequence of the nearest source slice. */
  void PutDerivation(DcmDataset & ds, int instanceNumber) const;

  std::string      m_Directory;
  AtomicFile       m_Folder;
  SeriesAttributes m_Attributes;
  std::string      m_FrameOfReferenceUID;
  std::string      m_SourceSeriesUID;
  std::vector<SourceInstance> m_SourceInstances;
  std::mutex       m_Mutex;
};

} // namespace tfad

#endif
