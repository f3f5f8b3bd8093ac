// The volume and the TF tables as the packet march reads them, kLanes points at a time, in the
// lane set of the file that includes this one (tfadPacketLanesAvx2.h or tfadPacketLanesAvx512.h,
// before it). Only functions marked TFAD_PACKET_TARGET use those lanes, and they run only where
// the CPU has them.
#include "tfadRayCaster.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace tfad::TFAD_PACKET_LANES
{
namespace
{
constexpr std::size_t kAlign = sizeof(Floats);

/** 1 - exp(-x) for x >= 0 per lane, as SegmentOpacity does for one (series below 0.125). */
TFAD_PACKET_TARGET inline Floats
OpacityOf(Floats x)
{
  x = Min(Max(x, Zero()), Set(87.0f));
  const Floats one = Set(1.0f);
  // Small depths: x (1 - x/2 (1 - x/3 (1 - x/4 (1 - x/5)))), no cancellation.
  Floats small = NegMulAdd(Set(0.2f), x, one);
  small = NegMulAdd(Mul(Set(0.25f), x), small, one);
  small = NegMulAdd(Mul(Set(1.0f / 3.0f), x), small, one);
  small = NegMulAdd(Mul(Set(0.5f), x), small, one);
  small = Mul(x, small);
  // Large: exp(-x) = 2^y, y = -x log2 e, as 2^round(y) times a degree-6 series of the rest.
  const Floats y = Mul(Set(-1.44269504088896f), x);
  const Floats power = Round(y);
  const Floats z = Mul(Sub(y, power), Set(0.693147180559945f));
  Floats       series = MulAdd(Set(1.0f / 720), z, Set(1.0f / 120));
  series = MulAdd(series, z, Set(1.0f / 24));
  series = MulAdd(series, z, Set(1.0f / 6));
  series = MulAdd(series, z, Set(0.5f));
  series = MulAdd(series, z, one);
  series = MulAdd(series, z, one);
  const Ints   bits = ShiftLeft<23>(Add(RoundToInts(power), SetInts(127)));
  const Floats large = NegMulAdd(series, BitsAsFloats(bits), one);
  return IfThenElse(Lt(x, Set(0.125f)), small, large);
}

/** The int16 values in the low and the high half of 32-bit pairs. */
TFAD_PACKET_TARGET inline Ints
LowHalf(Ints pairs)
{
  return ShiftRightArithmetic<16>(ShiftLeft<16>(pairs));
}
TFAD_PACKET_TARGET inline Ints
HighHalf(Ints pairs)
{
  return ShiftRightArithmetic<16>(pairs);
}

/** int16 voxels at `index` per lane, without reading past either end: 32-bit gathers, the
 *  last voxel taken as the high half of the pair before it. */
TFAD_PACKET_TARGET inline Floats
GatherVoxels(const std::int16_t * voxels, Ints index, Ints lastIndex)
{
  const Mask atLast = Eq(index, lastIndex);
  const Ints pairs = GatherPairs(voxels, IfThenElse(atLast, Sub(index, SetInts(1)), index));
  return ToFloats(IfThenElse(atLast, HighHalf(pairs), LowHalf(pairs)));
}

/** table[index] per lane. */
TFAD_PACKET_TARGET inline Floats
Lookup(const std::vector<float> & table, Ints index)
{
  return Gather(table.data(), index);
}

/** Trilinear interpolation per lane of the corners v[dx + 2 dy + 4 dz] at fractions f. */
TFAD_PACKET_TARGET inline Floats
Trilinear(const Floats * f, const Floats * v)
{
  const Floats c00 = MulAdd(f[0], Sub(v[1], v[0]), v[0]);
  const Floats c10 = MulAdd(f[0], Sub(v[3], v[2]), v[2]);
  const Floats c01 = MulAdd(f[0], Sub(v[5], v[4]), v[4]);
  const Floats c11 = MulAdd(f[0], Sub(v[7], v[6]), v[6]);
  const Floats c0 = MulAdd(f[1], Sub(c10, c00), c00);
  const Floats c1 = MulAdd(f[1], Sub(c11, c01), c01);
  return MulAdd(f[2], Sub(c1, c0), c0);
}

/** The empty-space cell (RayCaster::kCellSide voxels) of voxel coordinates per lane, as a linear
 *  index into a grid of cellsX x cellsY x ... cells. */
TFAD_PACKET_TARGET inline Ints
CellOf(const Ints * whole, Ints cellsX, Ints cellsY)
{
  static_assert(RayCaster::kCellSide == 8, "cells are found by a shift");
  const Ints y = Add(ShiftRight<3>(whole[1]), Mul(ShiftRight<3>(whole[2]), cellsY));
  return Add(ShiftRight<3>(whole[0]), Mul(y, cellsX));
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
  TFAD_PACKET_TARGET void Locate(Floats value, Ints & index, Floats & f) const
  {
    const Floats u = Min(Max(Sub(value, low), Zero()), last);
    index = Min(Truncate(u), lastCell);
    f = Sub(u, ToFloats(index));
  }

  TFAD_PACKET_TARGET PreparedLanes Prepare(Floats value) const
  {
    Ints   i;
    Floats f;
    Locate(value, i, f);
    const Floats ta = Lookup(t.tau, i), dt = Sub(Lookup(t.tau, Add(i, SetInts(1))), ta);
    // Within one unit tau is linear: T is a polynomial in f.
    const Floats part = Mul(f, MulAdd(Mul(Set(0.5f), f), dt, ta));
    return { value, Lookup(t.extinctionHigh, i), Add(Lookup(t.extinctionLow, i), part) };
  }

  /** K, the integral of colour x tau, up to each lane's value: only where a segment has opacity. */
  TFAD_PACKET_TARGET void ColourIntegral(Floats value, Floats k[3]) const
  {
    Ints   i;
    Floats f;
    Locate(value, i, f);
    const Ints   next = Add(i, SetInts(1));
    const Floats ta = Lookup(t.tau, i), dt = Sub(Lookup(t.tau, next), ta);
    const Floats f2 = Mul(Set(0.5f), Mul(f, f));
    const Floats f3 = Mul(Set(1.0f / 3.0f), Mul(f, Mul(f, f)));
    for (int c = 0; c < 3; ++c)
    {
      const Floats ca = Lookup(t.colour[c], i), dc = Sub(Lookup(t.colour[c], next), ca);
      Floats       part = Mul(f, Mul(ca, ta));
      part = MulAdd(f2, MulAdd(ca, dt, Mul(ta, dc)), part);
      part = MulAdd(f3, Mul(dc, dt), part);
      k[c] = Add(Lookup(t.colourIntegral[c], i), part);
    }
  }

  /** The TF at a value, linear between entries (PointClassifier::At): colour and tau. */
  TFAD_PACKET_TARGET void PointAt(Floats value, Floats colour[3], Floats & tau) const
  {
    Ints   i;
    Floats f;
    Locate(value, i, f);
    const Ints next = Add(i, SetInts(1));
    const auto lerp = [&](const std::vector<float> & table) TFAD_PACKET_TARGET {
      const Floats a = Lookup(table, i);
      return MulAdd(f, Sub(Lookup(table, next), a), a);
    };
    tau = lerp(t.tau);
    for (int c = 0; c < 3; ++c)
    {
      colour[c] = lerp(t.colour[c]);
    }
  }
};

/** The full-resolution volume as TrilinearSampler sees it, kLanes points at a time. */
class PacketVolume
{
public:
  TFAD_PACKET_TARGET PacketVolume(const TrilinearSampler & sampler, const std::array<std::size_t, 3> & size,
                                  const std::array<std::size_t, 3> & cells)
    : m_Voxels(sampler.Voxels())
    , m_Dx(size[0] > 1 ? 1 : 0)
    , m_Dy(size[1] > 1 ? int(size[0]) : 0)
    , m_Dz(size[2] > 1 ? int(size[0] * size[1]) : 0)
    , m_Nx(SetInts(int(size[0])))
    , m_Nxy(SetInts(int(size[0] * size[1])))
    , m_CellsX(SetInts(int(cells[0])))
    , m_CellsY(SetInts(int(cells[1])))
    , m_LastVoxel(SetInts(int(size[0] * size[1] * size[2] - 1)))
  {
    for (std::size_t axis = 0; axis < 3; ++axis)
    {
      m_Last[axis] = Set(float(size[axis] - 1));
      m_LastCorner[axis] = SetInts(std::max(int(size[axis]) - 2, 0));
    }
  }

  /** Trilinear interpolation at each lane's point (clamped into the voxel centres), and the
   *  linear index of the empty-space cell (RayCaster::kCellSide voxels) each point lies in. */
  TFAD_PACKET_TARGET Floats Sample(Floats x, Floats y, Floats z, int * cellIndex) const
  {
    const Floats p[3] = { Min(Max(x, Zero()), m_Last[0]), Min(Max(y, Zero()), m_Last[1]),
                          Min(Max(z, Zero()), m_Last[2]) };
    Ints   whole[3], i[3];
    Floats f[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      whole[axis] = Truncate(p[axis]);
      i[axis] = Min(whole[axis], m_LastCorner[axis]);
      f[axis] = Sub(p[axis], ToFloats(i[axis]));
    }
    Store(CellOf(whole, m_CellsX, m_CellsY), cellIndex);
    const Ints o = Add(Add(i[0], Mul(i[1], m_Nx)), Mul(i[2], m_Nxy));
    Floats     v[8]; // corner (dx, dy, dz) at dx + 2 dy + 4 dz
    const int  rows[4] = { 0, m_Dy, m_Dz, m_Dz + m_Dy };
    for (int row = 0; row < 4; ++row)
    {
      const Ints at = Add(o, SetInts(rows[row]));
      if (m_Dx == 1)
      {
        // x neighbours are adjacent: one 32-bit gather reads both (never the last voxel's pair:
        // the lower corner is at most the next to last along x).
        const Ints pairs = GatherPairs(m_Voxels, at);
        v[2 * row] = ToFloats(LowHalf(pairs));
        v[2 * row + 1] = ToFloats(HighHalf(pairs));
      }
      else
      {
        v[2 * row] = v[2 * row + 1] = GatherVoxels(m_Voxels, at, m_LastVoxel);
      }
    }
    return Trilinear(f, v);
  }

private:
  const std::int16_t * m_Voxels;
  int                  m_Dx, m_Dy, m_Dz;
  Ints                 m_Nx, m_Nxy, m_CellsX, m_CellsY, m_LastVoxel;
  Floats               m_Last[3];
  Ints                 m_LastCorner[3];
};

/** What the packets read of a block, per lane. */
struct BlockFields
{
  Ints   side, firstSample;
  Mask   discarded;
  Floats inverseSpacing, standIn;
};

/** A multiresolution volume as InterblockSampler sees it, kLanes points at a time: the points
 *  alone in their block interpolate its samples here; points in a gap take the sampler's blend.
 *  One per packet (it keeps the fields of the blocks its last samples lay in). */
class PacketBlocks
{
public:
  TFAD_PACKET_TARGET PacketBlocks(const InterblockSampler & sampler, const std::array<std::size_t, 3> & cells)
    : m_Sampler(sampler)
    , m_Arrays(sampler.Arrays())
    , m_CellsX(SetInts(int(cells[0])))
    , m_CellsY(SetInts(int(cells[1])))
    , m_BlocksX(SetInts(int(m_Arrays.blocks[0])))
    , m_BlocksY(SetInts(int(m_Arrays.blocks[1])))
    , m_LastSample(SetInts(int(m_Arrays.poolSize) - 1))
    , m_Stride{ SetInts(1), SetInts(int(m_Arrays.blocks[0])), SetInts(int(m_Arrays.blocks[0] * m_Arrays.blocks[1])) }
    , m_CachedBlock(SetInts(-1))
  {
    for (std::size_t axis = 0; axis < 3; ++axis)
    {
      m_Last[axis] = Set(m_Arrays.last[axis]);
      m_LastBlock[axis] = SetInts(int(m_Arrays.blocks[axis]) - 1);
    }
  }

  TFAD_PACKET_TARGET Floats Sample(Floats x, Floats y, Floats z, int * cellIndex) const
  {
    const Point         point = Locate(x, y, z, cellIndex);
    const BlockFields & fields = FieldsOf(point.b);
    // Along each axis a point is alone in its block up to the block's last voxel, 16 B + 15, or
    // up to its end with a complete apron (side 17).
    const Ints alone = IfThenElse(Eq(fields.side, SetInts(int(kBlockSide) + 1)), SetInts(int(kBlockSide)),
                                  SetInts(int(kBlockSide) - 1));
    Gaps       gaps;
    for (int axis = 0; axis < 3; ++axis)
    {
      gaps.rampStart[axis] = ToFloats(Add(ShiftLeft<4>(point.block[axis]), alone));
      gaps.along[axis] = Gt(point.p[axis], gaps.rampStart[axis]);
    }
    Floats     value = Own(point.p, point.block, fields, AllTrue());
    const Mask gap = Or(gaps.along[0], Or(gaps.along[1], gaps.along[2]));
    if (Bits(gap) == 0)
    {
      return value; // most packets: every point alone in its block
    }
    const Mask single = RampAlongOneAxis(point, gaps, value);
    // In the gaps of two or three axes: InterblockSampler::Blend in the lanes.
    const Mask     blended = AndNot(single, gap);
    const unsigned lanes = Bits(blended);
    if (lanes == 0)
    {
      return value;
    }
    if (__builtin_popcount(lanes) <= 2)
    {
      // A lane or two (at the edges of fine blocks): the sampler itself is cheaper than eight
      // masked block reads.
      return SamplerInLanes(point, lanes, value);
    }
    return IfThenElse(blended, BlendCorners(point, gaps, blended), value);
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
    Floats rampStart[3];
    Mask   along[3];
  };

  /** The points and their blocks; stores the empty-space cell each lies in at `cellIndex`. */
  TFAD_PACKET_TARGET Point Locate(Floats x, Floats y, Floats z, int * cellIndex) const
  {
    Point point{ { Min(Max(x, Zero()), m_Last[0]), Min(Max(y, Zero()), m_Last[1]), Min(Max(z, Zero()), m_Last[2]) },
                 {},
                 {} };
    Ints whole[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      whole[axis] = Truncate(point.p[axis]);
      point.block[axis] = Min(ShiftRight<4>(whole[axis]), m_LastBlock[axis]); // kBlockSide = 16
    }
    Store(CellOf(whole, m_CellsX, m_CellsY), cellIndex);
    point.b = Add(point.block[0], Mul(Add(point.block[1], Mul(point.block[2], m_BlocksY)), m_BlocksX));
    return point;
  }

  /** The fields of the blocks `b`: consecutive samples of a packet mostly stay in the same
   *  blocks, so their fields are kept. */
  TFAD_PACKET_TARGET const BlockFields & FieldsOf(Ints b) const
  {
    if (Bits(Eq(b, m_CachedBlock)) != kAllLanes)
    {
      m_Cached = Fields(b);
      m_CachedBlock = b;
    }
    return m_Cached;
  }

  /** The lanes in the gap along one axis only take the ramp from their block to the next along
   *  it (InterblockSampler::At's shortcut), into `value`; returns those lanes. */
  TFAD_PACKET_TARGET Mask RampAlongOneAxis(const Point & point, const Gaps & gaps, Floats & value) const
  {
    const Ints one = SetInts(1);
    Mask       single = NoneTrue();
    Floats     t = Zero();
    Ints       next = point.b, nextBlock[3] = { point.block[0], point.block[1], point.block[2] };
    for (int axis = 0; axis < 3; ++axis)
    {
      const Mask   others = Or(gaps.along[(axis + 1) % 3], gaps.along[(axis + 2) % 3]);
      const Mask   onlyThis = AndNot(others, gaps.along[axis]);
      const Mask   ramp = And(onlyThis, Gt(m_LastBlock[axis], point.block[axis])); // and a next block
      const Floats along = Min(Max(Sub(point.p[axis], gaps.rampStart[axis]), Zero()), Set(1.0f));
      t = IfThenElse(ramp, along, t);
      next = IfThenElse(ramp, Add(point.b, m_Stride[axis]), next);
      nextBlock[axis] = IfThenElse(ramp, Add(point.block[axis], one), nextBlock[axis]);
      single = Or(single, onlyThis);
    }
    const Mask ramping = And(single, Gt(t, Zero()));
    if (Bits(ramping) != 0)
    {
      const Floats other = Own(point.p, nextBlock, NeighbourFields(next), ramping);
      value = IfThenElse(ramping, MulAdd(t, Sub(other, value), value), value);
    }
    return single;
  }

  /** `value`, with the lanes of `lanes` taken from the one-point sampler. */
  TFAD_PACKET_TARGET Floats SamplerInLanes(const Point & point, unsigned lanes, Floats value) const
  {
    alignas(kAlign) float values[kLanes], px[kLanes], py[kLanes], pz[kLanes];
    alignas(kAlign) int   blocks[kLanes];
    Store(value, values);
    Store(point.p[0], px);
    Store(point.p[1], py);
    Store(point.p[2], pz);
    Store(point.b, blocks);
    for (int lane = 0; lane < kLanes; ++lane)
    {
      if (lanes >> lane & 1u)
      {
        values[lane] = m_Sampler.At(std::size_t(blocks[lane]), px[lane], py[lane], pz[lane]);
      }
    }
    return Load(values);
  }

  /** InterblockSampler::Blend in the lanes of `blended`: the blocks at and after each point's
   *  weighted by the ramps of their rows. */
  TFAD_PACKET_TARGET Floats BlendCorners(const Point & point, const Gaps & gaps, Mask blended) const
  {
    const Ints one = SetInts(1);
    Ints       candidate[8], coordinates[8][3];
    Mask       inside[8];
    for (unsigned corner = 0; corner < 8; ++corner)
    {
      candidate[corner] = point.b;
      inside[corner] = blended;
      for (int axis = 0; axis < 3; ++axis)
      {
        coordinates[corner][axis] = point.block[axis];
        if (corner >> axis & 1u)
        {
          inside[corner] = And(inside[corner], Gt(m_LastBlock[axis], point.block[axis]));
          candidate[corner] = Add(candidate[corner], m_Stride[axis]);
          coordinates[corner][axis] = Add(point.block[axis], one);
        }
      }
      // Outside the volume the candidate is never read: gather block 0's field instead.
      candidate[corner] = IfThenElseZero(inside[corner], candidate[corner]);
    }
    Floats weighted = Zero(), total = Zero();
    for (unsigned corner = 0; corner < 8; ++corner)
    {
      Floats weight = IfThenElseZero(inside[corner], Set(1.0f));
      for (int axis = 0; axis < 3; ++axis)
      {
        // The ramp across the last voxel of the lower block along this axis.
        const bool   upper = corner >> axis & 1u;
        const Mask   ramps = And(gaps.along[axis], Gt(m_LastBlock[axis], point.block[axis]));
        const Floats across = Min(Sub(point.p[axis], gaps.rampStart[axis]), Set(1.0f));
        const Floats w = upper ? IfThenElseZero(ramps, across) : IfThenElse(ramps, Sub(Set(1.0f), across), Set(1.0f));
        weight = Mul(weight, w);
      }
      const Mask reads = Gt(weight, Zero());
      if (Bits(reads) != 0)
      {
        weighted = MulAdd(weight, Own(point.p, coordinates[corner], NeighbourFields(candidate[corner]), reads), weighted);
        total = Add(total, weight);
      }
    }
    return Div(weighted, Max(total, Set(1e-30f)));
  }

  TFAD_PACKET_TARGET BlockFields Fields(Ints b) const
  {
    BlockFields f;
    f.side = Gather(m_Arrays.side.data(), b);
    f.discarded = NonZero(Gather(m_Arrays.discarded.data(), b));
    f.firstSample = Gather(m_Arrays.firstSample.data(), b);
    f.inverseSpacing = Lookup(m_Arrays.inverseSpacing, b);
    f.standIn = Lookup(m_Arrays.standIn, b);
    return f;
  }

  /** The fields of a block read for the blend at another block's points: at most 16 samples
   *  per axis, its apron left to its own points (InterblockSampler::Own). */
  TFAD_PACKET_TARGET BlockFields NeighbourFields(Ints b) const
  {
    BlockFields f = Fields(b);
    f.side = Min(f.side, SetInts(int(kBlockSide)));
    return f;
  }

  /** Each lane's point interpolated in the samples of its block (coordinates `block`), clamped
   *  into the block's sample box (InterblockSampler::Own); samples are read only in the lanes
   *  of `lanes`, a discarded block gives its stand-in. */
  TFAD_PACKET_TARGET Floats Own(const Floats * p, const Ints * block, const BlockFields & fields, Mask lanes) const
  {
    const Ints side = fields.side;
    const Ints one = SetInts(1);
    const Mask read = AndNot(fields.discarded, lanes);
    if (Bits(Gt(side, one)) == 0)
    {
      // Every lane in a block of one value (L1 or discarded, as in the space around tissue):
      // one read of its sample instead of eight corners.
      Floats value, unused;
      Pair(fields.firstSample, read, ZeroInts(), value, unused);
      return IfThenElse(fields.discarded, fields.standIn, value);
    }
    const Floats inverse = fields.inverseSpacing;
    const Ints   dx = Min(Sub(side, one), one); // 0 in a one-sample block
    const Floats top = ToFloats(Sub(side, one));
    const Ints   corner = Max(Sub(side, SetInts(2)), ZeroInts());
    Ints         i[3];
    Floats       f[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const Floats origin = ToFloats(ShiftLeft<4>(block[axis]));
      const Floats u = Min(Max(Mul(Sub(p[axis], origin), inverse), Zero()), top);
      i[axis] = Min(Truncate(u), corner);
      f[axis] = Sub(u, ToFloats(i[axis]));
    }
    // Rows in the pool: side samples, 17 for an L16 block (its apron, complete or not).
    const Ints rowLength = IfThenElse(Eq(side, SetInts(int(kBlockSide))), SetInts(int(kBlockSide) + 1), side);
    const Ints dy = Mul(rowLength, dx), dz = Mul(rowLength, dy);
    const Ints o = Add(fields.firstSample, Add(i[0], Mul(rowLength, Add(i[1], Mul(rowLength, i[2])))));
    Floats     v[8]; // corner (dx, dy, dz) at dx + 2 dy + 4 dz
    const Ints rows[4] = { o, Add(o, dy), Add(o, dz), Add(o, Add(dy, dz)) };
    for (int row = 0; row < 4; ++row)
    {
      Pair(rows[row], read, dx, v[2 * row], v[2 * row + 1]);
    }
    return IfThenElse(fields.discarded, fields.standIn, Trilinear(f, v));
  }

  /** The samples at `index` and the next along x (the same one where dx is 0), in the lanes of
   *  `read` only; the pool's last sample is read as the high half of the pair before it. */
  TFAD_PACKET_TARGET void Pair(Ints index, Mask read, Ints dx, Floats & first, Floats & second) const
  {
    const Mask atLast = Eq(index, m_LastSample);
    const Ints pairs = GatherPairs(read, m_Arrays.pool, IfThenElse(atLast, Sub(index, SetInts(1)), index));
    const Ints high = HighHalf(pairs);
    const Ints a = IfThenElse(atLast, high, LowHalf(pairs));
    first = ToFloats(a);
    second = ToFloats(IfThenElse(Eq(dx, SetInts(1)), high, a));
  }

  const InterblockSampler &              m_Sampler;
  const InterblockSampler::BlockArrays & m_Arrays;
  Ints                                   m_CellsX, m_CellsY, m_BlocksX, m_BlocksY, m_LastSample;
  Ints                                   m_Stride[3]; ///< to the next block along each axis
  Floats                                 m_Last[3];
  Ints                                   m_LastBlock[3];
  mutable Ints                           m_CachedBlock; ///< the blocks of m_Cached, per lane
  mutable BlockFields                    m_Cached{};
};
} // namespace
} // namespace tfad::TFAD_PACKET_LANES
