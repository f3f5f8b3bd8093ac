#ifndef tfadDicomSeriesWriter_h
#define tfadDicomSeriesWriter_h

#include "tfadSliceGrid.h"
#include "tfadStoredValueEncoding.h"

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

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
};

/** \brief Writes a CT series slice by slice with DCMTK (CT Image Storage, explicit little endian).
 *
 * WriteSlice may be called from several threads. Each file is written under a temporary
 * name and renamed when complete. Unless Commit() is called, the destructor removes every
 * file this writer wrote, so a failed run leaves no partial series behind.
 */
class DicomSeriesWriter
{
public:
  /** Creates `directory` if needed; throws std::runtime_error if it cannot. */
  DicomSeriesWriter(std::string directory, SeriesAttributes attributes);
  ~DicomSeriesWriter();
  DicomSeriesWriter(const DicomSeriesWriter &) = delete;
  DicomSeriesWriter & operator=(const DicomSeriesWriter &) = delete;

  /** Writes slice `instanceNumber` (1-based) with its grid; `stored` holds rows * columns values. */
  void WriteSlice(int instanceNumber, const SliceGrid & grid, const std::int16_t * stored);
  void Commit();

  const SeriesAttributes & Attributes() const { return m_Attributes; }

private:
  std::string              m_Directory;
  SeriesAttributes         m_Attributes;
  std::string              m_FrameOfReferenceUID;
  std::mutex               m_Mutex;
  std::vector<std::string> m_Written;
  bool                     m_Committed = false;
};

} // namespace tfad

#endif
