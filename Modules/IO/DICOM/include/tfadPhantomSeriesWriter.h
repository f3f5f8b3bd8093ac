#ifndef tfadPhantomSeriesWriter_h
#define tfadPhantomSeriesWriter_h

#include "tfadDicomSeriesWriter.h"
#include "tfadImageGeometry.h"
#include "tfadPhantom.h"
#include "tfadProgress.h"

#include <optional>

namespace tfad
{
/** \brief How to scan a phantom: size, noise, and the awkward variants tests need. */
struct PhantomSeriesOptions
{
  std::array<std::size_t, 3> size{ 0, 0, 0 }; ///< voxels; 0 takes the phantom's default
  std::uint64_t              seed = 1;
  double                     noiseSigma = 15;  ///< HU
  double                     tiltDegrees = 0;  ///< gantry tilt about the x axis
  std::optional<std::size_t> gapSlice;         ///< this slice (0-based) is left out
  bool                       signedPadding = false; ///< signed 16-bit, padding -2000 outside a circular field of view
  ProgressCallback           progress;
};

/** \brief The slices of a phantom scan: grid and stored values of each, independent of any file. */
class PhantomScan
{
public:
  PhantomScan(const Phantom & phantom, const PhantomSeriesOptions & options);

  std::size_t               SliceCount() const { return m_Grids.size(); }
  const SliceGrid &         Grid(std::size_t k) const { return m_Grids[k]; }
  const StoredValueEncoding & Encoding() const { return m_Encoding; }
  /** Stored values of slice k (rows * columns), noise included. */
  std::vector<std::int16_t> RenderSlice(std::size_t k) const;
  /** The scan as one regular volume: its geometry (throws std::logic_error for a tilted scan). */
  ImageGeometry             VolumeGeometry() const;
  /** Every slice, one after another (x fastest), rendered on the options' threads. */
  std::vector<std::int16_t> RenderVolume() const;
  /** The attributes of a series of this scan (fresh UIDs are made when it is written). */
  SeriesAttributes          Attributes() const;

private:
  const Phantom &        m_Phantom;
  PhantomSeriesOptions   m_Options;
  StoredValueEncoding    m_Encoding;
  std::vector<SliceGrid> m_Grids;
  glm::dvec3                m_Spacing;
};

/** What WritePhantomSeries wrote. */
struct WrittenPhantomSeries
{
  SeriesAttributes           attributes;
  std::array<std::size_t, 3> size{ 0, 0, 0 }; ///< of the scan, the gap slice included
  std::size_t                slicesWritten = 0;
};

/** Writes the scan as a DICOM series into `directory` (the gap slice left out). */
WrittenPhantomSeries WritePhantomSeries(const Phantom & phantom, const PhantomSeriesOptions & options,
                                    const std::string & directory);

} // namespace tfad

#endif
