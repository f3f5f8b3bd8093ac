#ifndef tfadSegments_h
#define tfadSegments_h

#include "tfadLifting53.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace tfad
{
/** Coefficient buffer of one block: 16^3 values plus the always-zero neighbour slot. */
using BlockCoefficients = std::array<std::int32_t, kBlockVoxels + 1>;

/** \brief One stored piece of a block: a part (0..4, L1..L16) at a precision layer.
 *
 * Layer 0 of L8 and L16 is coarse, layers 1.. refine it; L1, L2 and L4 have layer 0 only.
 * A block stores its segments in the order of kSegments, which is also the decoding order:
 * every coarse part first, then layer by layer. So the contexts of a segment never depend on
 * which later segments a reader takes, and a block at (L16, precision p) is one prefix.
 */
struct Segment
{
  std::size_t part;
  std::size_t layer;
};
constexpr std::size_t                        kSegmentCount = 3 + 2 * kPrecisionCount;
constexpr std::array<Segment, kSegmentCount> kSegments{ { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 }, { 4, 0 },
                                                          { 3, 1 }, { 4, 1 }, { 3, 2 }, { 4, 2 } } };
/** True for the parts that have precision layers (L8 and L16). */
constexpr bool IsLayered(std::size_t part) { return part >= 3; }
/** True if a block read at (level, precision) reads the segment. */
constexpr bool
Reads(const Segment & segment, Level level, std::size_t precision)
{
  return segment.part < PartCount(level) && segment.layer <= precision;
}

/** \brief The shift (low bits dropped) of L8's and L16's coefficients after each layer:
 *  [0] for L8, [1] for L16, [.][layer]; non-increasing, ending at 0, steps of at most
 *  coefficients::kMaxRefinementBits. All zero: no layers (everything in the coarse one). */
using LayerShifts = std::array<std::array<std::uint8_t, kPrecisionCount>, 2>;
/** The writer's default: precision 0 reads L8's and L16's details at steps 32 and 64, precision 1
 *  at 4 and 8 (measured against 3,1,0 / 4,2,0 on real CT, docs/Lod.md). */
constexpr LayerShifts kDefaultLayerShifts{ { { 5, 2, 0 }, { 6, 3, 0 } } };
constexpr LayerShifts kNoLayerShifts{};
/** The shift of a part after a layer; 0 for the parts without layers. */
inline unsigned
ShiftAfter(const LayerShifts & shifts, std::size_t part, std::size_t layer)
{
  return IsLayered(part) ? shifts[part - 3][layer] : 0u;
}
/** A coefficient held at a layer's shift put back at full scale: the midpoint of the bits left
 *  out, 0 staying 0 (the dead-zone quantiser of WQ with step 2^shift). */
inline std::int32_t
FromLayer(std::int32_t v, unsigned shift)
{
  // Without branches on the sign (random for noise): +middle, -middle or 0 by masks.
  const std::int32_t middle = ((std::int32_t(1) << shift) - 1) / 2;
  const std::int32_t sign = v >> 31; // 0 or -1
  return v * (std::int32_t(1) << shift) + (((middle ^ sign) - sign) & -std::int32_t(v != 0));
}

/** Calls visit(first, end) for each run along x of the part's positions in the block array
 *  (the set PartScan lists), row by row: loops over a run vectorise, PartScan's order does not. */
template <typename TVisit>
void
ForEachRunOfPart(std::size_t part, TVisit && visit)
{
  const std::size_t side = Side(LevelOfPart(part)), inner = side / 2;
  for (std::size_t z = 0; z < side; ++z)
    for (std::size_t y = 0; y < side; ++y)
    {
      const std::size_t row = (z * kBlockSide + y) * kBlockSide;
      visit(row + ((z < inner && y < inner) ? inner : 0), row + side);
    }
}

/** Empty if the shifts are valid, else what is wrong. */
std::string CheckLayerShifts(const LayerShifts & shifts);

/** \brief What a block read at (level, precision) holds, made from its quantised coefficients
 *  held exactly or at a finer precision: L8's and L16's up to the level taken to the
 *  precision's shift, at the midpoint, as DecodeSegments gives them. */
void ApplyPrecision(BlockCoefficients & block, const LayerShifts & shifts, Level level, std::size_t precision);

} // namespace tfad

#endif
