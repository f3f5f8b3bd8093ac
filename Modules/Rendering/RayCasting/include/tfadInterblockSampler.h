#ifndef tfadInterblockSampler_h
#define tfadInterblockSampler_h

#include "tfadMultiresolutionVolume.h"

#include <algorithm>
#include <array>
#include <vector>

namespace tfad
{
/** \brief Samples a multiresolution volume at any point, continuously across blocks of any levels.
 *
 * Interblock interpolation after Ljung, Lundström and Ynnerman (EuroVis 2006), on this
 * toolkit's samples. A block at level L (r = 16 / Side(L) voxels between its samples) holds
 * samples on the voxels 16 B + r i, i = 0 .. Side(L) - 1, so its sample box along an axis is
 * [16 B, 16 B + 16 - r]. Its own value at a point is the trilinear interpolation of its
 * samples at the point clamped into that box: beyond its last sample it holds, as the 5/3
 * synthesis of the level without finer details extends it. The value at a point blends the
 * (up to eight) blocks around it with weights that are products over the axes of linear
 * ramps, normalised to sum to one (the edge weights of the paper's figure 2); each ramp spans
 * the last voxel of the lower block, [16 B + 15, 16 B + 16], for every pair of levels (the
 * paper's minimum-distance placement). So the value is continuous for any mix of levels,
 * exactly trilinear where the blocks around are at L16, needs no padding or replicated
 * samples, and equals the trilinear interpolation of the volume the blocks expand to.
 *
 * Why one voxel and not the whole gap between sample boxes (r voxels, the maximum-distance
 * placement, which this sampler used first): a wide ramp carries a fine neighbour's values
 * up to r - 1 voxels into a coarse block, where the TF may make them visible although no
 * voxel of the coarse block is (a coarse block beside bone or contrast is often one HQ chose
 * because it is nearly transparent). Measured with `tfad experiment` at 15:1 and 30:1, the
 * same selections: HQ on the abdomen phantom 256x256x192 at ΔE_RMS 2.77 / 3.76 with the wide
 * ramp against 1.01 / 2.09 with one voxel (max ΔE 109 against 36), the chest phantom 0.75
 * against 0.44 at 15:1; on philips-s2010 and philips-tilt-s3010 the two are within 4%
 * (docs/Multiresolution.md).
 *
 * An L16 block whose apron is complete (MultiresolutionVolume::HasCompleteApron: the blocks
 * after it hold stored values at their first voxels) is sampled as one block of 17^3 samples
 * whose box reaches across its last voxel: the blend there is the trilinear interpolation of
 * its voxels and the apron, the same value with one block read instead of up to eight.
 *
 * A block of one value stands for a constant block at full resolution, as its expanded
 * reconstruction is (the 5/3 synthesis of a single low-pass value without details is
 * constant): an L1 block holds its value, a discarded block its stand-in (transparent for the
 * TF it was discarded under).
 *
 * Points are continuous voxel indices of the full-resolution volume, clamped into it. The ray
 * caster knows the block around its samples (it walks the volume cell by cell), so it calls
 * At() with that block; operator() finds the block first.
 */
class InterblockSampler
{
public:
  InterblockSampler(const MultiresolutionVolume & volume, const std::array<std::size_t, 3> & volumeSize);

  /** The value at a point. */
  float operator()(float x, float y, float z) const { return At(BlockAround(x, y, z), x, y, z); }

  /** The value at a point in (or on the faces of) `block`'s territory. */
  float At(std::size_t block, float x, float y, float z) const
  {
    // min/max rather than std::clamp: they compile to minss/maxss, not branches.
    x = std::min(std::max(x, 0.0f), m_Last[0]);
    y = std::min(std::max(y, 0.0f), m_Last[1]);
    z = std::min(std::max(z, 0.0f), m_Last[2]);
    const Block &  b = m_Block[block];
    const unsigned gaps = unsigned(x > b.aloneUpTo[0]) | unsigned(y > b.aloneUpTo[1]) << 1 | unsigned(z > b.aloneUpTo[2]) << 2;
    if (gaps == 0)
    {
      return Own(b, x, y, z); // most points: no gap reaches them
    }
    if ((gaps & (gaps - 1)) == 0)
    {
      // In the gap along one axis only: the rows along the others give no weight past this
      // block, so the blend is the ramp between it and its neighbour along that axis.
      const std::size_t a = gaps == 1 ? 0 : gaps == 2 ? 1 : 2;
      const float       p = a == 0 ? x : a == 1 ? y : z;
      if (b.next[a] == kNone)
      {
        return Own(b, x, y, z);
      }
      const float t = std::min(p - b.aloneUpTo[a], 1.0f);
      const float own = Own(b, x, y, z);
      return own + t * (Own(m_Block[b.next[a]], x, y, z, kBlockSide) - own);
    }
    return Blend(block, { x, y, z });
  }

  /** The block whose territory holds the point (clamped into the volume). */
  std::size_t BlockAround(float x, float y, float z) const
  {
    const auto along = [&](float p, std::size_t a) {
      return std::min(static_cast<std::size_t>(std::clamp(p, 0.0f, m_Last[a])) / kBlockSide, m_Blocks[a] - 1);
    };
    return (along(z, 2) * m_Blocks[1] + along(y, 1)) * m_Blocks[0] + along(x, 0);
  }

  /** Voxels between the samples of a block (1 for a block of one value: its box is the whole block). */
  unsigned Spacing(std::size_t block) const { return m_Block[block].spacing; }
  /** Along axis a, up to this coordinate no other block than `block` has weight at its points. */
  float AloneUpTo(std::size_t block, std::size_t a) const { return m_Block[block].aloneUpTo[a]; }

  /** \brief The blocks' fields as arrays, one entry per block, for the ray caster's packets (gathered per lane). */
  struct BlockArrays
  {
    const std::int16_t *  pool = nullptr;
    std::size_t           poolSize = 0;
    std::vector<int>      firstSample; ///< index into the pool; 0 for a discarded block
    std::vector<int>      side; ///< samples per axis (17: an L16 block with its complete apron); 1 for a discarded block
    std::vector<int>      discarded;   ///< -1 for a discarded block, else 0
    std::vector<float>    inverseSpacing, standIn;
    std::array<std::size_t, 3>        blocks{};
    std::array<float, 3>              last{};
  };
  const BlockArrays & Arrays() const { return m_Arrays; }

private:
  struct Block
  {
    const std::int16_t * samples; ///< null for a discarded block
    float                origin[3]; ///< its first sample, in voxels
    float                aloneUpTo[3]; ///< its last voxel (its end, with a complete apron): the ramp into the next block starts there
    float                inverseSpacing;
    float                standIn;
    unsigned             side, spacing;
    unsigned             rowLength; ///< samples per row in the pool: side, but 17 at L16 (the apron)
    std::size_t          next[3];       ///< the block after it along each axis, or kNone
  };
  static constexpr std::size_t kNone = ~std::size_t(0);

  /** The block's trilinear interpolation at a point clamped into its sample box. A block read
   *  for a point of another block's blend has at most 16 samples per axis: its apron belongs
   *  to the blend of its own points, not to that of its neighbours'. */
  static float Own(const Block & b, float x, float y, float z, unsigned largestSide = kBlockSide + 1)
  {
    if (b.side <= 1)
    {
      return b.samples ? float(b.samples[0]) : b.standIn;
    }
    const int   n = int(std::min(b.side, largestSide));
    const float top = float(n - 1);
    const float u[3] = { std::min(std::max((x - b.origin[0]) * b.inverseSpacing, 0.0f), top),
                         std::min(std::max((y - b.origin[1]) * b.inverseSpacing, 0.0f), top),
                         std::min(std::max((z - b.origin[2]) * b.inverseSpacing, 0.0f), top) };
    int   i[3];
    float f[3];
    for (int a = 0; a < 3; ++a)
    {
      i[a] = std::min(static_cast<int>(u[a]), n - 2);
      f[a] = u[a] - float(i[a]);
    }
    const int            dy = int(b.rowLength), dz = dy * dy;
    const std::int16_t * s = b.samples + i[0] + i[1] * dy + i[2] * dz;
    const float          c00 = float(s[0]) + f[0] * float(s[1] - s[0]);
    const float          c10 = float(s[dy]) + f[0] * float(s[dy + 1] - s[dy]);
    const float          c01 = float(s[dz]) + f[0] * float(s[dz + 1] - s[dz]);
    const float          c11 = float(s[dz + dy]) + f[0] * float(s[dz + dy + 1] - s[dz + dy]);
    const float          c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
    return c0 + f[2] * (c1 - c0);
  }
  /** The weighted blend of the up to eight blocks at and after `block` (the general case). */
  float Blend(std::size_t block, const std::array<float, 3> & p) const;

  std::vector<Block>         m_Block;
  std::array<std::size_t, 3> m_Blocks;
  std::array<float, 3>       m_Last; ///< the last voxel centre per axis
  BlockArrays                m_Arrays;
};

} // namespace tfad

#endif
