#ifndef tfadSliceStack_h
#define tfadSliceStack_h

#include "tfadDicomError.h"
#include "tfadImageGeometry.h"
#include "tfadVolume.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tfad
{
/** Scanners tilt the gantry by at most 30 degrees; a larger measured tilt means positions that
 *  are wrong (or a series that is not an axial stack), and resampling it would take a grid far
 *  larger than the slices. */
constexpr double kMaximumTiltDegrees = 45;
/** A resampled grid as large as the sidecar format allows per side. */
constexpr std::size_t kMaximumResampledSide = 65535;

/** \brief Where the slices of a series lie, measured from their ImagePositionPatient alone.
 *
 * The slice normal is row x column of ImageOrientationPatient. Slices are ordered by their
 * height along it. A series is tilted when the positions step sideways within the slice
 * plane (gantry tilt); it is non-uniform when the heights do not step evenly (missing or
 * irregular slices). The GantryDetectorTilt tag is never used.
 */
struct SliceStackGeometry
{
  glm::dvec3                            rowAxis{ 1, 0, 0 };
  glm::dvec3                            columnAxis{ 0, 1, 0 };
  glm::dvec3                            normal{ 0, 0, 1 };
  double                             columnSpacing = 1;
  double                             rowSpacing = 1;
  std::size_t                        columns = 0;
  std::size_t                        rows = 0;
  std::vector<std::size_t>           order;   ///< input index of each slice, by height
  std::vector<double>                heights; ///< height of each ordered slice, relative to the first
  std::vector<std::array<double, 2>> offsets; ///< in-plane shift of each ordered slice (along row, column axis), mm
  double                             sliceSpacing = 1;   ///< median height step
  double                             largestDeviation = 0; ///< largest |step - sliceSpacing|, mm
  std::size_t                        deviationAt = 0;      ///< the ordered slice after that step
  double                             tiltDegrees = 0;      ///< angle between the mean step and the normal
  glm::dvec3                            firstPosition{ 0, 0, 0 };

  bool IsTilted() const;
  bool IsUniform() const;
  /** The grid of the stack as it stands (slice 0 at the origin), valid when neither tilted nor non-uniform. */
  ImageGeometry NativeGeometry() const;
  /** One line describing a non-uniform spacing, for warnings and errors. */
  std::string DescribeSpacing() const;
};

/** Measures a stack; throws DicomError if two slices share a position, axes are degenerate,
 *  a position is not finite or the tilt exceeds kMaximumTiltDegrees. */
SliceStackGeometry AnalyzeSliceStack(const std::vector<glm::dvec3> & positions, const glm::dvec3 & rowAxis,
                                     const glm::dvec3 & columnAxis, double columnSpacing, double rowSpacing,
                                     std::size_t columns, std::size_t rows);

/** \brief Resamples a tilted or unevenly spaced stack onto the orthogonal grid of its slice planes.
 *
 * The output axes are (row, column, normal) with the in-plane spacings and the median slice
 * spacing. In-plane it covers every slice after its sideways shift; between slices it
 * interpolates linearly along the normal. Each input pixel keeps its physical position.
 * `slices[k]` holds ordered slice k (rows * columns stored values). Pixels equal to `padding`
 * are no data, as points outside the slices are: a point where data make less than half the
 * interpolation weight gets `fill` (the padding value, if there is one), others the weighted
 * mean of the data alone, so padding never blends with tissue. Throws DicomError before allocating a grid larger than
 * kMaximumResampledSide per side or the memory limit (tfadMemoryLimit.h).
 */
Volume<std::int16_t> ResampleSliceStack(const SliceStackGeometry & stack, const std::vector<const std::int16_t *> & slices,
                                        std::int16_t fill, std::optional<std::int16_t> padding = std::nullopt);

} // namespace tfad

#endif
