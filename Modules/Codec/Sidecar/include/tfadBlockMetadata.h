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

/** \brief What LOD selection knows of a block without decoding it (docs/Method.md, "Per-block meta-data").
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
  /** RMS of what the precision layers leave out of L8's ([0]) and L16's ([1]) coefficients when
   *  read at precision 0 and 1 (exact precision leaves nothing out). */
  std::array<std::array<float, kExactPrecision>, 2> layerErrorRms{};
  std::uint8_t                                 segmentCount = 0;
  std::array<HistogramSegment, kSegments> segments{};
  /** The mean stored value of each segment's voxels (EqualWidthHistogram's bins). */
  std::array<float, kSegments> centroids{};

  /** How the read states between L1 and L16 exact (kReadStates[1..kFullState - 1]) differ
   *  from the block: for each group of four segments, over the voxels whose values lie in it,
   *  the mean of (state - exact) stored values and their RMS about that mean. The mean of
   *  (L8, p) is taken to be L8's and that of (L16, p) to be 0 (the midpoint rule), so a record
   *  holds only their spreads. Fast's significance is made from it (docs/Lod.md, "Fast's
   *  meta-data"). */
  static constexpr std::size_t kErrorGroups = 3;
  static constexpr std::size_t ErrorGroupOf(std::size_t segment) { return segment / (kSegments / kErrorGroups); }
  static constexpr std::size_t kProfiledStates = kFullState - 1;
  struct StateError
  {
    std::array<float, kErrorGroups> mean{};
    std::array<float, kErrorGroups> spread{};
  };
  std::array<StateError, kProfiledStates> stateErrors{};
  /** Whether centroids and stateErrors are filled in: only by DescribeBlocksExactly, no
   *  format version stores them yet. */
  bool hasStateErrors = false;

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

/** \brief At most kSegments bins of equal width from the minimum to the maximum of `values`
 *  (one per value when the range is narrower), with their exact counts; empty bins kept.
 *
 * Equal widths need no boundaries in a file: the compact meta-data record (format version 2)
 * stores only a 4-bit height per bin.
 */
std::vector<HistogramSegment> EqualWidthHistogram(const std::int16_t * values, std::size_t count);

/** Bins of EqualWidthHistogram for a range: their count and width. */
struct EqualWidthBins
{
  std::size_t count;
  std::int32_t width;
};
EqualWidthBins EqualWidthBinsOf(std::int32_t minimum, std::int32_t maximum);

/** Which histogram DescribeValues makes: the paper's (exact meta-data) or the file's. */
enum class HistogramKind
{
  Simplified, ///< SimplifiedHistogram
  EqualWidth  ///< EqualWidthHistogram
};

/** Minimum, maximum, average and the histogram of `values`; rms is left to the caller. */
BlockMetadata DescribeValues(const std::int16_t * values, std::size_t count,
                             HistogramKind histogram = HistogramKind::Simplified);

} // namespace tfad

#endif
