#include "tfadSignificance.h"

#include <algorithm>
#include <cmath>

namespace tfad
{
namespace
{

/** Calls visit(n) for every voxel index of the block inside the volume. */
template <typename TVisit>
void
ForValidVoxels(const std::array<std::size_t, 3> & valid, TVisit && visit)
{
  for (std::size_t z = 0; z < valid[2]; ++z)
    for (std::size_t y = 0; y < valid[1]; ++y)
      for (std::size_t x = 0; x < valid[0]; ++x)
        visit((z * kBlockSide + y) * kBlockSide + x);
}

/** θ of the density exp(θ t) on [0, 1] whose mean is `mean` (in (0, 1)): the density of most
 *  entropy with that mean. Its mean 1 / (1 - e^-θ) - 1 / θ rises with θ; inverted by a table
 *  over θ = sinh(s), s evenly spaced, searched only between the entries that bound the mean's
 *  1/1024 of [0, 1] and its neighbours (the same entry as a search of all, in fewer steps). */
double
ExponentialRateOfMean(double mean)
{
  constexpr std::size_t kEntries = 2049, kBuckets = 1024;
  constexpr double      kLargest = 5000;
  static const auto     table = [] {
    std::array<std::array<double, 2>, kEntries> t{}; // (mean, θ), means rising
    const double                                reach = std::asinh(kLargest);
    for (std::size_t i = 0; i < kEntries; ++i)
    {
      const double theta = std::sinh(-reach + 2 * reach * double(i) / double(kEntries - 1));
      t[i] = { std::abs(theta) < 1e-6 ? 0.5 + theta / 12 : 1 / (1 - std::exp(-theta)) - 1 / theta, theta };
    }
    return t;
  }();
  const auto below = [](const auto & e, double m) { return e[0] < m; };
  static const auto firstAtOrAbove = [&] { // of each bucket's lower end, and 1's
    std::array<std::size_t, kBuckets + 1> first{};
    for (std::size_t j = 0; j <= kBuckets; ++j)
    {
      first[j] = std::size_t(std::lower_bound(table.begin(), table.end(), double(j) / kBuckets, below) - table.begin());
    }
    return first;
  }();
  const std::size_t bucket = std::min(kBuckets - 1, std::size_t(std::clamp(mean, 0.0, 1.0) * kBuckets));
  const auto        upper = std::lower_bound(table.begin() + firstAtOrAbove[bucket == 0 ? 0 : bucket - 1],
                                             table.begin() + firstAtOrAbove[std::min(kBuckets, bucket + 2)], mean, below);
  if (upper == table.begin() || upper == table.end())
  {
    return upper == table.begin() ? table.front()[1] : table.back()[1];
  }
  const auto & [m0, t0] = *(upper - 1);
  const auto & [m1, t1] = *upper;
  return t0 + (t1 - t0) * (mean - m0) / (m1 - m0);
}

/** Where a segment's voxels lie, for Fast: up to five values evenly over the segment with
 *  weights that sum to 1. Three quarters of the weight follow the density of most entropy whose
 *  mean is the centroid, a quarter is even (kUniformShare): a bin often holds two tissues, and
 *  the few voxels of one beyond a TF edge are what the TF shows (docs/Lod.md, "Fast's
 *  meta-data"). */
struct SegmentSamples
{
  static constexpr std::size_t kMost = 5; // as good as 10 (docs/Lod.md, "Fast's meta-data"), in half the time
  std::array<double, kMost> at;     ///< [0, count) set
  std::array<double, kMost> weight; ///< [0, count) set
  std::size_t               count = 0;
};

constexpr double kUniformShare = 0.25; // measured against 0 (docs/Lod.md); not tuned further

SegmentSamples
SamplesOf(const HistogramSegment & segment, double centroid)
{
  const double   width = segment.Width(), start = segment.low - 0.5;
  const double   mean = std::clamp((centroid - start) / width, 0.5 / width, 1 - 0.5 / width);
  const double   theta = ExponentialRateOfMean(mean);
  SegmentSamples samples;
  samples.count = std::clamp<std::size_t>(std::size_t(std::ceil(width / BlockMetadata::kSegmentWidth)), 1, SegmentSamples::kMost);
  const double heaviest = theta > 0 ? 1.0 : 0.0; // exp(θ (t - heaviest)) <= 1: no overflow
  double       total = 0;
  for (std::size_t i = 0; i < samples.count; ++i)
  {
    const double t = (double(i) + 0.5) / double(samples.count);
    samples.at[i] = start + t * width;
    samples.weight[i] = std::exp(theta * (t - heaviest));
    total += samples.weight[i];
  }
  for (std::size_t i = 0; i < samples.count; ++i)
  {
    samples.weight[i] = (1 - kUniformShare) * samples.weight[i] / total + kUniformShare / double(samples.count);
  }
  return samples;
}

/** Which states of each segment count: a state whose values, and the segment's, all lie
 *  where the TF does not change adds exactly 0 (its table entries are equal). ContentNear(x)
 *  reads the entries floor(x) and floor(x) + 1; the samples lie within half a value of the
 *  segment. A segment where even the widest reach does not vary is settled in one test. */
std::array<std::array<bool, kFullState>, BlockMetadata::kSegments>
CountedStates(const BlockMetadata & m, const TransferFunctionContent & content)
{
  const auto varies = [&](double from, double to) {
    return content.Classify(int(std::floor(from)), int(std::floor(to)) + 1) == BlockClass::Varying;
  };
  const auto reach = [&](std::size_t n, std::size_t group) -> double {
    return std::abs(m.stateErrors[n - 1].mean[group]) + m.stateErrors[n - 1].spread[group];
  };
  std::array<std::array<bool, kFullState>, BlockMetadata::kSegments> counted{};
  for (std::size_t k = 0; k < m.segmentCount; ++k)
  {
    const HistogramSegment & segment = m.segments[k];
    const std::size_t        group = BlockMetadata::ErrorGroupOf(k);
    const double             low = segment.low - 0.5, high = segment.high + 0.5;
    double                   widest = 0;
    for (std::size_t n = 1; n < kFullState; ++n)
    {
      widest = std::max(widest, reach(n, group));
    }
    counted[k][0] = segment.count > 0 && varies(std::min<double>(low, m.average), std::max<double>(high, m.average));
    if (segment.count == 0 || !varies(low - widest, high + widest))
    {
      continue;
    }
    for (std::size_t n = 1; n < kFullState; ++n)
    {
      counted[k][n] = varies(low - reach(n, group), high + reach(n, group));
    }
  }
  return counted;
}

/** Fast's own term from the state errors, sample by sample in slots: each segment's voxels
 *  where SamplesOf puts them; slot 0 reads L1 (the block's average), slots 2n - 1 and 2n the
 *  profiled state n at those values plus the mean of its error in the segment's group, minus
 *  and plus the error's spread (half the weight each); slot 15 is padding. A state
 *  CountedStates does not count has the weight 0. */
Significance
OwnFromStateErrors(const BlockMetadata & m, const TransferFunctionContent & content)
{
  constexpr std::size_t kSlots = 16, kMostSamples = BlockMetadata::kSegments * SegmentSamples::kMost;
  static_assert(1 + 2 * BlockMetadata::kProfiledStates < kSlots);
  const auto                            counted = CountedStates(m, content);
  std::array<double, kMostSamples>      exact;
  std::array<double, kMostSamples * kSlots> read, weight;
  std::size_t                           count = 0;
  for (std::size_t k = 0; k < m.segmentCount; ++k)
  {
    if (std::find(counted[k].begin(), counted[k].end(), true) == counted[k].end())
    {
      continue;
    }
    const SegmentSamples samples = SamplesOf(m.segments[k], m.centroids[k]);
    const std::size_t    group = BlockMetadata::ErrorGroupOf(k);
    for (std::size_t i = 0; i < samples.count; ++i, ++count)
    {
      const double at = samples.at[i], w = double(m.segments[k].count) * samples.weight[i];
      double *     r = &read[count * kSlots], * v = &weight[count * kSlots];
      exact[count] = at;
      r[0] = m.average;
      v[0] = counted[k][0] ? w : 0.0;
      for (std::size_t n = 1; n < kFullState; ++n)
      {
        const BlockMetadata::StateError & e = m.stateErrors[n - 1];
        r[2 * n - 1] = at + e.mean[group] - e.spread[group];
        r[2 * n] = at + e.mean[group] + e.spread[group];
        v[2 * n - 1] = v[2 * n] = counted[k][n] ? 0.5 * w : 0.0;
      }
      r[kSlots - 1] = at;
      v[kSlots - 1] = 0;
    }
  }
  std::array<double, kSlots> sums{};
  content.AddWeightedDeltaENear(exact.data(), count, kSlots, read.data(), weight.data(), sums.data());
  Significance s{};
  s[0] = sums[0];
  for (std::size_t n = 1; n < kFullState; ++n)
  {
    s[n] = sums[2 * n - 1] + sums[2 * n];
  }
  return s;
}

} // namespace

Significance
FastSignificance(const BlockMetadata & m, const TransferFunctionContent & content, const NeighbourAverages & neighbours)
{
  Significance  s{};
  double        sF1 = 0, border = 0;
  constexpr int w = BlockMetadata::kSegmentWidth;
  // T(x̄) once; the interval midpoints are taken at the nearest stored value, a table lookup.
  const Luv average = content.ContentAtValue(m.average);
  // A face holds 1/16 of the block's voxels, taken with the block's histogram; midpoints at
  // whole stored values, table lookups like the rest.
  constexpr double                kFaceShare = 1.0 / kBlockSide;
  std::array<int, 6>              beside{};
  std::array<Luv, 6>              averageBeside{};
  for (std::size_t n = 0; n < neighbours.count; ++n)
  {
    beside[n] = int(std::lround(neighbours.averages[n]));
    averageBeside[n] = content.ContentAt((int(std::lround(m.average)) + beside[n]) / 2);
  }
  for (std::size_t k = 0; k < m.segmentCount; ++k)
  {
    const HistogramSegment & segment = m.segments[k];
    // The law's own term; meta-data with state errors make theirs in OwnFromStateErrors.
    for (int start = segment.low; !m.hasStateErrors && start <= segment.high; start += w)
    {
      const int end = std::min(segment.high, start + w - 1);
      sF1 += DeltaE(content.ContentAt((start + end + 1) / 2), average) * segment.Height() * double(end - start + 1);
    }
    // The border, coarser: each bin at its middle (the midpoints halve its width anyway).
    for (std::size_t n = 0; n < neighbours.count; ++n)
    {
      const int middle = (segment.low + segment.high + 1) / 2;
      const double pairs = kFaceShare * double(segment.count) * DeltaE(content.ContentAt((middle + beside[n]) / 2), averageBeside[n]);
      sF1 += pairs;
      border += pairs;
    }
  }
  // C_acc sums the RMS of every detail a state leaves out: whole parts above its level, and
  // what its precision drops of L8's and L16's (rms[part] raises the level below to part's).
  const auto left = [&](std::size_t layered, std::size_t precision) {
    return precision == kExactPrecision ? 0.0 : double(m.layerErrorRms[layered][precision]);
  };
  std::array<double, kReadStateCount> cAcc{};
  for (std::size_t n = 0; n < kReadStateCount; ++n)
  {
    const BlockState state = kReadStates[n];
    for (std::size_t part = PartCount(state.level); part < kReadLevelCount; ++part)
    {
      cAcc[n] += m.rms[part];
    }
    if (HasPrecisionLayers(state.level))
    {
      cAcc[n] += left(0, state.precision) + (state.level == Level::L16 ? left(1, state.precision) : 0.0);
    }
  }
  if (cAcc[0] <= 0)
  {
    return s; // nothing but the L1 coefficient: every state is exact
  }
  if (m.hasStateErrors)
  {
    const Significance own = OwnFromStateErrors(m, content);
    for (std::size_t n = 0; n < kFullState; ++n)
    {
      s[n] = kFastStateErrorCalibration[n] * (own[n] + border * cAcc[n] / cAcc[0]);
    }
    return s;
  }
  for (std::size_t n = 0; n < kReadStateCount; ++n)
  {
    s[n] = kFastStateCalibration[n] * sF1 * cAcc[n] / cAcc[0];
  }
  return s;
}

namespace
{
/** Block index of voxel (i, j) of face f: i and j run along the lower and the higher other axis. */
std::size_t
FaceVoxel(std::size_t face, std::size_t i, std::size_t j)
{
  const std::size_t axis = face / 2, layer = face % 2 ? kBlockSide - 1 : 0;
  std::array<std::size_t, 3> at{};
  at[axis] = layer;
  at[axis == 0 ? 1 : 0] = i;
  at[axis == 2 ? 1 : 2] = j;
  return (at[2] * kBlockSide + at[1]) * kBlockSide + at[0];
}

/** The extents of face f's two axes inside the volume. */
std::array<std::size_t, 2>
FaceExtent(std::size_t face, const std::array<std::size_t, 3> & valid)
{
  const std::size_t axis = face / 2;
  return { valid[axis == 0 ? 1 : 0], valid[axis == 2 ? 1 : 2] };
}

void
FaceOf(const std::int16_t * block, std::size_t f, BlockFace & face)
{
  // FaceVoxel(f, i, j) = origin + i * along + j * across, without its per-voxel arithmetic.
  const std::size_t origin = FaceVoxel(f, 0, 0), along = FaceVoxel(f, 1, 0) - origin,
                    across = FaceVoxel(f, 0, 1) - origin;
  for (std::size_t j = 0; j < kBlockSide; ++j)
    for (std::size_t i = 0; i < kBlockSide; ++i)
      face[j * kBlockSide + i] = block[origin + i * along + j * across];
}
} // namespace

void
FacesOf(const std::int16_t * block, BlockFaces & faces)
{
  for (std::size_t f = 0; f < 6; ++f)
  {
    FaceOf(block, f, faces[f]);
  }
}

namespace
{
/** Adds a row of distances of each state to its sum and peak. The states take turns per voxel,
 *  so that their sums (each in voxel order, as one loop would add them) run side by side. */
void
AddRows(const std::array<std::array<double, kBlockSide>, kFullState> & rows, std::size_t count, HighQualitySums & sums)
{
  for (std::size_t x = 0; x < count; ++x)
  {
    for (std::size_t n = 0; n < kFullState; ++n)
    {
      sums.sum[n] += rows[n][x];
      sums.peak[n] = std::max(sums.peak[n], rows[n][x]);
    }
  }
}

/** The smallest and the largest of `count` values, folded into `range`. */
void
Extend(std::pair<int, int> & range, const std::int16_t * values, std::size_t count)
{
  for (std::size_t i = 0; i < count; ++i)
  {
    range.first = std::min<int>(range.first, values[i]);
    range.second = std::max<int>(range.second, values[i]);
  }
}

/** False if the TF content is the same over the whole range: every ΔE in it is then exactly 0. */
bool
Varies(const TransferFunctionContent & content, const std::pair<int, int> & range)
{
  return content.Classify(range.first, range.second) == BlockClass::Varying;
}
} // namespace

void
StateFacesOf(const BlockStates & states, StateFaces & faces)
{
  for (std::size_t f = 0; f < 6; ++f)
    for (std::size_t n = 0; n < kFullState; ++n)
      FaceOf(states[n].data(), f, faces[f][n]);
}

static_assert(ContentRow::kMost >= kBlockSide, "a ContentRow holds a row of a block");

// Every voxel is added, equal ones with their distance of exactly 0: that leaves sums and peaks
// as they are and spares a branch that noise makes unpredictable.
void
AddVoxelDeltaE(const BlockStates & states, const std::array<std::size_t, 3> & valid,
               const TransferFunctionContent & content, HighQualitySums & sums)
{
  // A state whose values and the exact ones lie where the TF does not change adds only zeros
  // (the whole block's values: a range at least as wide as the voxels inside the volume).
  std::pair<int, int> exactRange{ 32767, -32768 };
  Extend(exactRange, states[kFullState].data(), kBlockVoxels);
  std::array<bool, kFullState>                           varies{};
  std::array<std::array<double, kBlockSide>, kFullState> rows{};
  for (std::size_t n = 0; n < kFullState; ++n)
  {
    std::pair<int, int> range = exactRange;
    Extend(range, states[n].data(), kBlockVoxels);
    varies[n] = Varies(content, range);
  }
  ContentRow exactRow;
  for (std::size_t z = 0; z < valid[2]; ++z)
    for (std::size_t y = 0; y < valid[1]; ++y)
    {
      const std::size_t row = (z * kBlockSide + y) * kBlockSide;
      content.ContentRowAt(states[kFullState].data() + row, valid[0], exactRow);
      for (std::size_t n = 0; n < kFullState; ++n)
      {
        if (varies[n])
        {
          content.DeltaEAt(states[n].data() + row, exactRow, valid[0], rows[n].data());
        }
      }
      AddRows(rows, valid[0], sums);
    }
}

void
AddFaceDeltaE(const FaceStates & states, const BlockFace & exact, std::size_t f, const BlockFace & beside,
              const std::array<std::size_t, 3> & valid, const TransferFunctionContent & content, HighQualitySums & sums)
{
  const auto extent = FaceExtent(f, valid);
  // A midpoint lies between its two values: as for the voxels, a state whose face, the exact
  // face and the neighbour's lie where the TF does not change adds only zeros.
  std::pair<int, int> outerRange{ 32767, -32768 };
  Extend(outerRange, exact.data(), exact.size());
  Extend(outerRange, beside.data(), beside.size());
  std::array<bool, kFullState> varies{};
  for (std::size_t n = 0; n < kFullState; ++n)
  {
    std::pair<int, int> range = outerRange;
    Extend(range, states[n].data(), states[n].size());
    varies[n] = Varies(content, range);
  }
  std::array<std::array<double, kBlockSide>, kFullState> rows{};
  std::array<std::int16_t, kBlockSide>                   stateMiddle, exactMiddle;
  ContentRow                                             exactRow;
  for (std::size_t j = 0; j < extent[1]; ++j)
  {
    const std::size_t row = j * kBlockSide;
    for (std::size_t i = 0; i < extent[0]; ++i)
    {
      exactMiddle[i] = std::int16_t((exact[row + i] + beside[row + i]) / 2);
    }
    content.ContentRowAt(exactMiddle.data(), extent[0], exactRow);
    for (std::size_t n = 0; n < kFullState; ++n)
    {
      if (!varies[n])
      {
        continue;
      }
      for (std::size_t i = 0; i < extent[0]; ++i)
      {
        stateMiddle[i] = std::int16_t((states[n][row + i] + beside[row + i]) / 2);
      }
      content.DeltaEAt(stateMiddle.data(), exactRow, extent[0], rows[n].data());
    }
    AddRows(rows, extent[0], sums);
  }
}

Significance
HighQualitySignificance(const BlockStates & states, const std::array<std::size_t, 3> & valid,
                        const TransferFunctionContent & content, const NeighbourFaces & neighbours, Significance * peak)
{
  HighQualitySums sums;
  AddVoxelDeltaE(states, valid, content, sums);
  StateFaces stateFaces;
  StateFacesOf(states, stateFaces);
  BlockFaces exact;
  FacesOf(states[kFullState].data(), exact);
  for (std::size_t f = 0; f < 6; ++f)
  {
    if (neighbours[f])
    {
      AddFaceDeltaE(stateFaces[f], exact[f], f, *neighbours[f], valid, content, sums);
    }
  }
  if (peak)
  {
    *peak = sums.peak;
  }
  return sums.sum;
}

Significance
ReconstructionErrorSignificance(const BlockStates & states, const std::array<std::size_t, 3> & valid)
{
  Significance s{};
  const double voxels = double(valid[0] * valid[1] * valid[2]);
  for (std::size_t n = 0; n < kFullState; ++n)
  {
    double squared = 0;
    ForValidVoxels(valid, [&](std::size_t v) {
      const double d = double(states[n][v]) - double(states[kFullState][v]);
      squared += d * d;
    });
    s[n] = std::sqrt(squared / voxels);
  }
  return s;
}

} // namespace tfad
