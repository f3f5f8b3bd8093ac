#ifndef tfadBlockMetadata_h
#define tfadBlockMetadata_h

#include "tfadLevel.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tfad
{
/** One segment of a simplified histogram: the stored values low..high (inclusive), `count` voxels. */
struct HistogramSegment
{
  std::int32_t  low = 0;
  std::int32_t  high = 0;
  std::uint32_t count = 0;

  double Width() const { return double(high - low + 1); }
  /** The paper's segment height: the average count per value. */
  double Height() const { return double(count) / Width(); }
};

/** \brief What LOD selection knows of a block without decoding it (METHOD.md, "Per-block meta-data").
 *
 * Statistics cover the block's voxels inside the volume only, never the edge padding.
 */
struct BlockMetadata
{
  static constexpr std::size_t kSegments = 12;
  static constexpr int         kSegmentWidth = 10;

  std::int16_t minimum = 0;
  std::int16_t maximum = 0;
  float        average = 0;
  /** C_RMS(λ): RMS of the coefficients raising the block to λ, indexed by part (1..4 = L2..L16); [0] unused. */
  std::array<float, kReadLevelCount>           rms{};
  std::uint8_t                                 segmentCount = 0;
  std::array<HistogramSegment, kSegments> segments{};

  bool IsConstant() const { return minimum == maximum; }
};

/** \brief The 12-segment simplified histogram of some stored values.
 *
 * Segments of width 10 from the minimum (the last one may be narrower), then the adjacent
 * pair with the least height difference is merged, leftmost first on ties, until at most
 * `maxSegments` remain.
 */
std::vector<HistogramSegment> SimplifiedHistogram(const std::int16_t * values, std::size_t count,
                                                  std::size_t maxSegments = BlockMetadata::kSegments,
                                                  int segmentWidth = BlockMetadata::kSegmentWidth);

/** Minimum, maximum, average and histogram of `values`; rms is left to the caller. */
BlockMetadata DescribeValues(const std::int16_t * values, std::size_t count);

} // namespace tfad

#endif
