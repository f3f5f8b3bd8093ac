#include "tfadSignificance.h"

#include <algorithm>
#include <cmath>

namespace tfad
{
namespace
{
constexpr std::size_t kFull = PartIndex(Level::L16);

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
} // namespace

Significance
FastSignificance(const BlockMetadata & m, const TransferFunctionContent & content)
{
  Significance  s{};
  double        sF1 = 0;
  constexpr int w = BlockMetadata::kSegmentWidth;
  // T(x̄) once; the interval midpoints are taken at the nearest stored value, a table lookup.
  const Luv average = content.ContentAtValue(m.average);
  for (std::size_t k = 0; k < m.segmentCount; ++k)
  {
    const HistogramSegment & segment = m.segments[k];
    for (int start = segment.low; start <= segment.high; start += w)
    {
      const int end = std::min(segment.high, start + w - 1);
      sF1 += DeltaE(content.ContentAt((start + end + 1) / 2), average) * segment.Height() * double(end - start + 1);
    }
  }
  // C_acc(λ) sums C_RMS of every part above λ's (rms[part] raises the level below to part's).
  std::array<double, kReadLevelCount> cAcc{};
  for (std::size_t part = kFull; part-- > 0;)
  {
    cAcc[part] = cAcc[part + 1] + m.rms[part + 1];
  }
  if (cAcc[0] <= 0)
  {
    return s; // nothing but the L1 coefficient: every level is exact
  }
  for (std::size_t part = 0; part < kFull; ++part)
  {
    s[part] = sF1 * cAcc[part] / cAcc[0];
  }
  return s;
}

Significance
HighQualitySignificance(const BlockLevels & levels, const std::array<std::size_t, 3> & valid,
                        const TransferFunctionContent & content)
{
  Significance s{};
  for (std::size_t part = 0; part < kFull; ++part)
  {
    ForValidVoxels(valid, [&](std::size_t n) {
      const int a = levels[part][n], b = levels[kFull][n];
      if (a != b)
      {
        s[part] += DeltaE(content.ContentAt(a), content.ContentAt(b));
      }
    });
  }
  return s;
}

Significance
ReconstructionErrorSignificance(const BlockLevels & levels, const std::array<std::size_t, 3> & valid)
{
  Significance s{};
  const double voxels = double(valid[0] * valid[1] * valid[2]);
  for (std::size_t part = 0; part < kFull; ++part)
  {
    double squared = 0;
    ForValidVoxels(valid, [&](std::size_t n) {
      const double d = double(levels[part][n]) - double(levels[kFull][n]);
      squared += d * d;
    });
    s[part] = std::sqrt(squared / voxels);
  }
  return s;
}

} // namespace tfad
