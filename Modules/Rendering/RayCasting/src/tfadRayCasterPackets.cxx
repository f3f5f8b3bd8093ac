// Eight rays at a time: the full-resolution, pre-integrated, unshaded march in AVX2 registers.
// Only the functions marked TFAD_AVX2 use AVX2, and they run only where the CPU has it.
#include "tfadRayCaster.h"

#include <immintrin.h>

#include <cmath>
#include <cstring>
#include <limits>

#define TFAD_AVX2 __attribute__((target("avx2,fma")))

namespace tfad
{
namespace
{
using Floats = __m256;
using Ints = __m256i;
constexpr int kLanes = 8;

TFAD_AVX2 inline Floats
Set(float v)
{
  return _mm256_set1_ps(v);
}

/** 1 - exp(-x) for x >= 0 per lane, as SegmentOpacity does for one (series below 0.125). */
TFAD_AVX2 inline Floats
OpacityOf(Floats x)
{
  x = _mm256_min_ps(_mm256_max_ps(x, _mm256_setzero_ps()), Set(87.0f));
  const Floats one = Set(1.0f);
  // Small depths: x (1 - x/2 (1 - x/3 (1 - x/4 (1 - x/5)))), no cancellation.
  Floats small = _mm256_fnmadd_ps(Set(0.2f), x, one);
  small = _mm256_fnmadd_ps(_mm256_mul_ps(Set(0.25f), x), small, one);
  small = _mm256_fnmadd_ps(_mm256_mul_ps(Set(1.0f / 3.0f), x), small, one);
  small = _mm256_fnmadd_ps(_mm256_mul_ps(Set(0.5f), x), small, one);
  small = _mm256_mul_ps(x, small);
  // Large: exp(-x) = 2^y, y = -x log2 e, as 2^round(y) times a degree-6 series of the rest.
  const Floats y = _mm256_mul_ps(Set(-1.44269504088896f), x);
  const Floats power = _mm256_round_ps(y, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const Floats z = _mm256_mul_ps(_mm256_sub_ps(y, power), Set(0.693147180559945f));
  Floats       series = _mm256_fmadd_ps(Set(1.0f / 720), z, Set(1.0f / 120));
  series = _mm256_fmadd_ps(series, z, Set(1.0f / 24));
  series = _mm256_fmadd_ps(series, z, Set(1.0f / 6));
  series = _mm256_fmadd_ps(series, z, Set(0.5f));
  series = _mm256_fmadd_ps(series, z, one);
  series = _mm256_fmadd_ps(series, z, one);
  const Ints   bits = _mm256_slli_epi32(_mm256_add_epi32(_mm256_cvtps_epi32(power), _mm256_set1_epi32(127)), 23);
  const Floats large = _mm256_fnmadd_ps(series, _mm256_castsi256_ps(bits), one);
  return _mm256_blendv_ps(large, small, _mm256_cmp_ps(x, Set(0.125f), _CMP_LT_OQ));
}

/** int16 voxels at `index` per lane, without reading past either end: 32-bit gathers, the
 *  last voxel taken as the high half of the pair before it. */
TFAD_AVX2 inline Floats
GatherVoxels(const std::int16_t * voxels, Ints index, Ints lastIndex)
{
  const Ints atLast = _mm256_cmpeq_epi32(index, lastIndex); // -1 where the lane reads the last voxel
  const Ints pairs = _mm256_i32gather_epi32(reinterpret_cast<const int *>(voxels), _mm256_add_epi32(index, atLast), 2);
  const Ints low = _mm256_srai_epi32(_mm256_slli_epi32(pairs, 16), 16);
  const Ints high = _mm256_srai_epi32(pairs, 16);
  return _mm256_cvtepi32_ps(_mm256_blendv_epi8(low, high, atLast));
}

TFAD_AVX2 inline Floats
Gather(const std::vector<float> & table, Ints index)
{
  return _mm256_i32gather_ps(table.data(), index, 4);
}

/** Trilinear interpolation per lane of the corners v[dx + 2 dy + 4 dz] at fractions f. */
TFAD_AVX2 inline Floats
Trilinear(const Floats * f, const Floats * v)
{
  const Floats c00 = _mm256_fmadd_ps(f[0], _mm256_sub_ps(v[1], v[0]), v[0]);
  const Floats c10 = _mm256_fmadd_ps(f[0], _mm256_sub_ps(v[3], v[2]), v[2]);
  const Floats c01 = _mm256_fmadd_ps(f[0], _mm256_sub_ps(v[5], v[4]), v[4]);
  const Floats c11 = _mm256_fmadd_ps(f[0], _mm256_sub_ps(v[7], v[6]), v[6]);
  const Floats c0 = _mm256_fmadd_ps(f[1], _mm256_sub_ps(c10, c00), c00);
  const Floats c1 = _mm256_fmadd_ps(f[1], _mm256_sub_ps(c11, c01), c01);
  return _mm256_fmadd_ps(f[2], _mm256_sub_ps(c1, c0), c0);
}

/** What the packet keeps of a sample: its value and the extinction integral T up to it (high, rest). */
struct PreparedLanes
{
  Floats value, extinctionHigh, extinctionRest;
};

struct TablesView
{
  const PreIntegratedClassifier::FloatTables & t;
  Floats                                       low, last;
  Ints                                         lastCell;

  /** The unit of the tables a value lies in and the fraction into it (PreIntegratedClassifier::Locate). */
  TFAD_AVX2 void Locate(Floats value, Ints & index, Floats & f) const
  {
    const Floats u = _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(value, low), _mm256_setzero_ps()), last);
    index = _mm256_min_epi32(_mm256_cvttps_epi32(u), lastCell);
    f = _mm256_sub_ps(u, _mm256_cvtepi32_ps(index));
  }

  TFAD_AVX2 PreparedLanes Prepare(Floats value) const
  {
    Ints   i;
    Floats f;
    Locate(value, i, f);
    const Floats ta = Gather(t.tau, i), dt = _mm256_sub_ps(Gather(t.tau, _mm256_add_epi32(i, _mm256_set1_epi32(1))), ta);
    // Within one unit tau is linear: T is a polynomial in f.
    const Floats part = _mm256_mul_ps(f, _mm256_fmadd_ps(_mm256_mul_ps(Set(0.5f), f), dt, ta));
    return { value, Gather(t.extinctionHigh, i), _mm256_add_ps(Gather(t.extinctionLow, i), part) };
  }

  /** K, the integral of colour x tau, up to each lane's value: only where a segment has opacity. */
  TFAD_AVX2 void ColourIntegral(Floats value, Floats k[3]) const
  {
    Ints   i;
    Floats f;
    Locate(value, i, f);
    const Ints   next = _mm256_add_epi32(i, _mm256_set1_epi32(1));
    const Floats ta = Gather(t.tau, i), dt = _mm256_sub_ps(Gather(t.tau, next), ta);
    const Floats f2 = _mm256_mul_ps(Set(0.5f), _mm256_mul_ps(f, f));
    const Floats f3 = _mm256_mul_ps(Set(1.0f / 3.0f), _mm256_mul_ps(f, _mm256_mul_ps(f, f)));
    for (int c = 0; c < 3; ++c)
    {
      const Floats ca = Gather(t.colour[c], i), dc = _mm256_sub_ps(Gather(t.colour[c], next), ca);
      Floats       part = _mm256_mul_ps(f, _mm256_mul_ps(ca, ta));
      part = _mm256_fmadd_ps(f2, _mm256_fmadd_ps(ca, dt, _mm256_mul_ps(ta, dc)), part);
      part = _mm256_fmadd_ps(f3, _mm256_mul_ps(dc, dt), part);
      k[c] = _mm256_add_ps(Gather(t.colourIntegral[c], i), part);
    }
  }

  /** The TF at a value, linear between entries (PointClassifier::At): colour and tau. */
  TFAD_AVX2 void PointAt(Floats value, Floats colour[3], Floats & tau) const
  {
    Ints   i;
    Floats f;
    Locate(value, i, f);
    const Ints next = _mm256_add_epi32(i, _mm256_set1_epi32(1));
    const auto lerp = [&](const std::vector<float> & table) TFAD_AVX2 {
      const Floats a = Gather(table, i);
      return _mm256_fmadd_ps(f, _mm256_sub_ps(Gather(table, next), a), a);
    };
    tau = lerp(t.tau);
    for (int c = 0; c < 3; ++c)
    {
      colour[c] = lerp(t.colour[c]);
    }
  }
};
/** The full-resolution volume as TrilinearSampler sees it, eight points at a time. */
class PacketVolume
{
public:
  TFAD_AVX2 PacketVolume(const TrilinearSampler & sampler, const std::array<std::size_t, 3> & size,
                         const std::array<std::size_t, 3> & cells)
    : m_Voxels(sampler.Voxels())
    , m_Dx(size[0] > 1 ? 1 : 0)
    , m_Dy(size[1] > 1 ? int(size[0]) : 0)
    , m_Dz(size[2] > 1 ? int(size[0] * size[1]) : 0)
    , m_Nx(_mm256_set1_epi32(int(size[0])))
    , m_Nxy(_mm256_set1_epi32(int(size[0] * size[1])))
    , m_CellsX(_mm256_set1_epi32(int(cells[0])))
    , m_CellsY(_mm256_set1_epi32(int(cells[1])))
    , m_LastVoxel(_mm256_set1_epi32(int(size[0] * size[1] * size[2] - 1)))
  {
    for (std::size_t axis = 0; axis < 3; ++axis)
    {
      m_Last[axis] = Set(float(size[axis] - 1));
      m_LastCorner[axis] = _mm256_set1_epi32(std::max(int(size[axis]) - 2, 0));
    }
  }

  /** Trilinear interpolation at each lane's point (clamped into the voxel centres), and the
   *  linear index of the empty-space cell (RayCaster::kCellSide voxels) each point lies in. */
  TFAD_AVX2 Floats Sample(Floats x, Floats y, Floats z, int * cellIndex) const
  {
    const Floats p[3] = { _mm256_min_ps(_mm256_max_ps(x, _mm256_setzero_ps()), m_Last[0]),
                          _mm256_min_ps(_mm256_max_ps(y, _mm256_setzero_ps()), m_Last[1]),
                          _mm256_min_ps(_mm256_max_ps(z, _mm256_setzero_ps()), m_Last[2]) };
    Ints   whole[3], i[3];
    Floats f[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      whole[axis] = _mm256_cvttps_epi32(p[axis]);
      i[axis] = _mm256_min_epi32(whole[axis], m_LastCorner[axis]);
      f[axis] = _mm256_sub_ps(p[axis], _mm256_cvtepi32_ps(i[axis]));
    }
    static_assert(RayCaster::kCellSide == 8, "cells are found by a shift");
    const Ints cell = _mm256_add_epi32(
      _mm256_srli_epi32(whole[0], 3),
      _mm256_mullo_epi32(_mm256_add_epi32(_mm256_srli_epi32(whole[1], 3), _mm256_mullo_epi32(_mm256_srli_epi32(whole[2], 3), m_CellsY)),
                         m_CellsX));
    _mm256_store_si256(reinterpret_cast<Ints *>(cellIndex), cell);
    const Ints o = _mm256_add_epi32(_mm256_add_epi32(i[0], _mm256_mullo_epi32(i[1], m_Nx)), _mm256_mullo_epi32(i[2], m_Nxy));
    Floats     v[8]; // corner (dx, dy, dz) at dx + 2 dy + 4 dz
    const int  rows[4] = { 0, m_Dy, m_Dz, m_Dz + m_Dy };
    for (int row = 0; row < 4; ++row)
    {
      if (m_Dx == 1)
      {
        // x neighbours are adjacent: one 32-bit gather reads both (never the last voxel's pair:
        // the lower corner is at most the next to last along x).
        Pair(o, rows[row], v[2 * row], v[2 * row + 1]);
      }
      else
      {
        v[2 * row] = v[2 * row + 1] = At(o, rows[row]);
      }
    }
    return Trilinear(f, v);
  }

private:
  TFAD_AVX2 void Pair(Ints offset, int delta, Floats & first, Floats & second) const
  {
    const Ints pairs = _mm256_i32gather_epi32(reinterpret_cast<const int *>(m_Voxels),
                                              _mm256_add_epi32(offset, _mm256_set1_epi32(delta)), 2);
    first = _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(pairs, 16), 16));
    second = _mm256_cvtepi32_ps(_mm256_srai_epi32(pairs, 16));
  }
  TFAD_AVX2 Floats At(Ints offset, int delta) const
  {
    return GatherVoxels(m_Voxels, _mm256_add_epi32(offset, _mm256_set1_epi32(delta)), m_LastVoxel);
  }

  const std::int16_t * m_Voxels;
  int                  m_Dx, m_Dy, m_Dz;
  Ints                 m_Nx, m_Nxy, m_CellsX, m_CellsY, m_LastVoxel;
  Floats               m_Last[3];
  Ints                 m_LastCorner[3];
};
/** What the packets read of a block, per lane. */
struct BlockFields
{
  Ints   side, discarded, firstSample;
  Floats inverseSpacing, standIn;
};

/** A multiresolution volume as InterblockSampler sees it, eight points at a time: the points
 *  alone in their block interpolate its samples here; points in a gap take the sampler's blend.
 *  One per packet (it keeps the fields of the blocks its last samples lay in). */
class PacketBlocks
{
public:
  TFAD_AVX2 PacketBlocks(const InterblockSampler & sampler, const std::array<std::size_t, 3> & cells)
    : m_Sampler(sampler)
    , m_Arrays(sampler.Arrays())
    , m_CellsX(_mm256_set1_epi32(int(cells[0])))
    , m_CellsY(_mm256_set1_epi32(int(cells[1])))
    , m_BlocksX(_mm256_set1_epi32(int(m_Arrays.blocks[0])))
    , m_BlocksY(_mm256_set1_epi32(int(m_Arrays.blocks[1])))
    , m_LastSample(_mm256_set1_epi32(int(m_Arrays.poolSize) - 1))
    , m_Stride{ _mm256_set1_epi32(1), _mm256_set1_epi32(int(m_Arrays.blocks[0])),
                _mm256_set1_epi32(int(m_Arrays.blocks[0] * m_Arrays.blocks[1])) }
  {
    for (std::size_t axis = 0; axis < 3; ++axis)
    {
      m_Last[axis] = Set(m_Arrays.last[axis]);
      m_LastBlock[axis] = _mm256_set1_epi32(int(m_Arrays.blocks[axis]) - 1);
    }
  }

  TFAD_AVX2 Floats Sample(Floats x, Floats y, Floats z, int * cellIndex) const
  {
    const Point        point = Locate(x, y, z, cellIndex);
    const BlockFields & fields = FieldsOf(point.b);
    // Along each axis a point is alone in its block up to the block's last voxel, 16 B + 15, or
    // up to its end with a complete apron (side 17).
    const Ints alone = _mm256_sub_epi32(_mm256_set1_epi32(int(kBlockSide) - 1), _mm256_cmpeq_epi32(fields.side, _mm256_set1_epi32(int(kBlockSide) + 1)));
    Gaps       gaps;
    for (int axis = 0; axis < 3; ++axis)
    {
      gaps.rampStart[axis] = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_slli_epi32(point.block[axis], 4), alone));
      gaps.along[axis] = _mm256_cmp_ps(point.p[axis], gaps.rampStart[axis], _CMP_GT_OQ);
    }
    const Floats all = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
    Floats       value = Own(point.p, point.block, fields, all);
    const Floats gap = _mm256_or_ps(gaps.along[0], _mm256_or_ps(gaps.along[1], gaps.along[2]));
    if (_mm256_movemask_ps(gap) == 0)
    {
      return value; // most packets: every point alone in its block
    }
    const Floats single = RampAlongOneAxis(point, gaps, value);
    // In the gaps of two or three axes: InterblockSampler::Blend in the lanes.
    const Floats blended = _mm256_andnot_ps(single, gap);
    const int    lanes = _mm256_movemask_ps(blended);
    if (lanes == 0)
    {
      return value;
    }
    if (__builtin_popcount(unsigned(lanes)) <= 2)
    {
      // A lane or two (at the edges of fine blocks): the sampler itself is cheaper than eight
      // masked block reads.
      return SamplerInLanes(point, lanes, value);
    }
    return _mm256_blendv_ps(value, BlendCorners(point, gaps, blended), blended);
  }

private:
  /** A point per lane, clamped into the volume, and the block it lies in. */
  struct Point
  {
    Floats p[3];
    Ints   block[3];
    Ints   b; ///< the block's linear index
  };
  /** Where each lane's ramp to the next block starts along each axis, and whether it is past it. */
  struct Gaps
  {
    Floats rampStart[3], along[3];
  };

  /** The points and their blocks; stores the empty-space cell each lies in at `cellIndex`. */
  TFAD_AVX2 Point Locate(Floats x, Floats y, Floats z, int * cellIndex) const
  {
    Point point{ { _mm256_min_ps(_mm256_max_ps(x, _mm256_setzero_ps()), m_Last[0]),
                   _mm256_min_ps(_mm256_max_ps(y, _mm256_setzero_ps()), m_Last[1]),
                   _mm256_min_ps(_mm256_max_ps(z, _mm256_setzero_ps()), m_Last[2]) },
                 {},
                 {} };
    Ints whole[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      whole[axis] = _mm256_cvttps_epi32(point.p[axis]);
      point.block[axis] = _mm256_min_epi32(_mm256_srli_epi32(whole[axis], 4), m_LastBlock[axis]); // kBlockSide = 16
    }
    const Ints cell = _mm256_add_epi32(
      _mm256_srli_epi32(whole[0], 3),
      _mm256_mullo_epi32(_mm256_add_epi32(_mm256_srli_epi32(whole[1], 3), _mm256_mullo_epi32(_mm256_srli_epi32(whole[2], 3), m_CellsY)),
                         m_CellsX));
    _mm256_store_si256(reinterpret_cast<Ints *>(cellIndex), cell);
    point.b = _mm256_add_epi32(point.block[0], _mm256_mullo_epi32(_mm256_add_epi32(point.block[1], _mm256_mullo_epi32(point.block[2], m_BlocksY)), m_BlocksX));
    return point;
  }

  /** The fields of the blocks `b`: consecutive samples of a packet mostly stay in the same
   *  blocks, so their fields are kept. */
  TFAD_AVX2 const BlockFields & FieldsOf(Ints b) const
  {
    if (_mm256_movemask_epi8(_mm256_cmpeq_epi32(b, m_CachedBlock)) != -1)
    {
      m_Cached = Fields(b);
      m_CachedBlock = b;
    }
    return m_Cached;
  }

  /** The lanes in the gap along one axis only take the ramp from their block to the next along
   *  it (InterblockSampler::At's shortcut), into `value`; returns those lanes. */
  TFAD_AVX2 Floats RampAlongOneAxis(const Point & point, const Gaps & gaps, Floats & value) const
  {
    const Ints one = _mm256_set1_epi32(1);
    Floats     single = _mm256_setzero_ps(), t = _mm256_setzero_ps();
    Ints       next = point.b, nextBlock[3] = { point.block[0], point.block[1], point.block[2] };
    for (int axis = 0; axis < 3; ++axis)
    {
      const Floats others = _mm256_or_ps(gaps.along[(axis + 1) % 3], gaps.along[(axis + 2) % 3]);
      const Floats onlyThis = _mm256_andnot_ps(others, gaps.along[axis]);
      const Floats hasNext = _mm256_castsi256_ps(_mm256_cmpgt_epi32(m_LastBlock[axis], point.block[axis]));
      const Floats ramp = _mm256_and_ps(onlyThis, hasNext);
      const Floats along = _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(point.p[axis], gaps.rampStart[axis]), _mm256_setzero_ps()), Set(1.0f));
      t = _mm256_blendv_ps(t, along, ramp);
      next = _mm256_blendv_epi8(next, _mm256_add_epi32(point.b, m_Stride[axis]), _mm256_castps_si256(ramp));
      nextBlock[axis] = _mm256_blendv_epi8(nextBlock[axis], _mm256_add_epi32(point.block[axis], one), _mm256_castps_si256(ramp));
      single = _mm256_or_ps(single, onlyThis);
    }
    const Floats ramping = _mm256_and_ps(single, _mm256_cmp_ps(t, _mm256_setzero_ps(), _CMP_GT_OQ));
    if (_mm256_movemask_ps(ramping) != 0)
    {
      const Floats other = Own(point.p, nextBlock, NeighbourFields(next), ramping);
      value = _mm256_blendv_ps(value, _mm256_fmadd_ps(t, _mm256_sub_ps(other, value), value), ramping);
    }
    return single;
  }

  /** `value`, with the lanes of `lanes` taken from the one-point sampler. */
  TFAD_AVX2 Floats SamplerInLanes(const Point & point, int lanes, Floats value) const
  {
    alignas(32) float values[kLanes], px[kLanes], py[kLanes], pz[kLanes];
    alignas(32) int   blocks[kLanes];
    _mm256_store_ps(values, value);
    _mm256_store_ps(px, point.p[0]);
    _mm256_store_ps(py, point.p[1]);
    _mm256_store_ps(pz, point.p[2]);
    _mm256_store_si256(reinterpret_cast<Ints *>(blocks), point.b);
    for (int lane = 0; lane < kLanes; ++lane)
    {
      if (lanes >> lane & 1)
      {
        values[lane] = m_Sampler.At(std::size_t(blocks[lane]), px[lane], py[lane], pz[lane]);
      }
    }
    return _mm256_load_ps(values);
  }

  /** InterblockSampler::Blend in the lanes of `blended`: the blocks at and after each point's
   *  weighted by the ramps of their rows. */
  TFAD_AVX2 Floats BlendCorners(const Point & point, const Gaps & gaps, Floats blended) const
  {
    const Ints one = _mm256_set1_epi32(1);
    Ints       candidate[8], coordinates[8][3];
    Floats     inside[8];
    for (unsigned corner = 0; corner < 8; ++corner)
    {
      candidate[corner] = point.b;
      inside[corner] = blended;
      for (int axis = 0; axis < 3; ++axis)
      {
        coordinates[corner][axis] = point.block[axis];
        if (corner >> axis & 1u)
        {
          inside[corner] = _mm256_and_ps(inside[corner], _mm256_castsi256_ps(_mm256_cmpgt_epi32(m_LastBlock[axis], point.block[axis])));
          candidate[corner] = _mm256_add_epi32(candidate[corner], m_Stride[axis]);
          coordinates[corner][axis] = _mm256_add_epi32(point.block[axis], one);
        }
      }
      // Outside the volume the candidate is never read: gather block 0's field instead.
      candidate[corner] = _mm256_and_si256(candidate[corner], _mm256_castps_si256(inside[corner]));
    }
    Floats weighted = _mm256_setzero_ps(), total = _mm256_setzero_ps();
    for (unsigned corner = 0; corner < 8; ++corner)
    {
      Floats weight = _mm256_and_ps(inside[corner], Set(1.0f));
      for (int axis = 0; axis < 3; ++axis)
      {
        // The ramp across the last voxel of the lower block along this axis.
        const bool   upper = corner >> axis & 1u;
        const Floats ramps = _mm256_and_ps(gaps.along[axis], _mm256_castsi256_ps(_mm256_cmpgt_epi32(m_LastBlock[axis], point.block[axis])));
        const Floats across = _mm256_min_ps(_mm256_sub_ps(point.p[axis], gaps.rampStart[axis]), Set(1.0f));
        const Floats w = upper ? _mm256_and_ps(ramps, across) : _mm256_blendv_ps(Set(1.0f), _mm256_sub_ps(Set(1.0f), across), ramps);
        weight = _mm256_mul_ps(weight, w);
      }
      const Floats reads = _mm256_cmp_ps(weight, _mm256_setzero_ps(), _CMP_GT_OQ);
      if (_mm256_movemask_ps(reads) != 0)
      {
        weighted = _mm256_fmadd_ps(weight, Own(point.p, coordinates[corner], NeighbourFields(candidate[corner]), reads), weighted);
        total = _mm256_add_ps(total, weight);
      }
    }
    return _mm256_div_ps(weighted, _mm256_max_ps(total, Set(1e-30f)));
  }

  /** Each lane's point interpolated in the samples of its block `b` (coordinates `block`),
   *  clamped into the block's sample box (InterblockSampler::Own); samples are read only in
   *  the lanes of `lanes`, a discarded block gives its stand-in. */
  TFAD_AVX2 BlockFields Fields(Ints b) const
  {
    BlockFields f;
    f.side = GatherInts(m_Arrays.side, b);
    f.discarded = GatherInts(m_Arrays.discarded, b);
    f.firstSample = GatherInts(m_Arrays.firstSample, b);
    f.inverseSpacing = Gather(m_Arrays.inverseSpacing, b);
    f.standIn = Gather(m_Arrays.standIn, b);
    return f;
  }

  /** The fields of a block read for the blend at another block's points: at most 16 samples
   *  per axis, its apron left to its own points (InterblockSampler::Own). */
  TFAD_AVX2 BlockFields NeighbourFields(Ints b) const
  {
    BlockFields f = Fields(b);
    f.side = _mm256_min_epi32(f.side, _mm256_set1_epi32(int(kBlockSide)));
    return f;
  }

  TFAD_AVX2 Floats Own(const Floats * p, const Ints * block, const BlockFields & fields, Floats lanes) const
  {
    const Ints   side = fields.side, discarded = fields.discarded;
    const Ints   one = _mm256_set1_epi32(1);
    const Ints   read = _mm256_andnot_si256(discarded, _mm256_castps_si256(lanes));
    if (_mm256_movemask_epi8(_mm256_cmpgt_epi32(side, one)) == 0)
    {
      // Every lane in a block of one value (L1 or discarded, as in the space around tissue):
      // one read of its sample instead of eight corners.
      Floats value, unused;
      Pair(fields.firstSample, read, _mm256_setzero_si256(), value, unused);
      return _mm256_blendv_ps(value, fields.standIn, _mm256_castsi256_ps(discarded));
    }
    const Floats inverse = fields.inverseSpacing;
    const Ints   dx = _mm256_min_epi32(_mm256_sub_epi32(side, one), one); // 0 in a one-sample block
    const Floats top = _mm256_cvtepi32_ps(_mm256_sub_epi32(side, one));
    const Ints   corner = _mm256_max_epi32(_mm256_sub_epi32(side, _mm256_set1_epi32(2)), _mm256_setzero_si256());
    Ints         i[3];
    Floats       f[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const Floats origin = _mm256_cvtepi32_ps(_mm256_slli_epi32(block[axis], 4));
      const Floats u = _mm256_min_ps(_mm256_max_ps(_mm256_mul_ps(_mm256_sub_ps(p[axis], origin), inverse), _mm256_setzero_ps()), top);
      i[axis] = _mm256_min_epi32(_mm256_cvttps_epi32(u), corner);
      f[axis] = _mm256_sub_ps(u, _mm256_cvtepi32_ps(i[axis]));
    }
    // Rows in the pool: side samples, 17 for an L16 block (its apron, complete or not).
    const Ints rowLength = _mm256_sub_epi32(side, _mm256_cmpeq_epi32(side, _mm256_set1_epi32(int(kBlockSide))));
    const Ints dy = _mm256_mullo_epi32(rowLength, dx), dz = _mm256_mullo_epi32(rowLength, dy);
    const Ints o = _mm256_add_epi32(
      fields.firstSample, _mm256_add_epi32(i[0], _mm256_mullo_epi32(rowLength, _mm256_add_epi32(i[1], _mm256_mullo_epi32(rowLength, i[2])))));
    Floats     v[8]; // corner (dx, dy, dz) at dx + 2 dy + 4 dz
    const Ints rows[4] = { o, _mm256_add_epi32(o, dy), _mm256_add_epi32(o, dz), _mm256_add_epi32(o, _mm256_add_epi32(dy, dz)) };
    for (int row = 0; row < 4; ++row)
    {
      Pair(rows[row], read, dx, v[2 * row], v[2 * row + 1]);
    }
    const Floats value = Trilinear(f, v);
    return _mm256_blendv_ps(value, fields.standIn, _mm256_castsi256_ps(discarded));
  }
  TFAD_AVX2 static Ints GatherInts(const std::vector<int> & table, Ints index)
  {
    return _mm256_i32gather_epi32(table.data(), index, 4);
  }
  /** The samples at `index` and the next along x (the same one where dx is 0), in the lanes of
   *  `read` only; the pool's last sample is read as the high half of the pair before it. */
  TFAD_AVX2 void Pair(Ints index, Ints read, Ints dx, Floats & first, Floats & second) const
  {
    const Ints atLast = _mm256_cmpeq_epi32(index, m_LastSample);
    const Ints pairs = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int *>(m_Arrays.pool),
                                                   _mm256_add_epi32(index, atLast), read, 2);
    const Ints low = _mm256_srai_epi32(_mm256_slli_epi32(pairs, 16), 16), high = _mm256_srai_epi32(pairs, 16);
    const Ints a = _mm256_blendv_epi8(low, high, atLast);
    first = _mm256_cvtepi32_ps(a);
    second = _mm256_cvtepi32_ps(_mm256_blendv_epi8(a, high, _mm256_cmpeq_epi32(dx, _mm256_set1_epi32(1))));
  }

  const InterblockSampler &              m_Sampler;
  const InterblockSampler::BlockArrays & m_Arrays;
  Ints                                   m_CellsX, m_CellsY, m_BlocksX, m_BlocksY, m_LastSample;
  Ints                                   m_Stride[3]; ///< to the next block along each axis
  Floats                                 m_Last[3];
  Ints                                   m_LastBlock[3];
  mutable Ints                           m_CachedBlock = _mm256_set1_epi32(-1); ///< the blocks of m_Cached, per lane
  mutable BlockFields                    m_Cached{};
};
} // namespace

bool
RayCaster::PacketsAvailable()
{
  static const bool available = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return available;
}

/** \class PacketMarch
 * \brief The pre-integrated march of up to eight rays at once (RayCaster::MarchPacket).
 *
 * The constructor sets the lanes up (each ray rebased at its entry, the tables, the shading
 * frame); Run steps them along the lattice: sample, classify the segment, shade it, composite
 * it, then jump over empty space where every running lane lies in it. With adaptive sampling
 * each lane keeps its own lattice (its block's stride, the first point past its face) and skips
 * empty space on its own, as one ray does; the packet steps to the next point any lane needs.
 */
template <typename TLanes, bool kAdaptive>
class PacketMarch
{
public:
  TFAD_AVX2 PacketMarch(const RayCaster & caster, const TLanes & volume, const Ray * rays, std::size_t count)
    : m_Caster(caster)
    , m_Settings(caster.m_Settings)
    , m_Volume(volume)
    , m_Count(count)
    , m_Step(caster.m_Settings.step)
    , m_Tables{ caster.m_PreIntegrated.Tables(), Set(caster.m_PreIntegrated.Low()), Set(caster.m_PreIntegrated.Last()),
                _mm256_set1_epi32(caster.m_PreIntegrated.LastCell()) }
  {
    EnterLanes(rays);
    if (m_Settings.shading)
    {
      SetUpShading(rays);
    }
  }

  /** Marches every lane to its exit or to opacity and writes the pixels (premultiplied RGBA). */
  TFAD_AVX2 void Run(float * const * pixels);

private:
  /** A sample of the volume: its value, where it lies and the empty-space cell it lies in. */
  struct Fetched
  {
    Floats          value, position[3];
    alignas(32) int cell[kLanes];
  };
  /** A segment's opacity and premultiplied colour per lane. */
  struct Segment
  {
    Floats alpha, colour[3];
  };
  /** The lanes' state between two lattice points. */
  struct Lanes
  {
    PreparedLanes previous;
    Floats        tPrevious, finished, red, green, blue, alpha;
    long long     k;
  };
  /** Adaptive sampling: each lane's next lattice point, as the one-ray march's NextLatticePoint
   *  from the block its last sample lies in (all 1 with fixed sampling). Lattice points as
   *  floats: exact below 2^24, as m_FirstLattice. */
  struct Lattices
  {
    alignas(32) float next[kLanes];
    alignas(32) float stride[kLanes];    ///< the block's spacing: lattice points per sample
    alignas(32) float pastFace[kLanes];  ///< the first lattice point past the block's face (+inf: none before the exit)
    alignas(32) float landing[kLanes];   ///< where the lane last landed after empty space (no jump from there)
  };

  TFAD_AVX2 void EnterLanes(const Ray * rays);
  TFAD_AVX2 void SetUpShading(const Ray * rays);
  TFAD_AVX2 Floats Lattice(long long n) const { return _mm256_min_ps(Set(float(double(n) * m_Step)), m_Exit); }
  TFAD_AVX2 void   Fetch(Floats t, Fetched & into) const
  {
    const Floats relative = _mm256_sub_ps(t, m_Enter);
    into.position[0] = _mm256_fmadd_ps(relative, m_B[0], m_A[0]);
    into.position[1] = _mm256_fmadd_ps(relative, m_B[1], m_A[1]);
    into.position[2] = _mm256_fmadd_ps(relative, m_B[2], m_A[2]);
    into.value = m_Volume.Sample(into.position[0], into.position[1], into.position[2], into.cell);
  }
  TFAD_AVX2 Segment Classify(const PreparedLanes & front, const PreparedLanes & back, Floats length, Floats active) const;
  TFAD_AVX2 void    Shade(const Fetched & sample, Floats active, Segment & segment);
  /** When every running lane's sample lies in an empty cell, jumps all of them to the last
   *  lattice point that is still inside every one of those cells or their empty macro-cells (and
   *  before any waiting lane's start): the segments skipped have no opacity. Refetches the
   *  sample in flight; returns the samples taken. */
  TFAD_AVX2 unsigned SkipEmptySpace(const Fetched & sample, Floats started, Lanes & lanes, Fetched & inFlight);
  /** The last lattice point every running lane may jump to through empty space; below `k` when
   *  one of them is not in empty space. */
  TFAD_AVX2 long long EmptyUntil(const Fetched & sample, unsigned running, Floats finished, long long k) const;
  /** Adaptive sampling: the lanes of `moved` sampled at lattice point `k` (in the cells
   *  `cell`) go on at their blocks' next lattice points; a lane past its block's face looks its
   *  new block up. Each skips empty space on its own, as one ray does: from a sample in an
   *  empty cell to the last lattice point inside its empty space (the segment has no opacity). */
  TFAD_AVX2 void Advance(Floats moved, long long k, const int * cell);
  /** The block a lane's point at `t` lies in: its spacing and first lattice point past its face. */
  void EnterBlock(int lane, double t);
  /** Counts the lanes of `sampled` by their blocks' spacing (adaptive sampling). */
  TFAD_AVX2 void CountBySpacing(Floats sampled)
  {
    const Floats stride = _mm256_load_ps(m_Lattices.stride);
    for (std::size_t n = 0; n < m_BySpacing.size(); ++n)
    {
      const Floats at = _mm256_and_ps(sampled, _mm256_cmp_ps(stride, Set(float(1u << n)), _CMP_EQ_OQ));
      m_BySpacing[n] += unsigned(__builtin_popcount(unsigned(_mm256_movemask_ps(at))));
    }
  }
  /** The next lattice point any lane not `finished` samples (adaptive sampling; else k + 1). */
  TFAD_AVX2 long long NextK(long long k, Floats finished) const;

  const RayCaster &            m_Caster;
  const RenderSettings &       m_Settings;
  const TLanes &               m_Volume;
  std::size_t                  m_Count;
  double                       m_Step;
  TablesView                   m_Tables;
  // Per lane: the ray rebased at its entry, p = a + (t - tEnter) b; lanes without a ray stay done.
  alignas(32) float            m_TEnter[kLanes] = {}, m_TExit[kLanes] = {};
  alignas(32) float            m_FirstLattice[kLanes] = {}; // as float: exact below 2^24
  alignas(32) int              m_Done[kLanes];
  std::array<IndexRay, kLanes> m_IndexRays{};
  long long                    m_FirstK = std::numeric_limits<long long>::max();
  Floats                       m_A[3], m_B[3], m_Enter, m_Exit, m_First;
  // Shading: the physical ray directions, and the physical gradient per unit of a central
  // difference along each index axis.
  Floats                       m_View[3];
  float                        m_Difference[3][3];
  Lattices                     m_Lattices;       // adaptive sampling only
  RayCaster::SpacingCounts     m_BySpacing{};    // adaptive sampling only
};

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 void
PacketMarch<TLanes, kAdaptive>::EnterLanes(const Ray * rays)
{
  alignas(32) float a[3][kLanes] = {}, b[3][kLanes] = {};
  for (int lane = 0; lane < kLanes; ++lane)
  {
    double enter = 0, exit = 0;
    m_Done[lane] = -1;
    if (std::size_t(lane) >= m_Count || !m_Caster.Enter(rays[lane], m_IndexRays[std::size_t(lane)], enter, exit))
    {
      continue;
    }
    m_Done[lane] = 0;
    const IndexRay & ray = m_IndexRays[std::size_t(lane)];
    const glm::dvec3 start = ray.At(enter);
    for (int axis = 0; axis < 3; ++axis)
    {
      a[axis][lane] = float(start[axis]);
      b[axis][lane] = float(ray.b[axis]);
    }
    m_TEnter[lane] = float(enter);
    m_TExit[lane] = float(exit);
    const long long first = LatticeBelow(enter, m_Step) + 1;
    m_FirstLattice[lane] = float(first);
    m_FirstK = std::min(m_FirstK, first);
  }
  for (int lane = 0; lane < kLanes && kAdaptive; ++lane)
  {
    m_Lattices.next[lane] = m_FirstLattice[lane];
    m_Lattices.stride[lane] = 1;
    m_Lattices.pastFace[lane] = std::numeric_limits<float>::infinity();
    m_Lattices.landing[lane] = -1;
    if (m_Done[lane] == 0)
    {
      // As one ray: the first lattice point the entry's block samples.
      EnterBlock(lane, double(m_TEnter[lane]));
      ++m_BySpacing[std::size_t(__builtin_ctz(unsigned(m_Lattices.stride[lane])))]; // the entry's sample
      const float first = m_FirstLattice[lane], stride = m_Lattices.stride[lane];
      m_Lattices.next[lane] = std::max(first, std::min(std::ceil(first / stride) * stride, m_Lattices.pastFace[lane]));
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    m_A[axis] = _mm256_load_ps(a[axis]);
    m_B[axis] = _mm256_load_ps(b[axis]);
  }
  m_Enter = _mm256_load_ps(m_TEnter);
  m_Exit = _mm256_load_ps(m_TExit);
  m_First = _mm256_load_ps(m_FirstLattice);
}

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 void
PacketMarch<TLanes, kAdaptive>::SetUpShading(const Ray * rays)
{
  alignas(32) float direction[3][kLanes] = {};
  for (std::size_t lane = 0; lane < m_Count; ++lane)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction[c][lane] = float(rays[lane].direction[c]);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    m_View[c] = _mm256_load_ps(direction[c]);
  }
  const ImageGeometry & geometry = m_Caster.m_Geometry;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int c = 0; c < 3; ++c)
    {
      m_Difference[axis][c] = float(0.5 * geometry.axes[std::size_t(axis)][c] / geometry.spacing[axis]);
    }
  }
}

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 void
PacketMarch<TLanes, kAdaptive>::Run(float * const * pixels)
{
  if (m_FirstK == std::numeric_limits<long long>::max())
  {
    return;
  }
  const Floats one = Set(1.0f), stop = Set(float(m_Settings.earlyTermination));
  Lanes        lanes{};
  lanes.finished = _mm256_castsi256_ps(_mm256_load_si256(reinterpret_cast<const Ints *>(m_Done)));
  lanes.k = m_FirstK;
  // Two samples in flight: the next lattice point's volume reads are issued before this one is
  // classified and composited, so that their latency overlaps that work (the march is bound by
  // the gathers' latency, one sample's chain after the other's).
  Fetched fetched[2];
  Fetch(m_Enter, fetched[0]);
  lanes.previous = m_Tables.Prepare(fetched[0].value);
  lanes.tPrevious = m_Enter;
  int now = 0;
  Fetch(Lattice(lanes.k), fetched[now]);
  std::uint64_t samples = std::uint64_t(8 - __builtin_popcount(unsigned(_mm256_movemask_ps(lanes.finished))));
  while (_mm256_movemask_ps(lanes.finished) != 0xff)
  {
    const Floats    started = _mm256_cmp_ps(m_First, Set(float(lanes.k)), _CMP_LE_OQ);
    const Floats    due = kAdaptive ? _mm256_cmp_ps(_mm256_load_ps(m_Lattices.next), Set(float(lanes.k)), _CMP_EQ_OQ) : started;
    const Floats    active = _mm256_andnot_ps(lanes.finished, due);
    const Floats    t = Lattice(lanes.k);
    const Fetched & sample = fetched[now];
    if constexpr (kAdaptive)
    {
      Advance(active, lanes.k, sample.cell);
      CountBySpacing(active);
    }
    const long long next = NextK(lanes.k, lanes.finished);
    Fetch(Lattice(next), fetched[now ^ 1]);
    now ^= 1;
    const PreparedLanes value = m_Tables.Prepare(sample.value);
    samples += unsigned(__builtin_popcount(unsigned(_mm256_movemask_ps(active))));
    Segment segment = Classify(lanes.previous, value, _mm256_sub_ps(t, lanes.tPrevious), active);
    if (m_Settings.shading)
    {
      Shade(sample, active, segment);
    }
    // Front to back.
    const Floats transparency = _mm256_and_ps(active, _mm256_sub_ps(one, lanes.alpha));
    lanes.red = _mm256_fmadd_ps(transparency, segment.colour[0], lanes.red);
    lanes.green = _mm256_fmadd_ps(transparency, segment.colour[1], lanes.green);
    lanes.blue = _mm256_fmadd_ps(transparency, segment.colour[2], lanes.blue);
    lanes.alpha = _mm256_fmadd_ps(transparency, segment.alpha, lanes.alpha);
    const auto keep = [&](Floats & kept, Floats fresh) TFAD_AVX2 { kept = _mm256_blendv_ps(kept, fresh, active); };
    keep(lanes.previous.value, value.value);
    keep(lanes.previous.extinctionHigh, value.extinctionHigh);
    keep(lanes.previous.extinctionRest, value.extinctionRest);
    keep(lanes.tPrevious, t);
    lanes.finished = _mm256_or_ps(lanes.finished, _mm256_and_ps(active, _mm256_or_ps(_mm256_cmp_ps(t, m_Exit, _CMP_GE_OQ),
                                                                                       _mm256_cmp_ps(lanes.alpha, stop, _CMP_GE_OQ))));
    lanes.k = next;
    if (!kAdaptive && m_Settings.emptySpaceSkipping) // adaptive lanes skip on their own (Advance)
    {
      samples += SkipEmptySpace(sample, started, lanes, fetched[now]);
    }
  }
  m_Caster.m_Samples += samples;
  m_Caster.AddBySpacing(m_BySpacing);
  alignas(32) float out[4][kLanes];
  _mm256_store_ps(out[0], lanes.red);
  _mm256_store_ps(out[1], lanes.green);
  _mm256_store_ps(out[2], lanes.blue);
  _mm256_store_ps(out[3], lanes.alpha);
  for (std::size_t lane = 0; lane < m_Count; ++lane)
  {
    for (int c = 0; c < 4; ++c)
    {
      pixels[lane][c] = out[c][lane];
    }
  }
}

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 typename PacketMarch<TLanes, kAdaptive>::Segment
PacketMarch<TLanes, kAdaptive>::Classify(const PreparedLanes & front, const PreparedLanes & back, Floats length, Floats active) const
{
  // Pre-integrated, or the TF at the middle where front and back (nearly) agree.
  const Floats signMask = Set(-0.0f);
  const Floats span = _mm256_sub_ps(back.value, front.value);
  const Floats extinction = _mm256_add_ps(_mm256_sub_ps(back.extinctionHigh, front.extinctionHigh),
                                          _mm256_sub_ps(back.extinctionRest, front.extinctionRest));
  const Floats flat = _mm256_cmp_ps(_mm256_andnot_ps(signMask, span), Set(1e-2f), _CMP_LT_OQ);
  const Floats moving = _mm256_cmp_ps(_mm256_andnot_ps(signMask, extinction), Set(1e-12f), _CMP_GT_OQ);
  Segment      segment{ _mm256_setzero_ps(), { _mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps() } };
  if (_mm256_movemask_ps(_mm256_and_ps(moving, active)) != 0)
  {
    segment.alpha = _mm256_and_ps(moving, OpacityOf(_mm256_mul_ps(_mm256_div_ps(extinction, span), length)));
    const Floats scale = _mm256_and_ps(moving, _mm256_div_ps(segment.alpha, extinction));
    Floats       frontIntegral[3], backIntegral[3];
    m_Tables.ColourIntegral(front.value, frontIntegral);
    m_Tables.ColourIntegral(back.value, backIntegral);
    for (int c = 0; c < 3; ++c)
    {
      segment.colour[c] = _mm256_mul_ps(_mm256_sub_ps(backIntegral[c], frontIntegral[c]), scale);
    }
  }
  if (_mm256_movemask_ps(_mm256_and_ps(flat, active)) != 0)
  {
    Floats pointColour[3], tau;
    m_Tables.PointAt(_mm256_mul_ps(Set(0.5f), _mm256_add_ps(back.value, front.value)), pointColour, tau);
    const Floats pointAlpha = OpacityOf(_mm256_mul_ps(tau, length));
    for (int c = 0; c < 3; ++c)
    {
      segment.colour[c] = _mm256_blendv_ps(segment.colour[c], _mm256_mul_ps(pointColour[c], pointAlpha), flat);
    }
    segment.alpha = _mm256_blendv_ps(segment.alpha, pointAlpha, flat);
  }
  return segment;
}

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 void
PacketMarch<TLanes, kAdaptive>::Shade(const Fetched & sample, Floats active, Segment & segment)
{
  const Floats lit = _mm256_and_ps(active, _mm256_cmp_ps(segment.alpha, _mm256_setzero_ps(), _CMP_GT_OQ));
  const int    litLanes = _mm256_movemask_ps(lit);
  if (litLanes == 0)
  {
    return;
  }
  // A headlight, as the one-ray march: central differences of the interpolated volume.
  m_Caster.m_Gradients += unsigned(__builtin_popcount(unsigned(litLanes)));
  const Floats    one = Set(1.0f), signMask = Set(-0.0f);
  alignas(32) int scratch[kLanes];
  Floats          gradient[3] = { _mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps() };
  const Floats    at[3] = { sample.position[0], sample.position[1], sample.position[2] };
  for (int axis = 0; axis < 3; ++axis)
  {
    Floats up[3] = { at[0], at[1], at[2] }, down[3] = { at[0], at[1], at[2] };
    up[axis] = _mm256_add_ps(at[axis], one);
    down[axis] = _mm256_sub_ps(at[axis], one);
    const Floats d = _mm256_sub_ps(m_Volume.Sample(up[0], up[1], up[2], scratch), m_Volume.Sample(down[0], down[1], down[2], scratch));
    for (int c = 0; c < 3; ++c)
    {
      gradient[c] = _mm256_fmadd_ps(d, Set(m_Difference[axis][c]), gradient[c]);
    }
  }
  const Floats norm = _mm256_sqrt_ps(_mm256_fmadd_ps(gradient[0], gradient[0],
                                                       _mm256_fmadd_ps(gradient[1], gradient[1], _mm256_mul_ps(gradient[2], gradient[2]))));
  const Floats shaded = _mm256_and_ps(lit, _mm256_cmp_ps(norm, Set(float(RayCaster::kFlatGradient)), _CMP_GT_OQ));
  const Floats along = _mm256_fmadd_ps(gradient[0], m_View[0], _mm256_fmadd_ps(gradient[1], m_View[1], _mm256_mul_ps(gradient[2], m_View[2])));
  const Floats cosine = _mm256_div_ps(_mm256_andnot_ps(signMask, along), _mm256_max_ps(norm, Set(float(RayCaster::kFlatGradient))));
  const Lighting & light = m_Settings.lighting;
  const Floats     shade = _mm256_fmadd_ps(Set(float(light.diffuse)), cosine, Set(float(light.ambient)));
  // cosine^power for a whole power, by squaring (RenderWith sends other powers one ray at a time).
  Floats raised = one, square = cosine;
  for (auto power = static_cast<unsigned long>(light.specularPower); power > 0; power >>= 1)
  {
    raised = (power & 1) ? _mm256_mul_ps(raised, square) : raised;
    square = _mm256_mul_ps(square, square);
  }
  const Floats specular = _mm256_mul_ps(_mm256_mul_ps(Set(float(light.specular)), raised), segment.alpha);
  for (int c = 0; c < 3; ++c)
  {
    segment.colour[c] = _mm256_blendv_ps(segment.colour[c], _mm256_fmadd_ps(segment.colour[c], shade, specular), shaded);
  }
}

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 unsigned
PacketMarch<TLanes, kAdaptive>::SkipEmptySpace(const Fetched & sample, Floats started, Lanes & lanes, Fetched & inFlight)
{
  const unsigned running = unsigned(_mm256_movemask_ps(_mm256_andnot_ps(lanes.finished, started)));
  if (running == 0)
  {
    return 0;
  }
  const long long target = EmptyUntil(sample, running, lanes.finished, lanes.k);
  if (target < lanes.k || target == std::numeric_limits<long long>::max())
  {
    return 0;
  }
  lanes.k = target;
  const Floats jump = Lattice(lanes.k);
  const Floats moved = _mm256_andnot_ps(lanes.finished, started);
  Fetched      at;
  Fetch(jump, at);
  const PreparedLanes landed = m_Tables.Prepare(at.value);
  const auto place = [&](Floats & kept, Floats fresh) TFAD_AVX2 { kept = _mm256_blendv_ps(kept, fresh, moved); };
  place(lanes.previous.value, landed.value);
  place(lanes.previous.extinctionHigh, landed.extinctionHigh);
  place(lanes.previous.extinctionRest, landed.extinctionRest);
  place(lanes.tPrevious, jump);
  lanes.k = NextK(lanes.k, lanes.finished);
  Fetch(Lattice(lanes.k), inFlight); // the sample in flight was for the lattice point before the jump
  return unsigned(__builtin_popcount(running));
}

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 void
PacketMarch<TLanes, kAdaptive>::Advance(Floats moved, long long k, const int * cell)
{
  const Floats here = Set(float(k));
  const Floats crossed = _mm256_and_ps(moved, _mm256_cmp_ps(here, _mm256_load_ps(m_Lattices.pastFace), _CMP_GE_OQ));
  for (unsigned lanes = unsigned(_mm256_movemask_ps(crossed)); lanes != 0; lanes &= lanes - 1)
  {
    const int lane = __builtin_ctz(lanes);
    EnterBlock(lane, std::min(double(k) * m_Step, double(m_TExit[lane])));
  }
  // The stride's next multiple after k, unless the face comes first; never before k + 1.
  const Floats after = _mm256_add_ps(here, Set(1.0f)), stride = _mm256_load_ps(m_Lattices.stride);
  const Floats multiple = _mm256_mul_ps(_mm256_ceil_ps(_mm256_div_ps(after, stride)), stride);
  const Floats next = _mm256_max_ps(after, _mm256_min_ps(multiple, _mm256_load_ps(m_Lattices.pastFace)));
  _mm256_store_ps(m_Lattices.next, _mm256_blendv_ps(_mm256_load_ps(m_Lattices.next), next, moved));
  if (!m_Settings.emptySpaceSkipping)
  {
    return;
  }
  const auto & cells = m_Caster.m_Cells;
  for (unsigned lanes = unsigned(_mm256_movemask_ps(moved)); lanes != 0; lanes &= lanes - 1)
  {
    const int  lane = __builtin_ctz(lanes);
    const auto c = std::size_t(cell[lane]);
    if (!m_Caster.m_EmptyCell[c] || m_Lattices.landing[lane] == float(k))
    {
      continue;
    }
    const double exit = double(m_TExit[lane]);
    const double leave = m_Caster.LeaveEmpty(m_IndexRays[std::size_t(lane)],
                                             { c % cells[0], (c / cells[0]) % cells[1], c / (cells[0] * cells[1]) });
    const long long last = LatticeBelow(std::min(leave, exit), m_Step);
    if (last > k && double(last) * m_Step < exit && float(last) > m_Lattices.next[lane])
    {
      m_Lattices.next[lane] = m_Lattices.landing[lane] = float(last);
    }
  }
}

template <typename TLanes, bool kAdaptive>
void
PacketMarch<TLanes, kAdaptive>::EnterBlock(int lane, double t)
{
  // As the one-ray march locates a point (RayCaster::Locate): in double, clamped into the volume.
  const IndexRay &           ray = m_IndexRays[std::size_t(lane)];
  const double               exit = double(m_TExit[lane]);
  const glm::dvec3           p = ray.At(t);
  const auto &               cells = m_Caster.m_Cells;
  const std::array<std::size_t, 3> blocks{ (cells[0] + 1) / 2, (cells[1] + 1) / 2, (cells[2] + 1) / 2 };
  std::array<std::size_t, 3> box{};
  for (std::size_t axis = 0; axis < 3; ++axis)
  {
    const double voxel = std::min(std::max(p[int(axis)], 0.0), double(m_Caster.m_Geometry.size[axis] - 1));
    box[axis] = std::size_t(voxel) / kBlockSide;
  }
  const double leave = ray.Leave(box, kBlockSide, blocks);
  m_Lattices.stride[lane] = float(m_Caster.m_Interblock->Spacing((box[2] * blocks[1] + box[1]) * blocks[0] + box[0]));
  m_Lattices.pastFace[lane] = leave < exit ? float(LatticeBelow(leave, m_Step) + 1) : std::numeric_limits<float>::infinity();
}

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 long long
PacketMarch<TLanes, kAdaptive>::NextK(long long k, Floats finished) const
{
  if constexpr (!kAdaptive)
  {
    return k + 1;
  }
  // The smallest next point of the lanes still marching.
  Floats next = _mm256_blendv_ps(_mm256_load_ps(m_Lattices.next), Set(std::numeric_limits<float>::infinity()), finished);
  next = _mm256_min_ps(next, _mm256_permute2f128_ps(next, next, 1));
  next = _mm256_min_ps(next, _mm256_shuffle_ps(next, next, _MM_SHUFFLE(1, 0, 3, 2)));
  next = _mm256_min_ps(next, _mm256_shuffle_ps(next, next, _MM_SHUFFLE(2, 3, 0, 1)));
  const float earliest = _mm256_cvtss_f32(next);
  return earliest == std::numeric_limits<float>::infinity() ? k + 1 : static_cast<long long>(earliest);
}

template <typename TLanes, bool kAdaptive>
TFAD_AVX2 long long
PacketMarch<TLanes, kAdaptive>::EmptyUntil(const Fetched & sample, unsigned running, Floats finished, long long k) const
{
  const auto &          cells = m_Caster.m_Cells;
  const unsigned        finishedLanes = unsigned(_mm256_movemask_ps(finished));
  long long             target = std::numeric_limits<long long>::max();
  for (int lane = 0; lane < kLanes && target >= k; ++lane)
  {
    if (!(running >> lane & 1u))
    {
      if (!m_Done[lane] && !((finishedLanes >> lane) & 1u))
      {
        target = std::min(target, static_cast<long long>(m_FirstLattice[lane]) - 1); // waiting to start
      }
      continue;
    }
    const auto cell = std::size_t(sample.cell[lane]);
    if (!m_Caster.m_EmptyCell[cell])
    {
      return std::numeric_limits<long long>::min();
    }
    const std::array<std::size_t, 3> c{ cell % cells[0], (cell / cells[0]) % cells[1], cell / (cells[0] * cells[1]) };
    const double leave = std::min(m_Caster.LeaveEmpty(m_IndexRays[std::size_t(lane)], c), double(m_TExit[lane]));
    target = std::min(target, LatticeBelow(leave, m_Step));
  }
  return target;
}

TFAD_AVX2 void
RayCaster::MarchPacket(const Ray * rays, std::size_t count, float * const * pixels) const
{
  if (m_Interblock)
  {
    const PacketBlocks volume(*m_Interblock, m_Cells);
    if (m_Settings.adaptiveSampling)
    {
      PacketMarch<PacketBlocks, true>(*this, volume, rays, count).Run(pixels);
    }
    else
    {
      PacketMarch<PacketBlocks, false>(*this, volume, rays, count).Run(pixels);
    }
  }
  else
  {
    const PacketVolume volume(*m_Trilinear, m_Geometry.size, m_Cells);
    PacketMarch<PacketVolume, false>(*this, volume, rays, count).Run(pixels); // one lattice at full resolution
  }
}

} // namespace tfad
