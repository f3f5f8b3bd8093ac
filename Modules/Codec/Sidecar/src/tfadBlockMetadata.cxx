#include "tfadBlockMetadata.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace tfad
{
namespace
{
/** Merges the adjacent pair of the least height difference until `maxSegments` remain. */
std::vector<HistogramSegment>
MergeSegments(std::vector<HistogramSegment> segments, std::size_t maxSegments)
{
  const std::size_t bins = segments.size();
  // Merge with a heap of adjacent pairs and a linked list of live segments. A heap entry is
  // stale once either side has changed (its version moved on).
  std::vector<std::size_t> next(bins), previous(bins), version(bins, 0);
  for (std::size_t b = 0; b < bins; ++b)
  {
    next[b] = b + 1;
    previous[b] = b - 1; // wraps for b = 0; never read there
  }
  struct Pair
  {
    double      difference;
    std::size_t left;
    std::size_t leftVersion;
    std::size_t rightVersion;
  };
  const auto later = [](const Pair & a, const Pair & b) {
    return a.difference != b.difference ? a.difference > b.difference : a.left > b.left;
  };
  std::priority_queue<Pair, std::vector<Pair>, decltype(later)> heap(later);
  const auto push = [&](std::size_t left) {
    const std::size_t right = next[left];
    heap.push({ std::abs(segments[left].Height() - segments[right].Height()), left, version[left], version[right] });
  };
  for (std::size_t b = 0; b + 1 < bins; ++b)
  {
    push(b);
  }
  std::size_t live = bins;
  while (live > maxSegments)
  {
    const Pair pair = heap.top();
    heap.pop();
    const std::size_t left = pair.left, right = next[left];
    if (right >= bins || pair.leftVersion != version[left] || pair.rightVersion != version[right])
    {
      continue;
    }
    segments[left].high = segments[right].high;
    segments[left].count += segments[right].count;
    ++version[left];
    version[right] = std::size_t(-1); // dead
    next[left] = next[right];
    if (next[left] < bins)
    {
      previous[next[left]] = left;
      push(left);
    }
    if (left > 0)
    {
      push(previous[left]);
    }
    --live;
  }
  std::vector<HistogramSegment> merged;
  for (std::size_t b = 0; b < bins; b = next[b])
  {
    merged.push_back(segments[b]);
  }
  return merged;
}
} // namespace

std::vector<HistogramSegment>
SimplifiedHistogram(const std::int16_t * values, std::size_t count, std::size_t maxSegments, int segmentWidth)
{
  if (count == 0)
  {
    return {};
  }
  const auto [lowest, highest] = std::minmax_element(values, values + count);
  const int  minimum = *lowest, maximum = *highest;
  const auto bins = static_cast<std::size_t>((maximum - minimum) / segmentWidth + 1);
  std::vector<HistogramSegment> segments(bins);
  for (std::size_t b = 0; b < bins; ++b)
  {
    segments[b].low = minimum + int(b) * segmentWidth;
    segments[b].high = std::min(maximum, segments[b].low + segmentWidth - 1);
  }
  for (std::size_t n = 0; n < count; ++n)
  {
    ++segments[static_cast<std::size_t>((values[n] - minimum) / segmentWidth)].count;
  }
  if (bins <= maxSegments)
  {
    return segments;
  }

  return MergeSegments(std::move(segments), maxSegments);
}

EqualWidthBins
EqualWidthBinsOf(std::int32_t minimum, std::int32_t maximum)
{
  const std::int32_t values = maximum - minimum + 1;
  const auto         most = static_cast<std::int32_t>(BlockMetadata::kSegments);
  const std::int32_t width = (values + most - 1) / most;
  return { static_cast<std::size_t>((values + width - 1) / width), width };
}

namespace
{
std::vector<HistogramSegment>
EqualWidthHistogram(const std::int16_t * values, std::size_t count, std::int32_t minimum, std::int32_t maximum)
{
  const EqualWidthBins          bins = EqualWidthBinsOf(minimum, maximum);
  std::vector<HistogramSegment> segments(bins.count);
  for (std::size_t k = 0; k < bins.count; ++k)
  {
    segments[k].low = minimum + std::int32_t(k) * bins.width;
    segments[k].high = std::min<std::int32_t>(maximum, segments[k].low + bins.width - 1);
  }
  // (v - minimum) / width by a multiplication: exact for 16-bit offsets, whose product with
  // the reciprocal's rounding error (< width) stays below 2^32.
  const std::uint64_t reciprocal = ((std::uint64_t(1) << 32) + std::uint64_t(bins.width) - 1) / std::uint64_t(bins.width);
  std::array<std::uint32_t, BlockMetadata::kSegments> counts{};
  for (std::size_t n = 0; n < count; ++n)
  {
    ++counts[(std::uint64_t(values[n] - minimum) * reciprocal) >> 32];
  }
  for (std::size_t k = 0; k < bins.count; ++k)
  {
    segments[k].count = counts[k];
  }
  return segments;
}
} // namespace

std::vector<HistogramSegment>
EqualWidthHistogram(const std::int16_t * values, std::size_t count)
{
  if (count == 0)
  {
    throw std::invalid_argument("a histogram needs at least one value");
  }
  const auto [lowest, highest] = std::minmax_element(values, values + count);
  return EqualWidthHistogram(values, count, *lowest, *highest);
}

BlockMetadata
DescribeValues(const std::int16_t * values, std::size_t count, HistogramKind histogram)
{
  if (count == 0)
  {
    throw std::invalid_argument("a block needs at least one voxel to describe");
  }
  BlockMetadata metadata;
  const auto [lowest, highest] = std::minmax_element(values, values + count);
  metadata.minimum = *lowest;
  metadata.maximum = *highest;
  const std::int64_t sum = std::accumulate(values, values + count, std::int64_t(0));
  metadata.average = static_cast<float>(double(sum) / double(count));
  const std::vector<HistogramSegment> segments = histogram == HistogramKind::EqualWidth
                                                   ? EqualWidthHistogram(values, count, *lowest, *highest)
                                                   : SimplifiedHistogram(values, count);
  metadata.segmentCount = static_cast<std::uint8_t>(segments.size());
  std::copy(segments.begin(), segments.end(), metadata.segments.begin());
  return metadata;
}

} // namespace tfad
