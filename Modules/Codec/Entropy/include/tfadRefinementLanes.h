#ifndef tfadRefinementLanes_h
#define tfadRefinementLanes_h

#include "tfadCoefficientCoder.h"

#include <cstddef>
#include <cstdint>

namespace tfad::coefficients
{
/** \brief One refinement layer of kLanes blocks decoded at once, one block per vector lane.
 *
 * A block's refinement is one rANS chain: each coefficient waits on the state the one before it
 * left, through two dependent table loads, so one block keeps the core waiting (docs/Codec.md,
 * "Decoding blocks side by side"). Blocks are independent streams over the same tables, the same
 * scan and the same shifts, so kLanes of them step through the scan together: lane k holds block
 * k's state, its contexts come from its own coefficients, and its table entries are gathered.
 * The coefficients lie lane by lane (LaneIndex), so a neighbour of all the lanes is one load.
 * The bytes decoded are those of DecodeRefinement and Rescale, block by block.
 */
constexpr std::size_t kLanes = 32; ///< two vectors of 16 int32: the second hides the first's latency
/** int32 values of a lane block set: every position of the block array (kNoNeighbour + 1). */
constexpr std::size_t kLaneBlockValues = (std::size_t(kNoNeighbour) + 1) * kLanes;
/** Where block `lane`'s coefficient at `position` lies in a lane block set. */
constexpr std::size_t
LaneIndex(std::size_t position, std::size_t lane)
{
  return position * kLanes + lane;
}

/** A lane's rANS stream of the layer (its CRC already checked and cut off); size 0: the layer is
 *  empty for that block and only rescales it (Rescale). The lanes address their streams as 32-bit
 *  offsets from the lowest: streams more than 2 GiB apart (not one read buffer) fail their lanes. */
struct LaneStream
{
  const std::uint8_t * bytes = nullptr;
  std::size_t          size = 0;
};

/** True if this processor runs DecodeRefinementLanes (AVX-512 F and CD). */
bool RefinementLanesAvailable();

/** Blocks 0..count-1 (count <= kLanes; block arrays of kNoNeighbour + 1 values, the last zero)
 *  into a lane block set; of the lanes past `count`, those in a vector with a block are zero.
 *  Needs RefinementLanesAvailable(). */
void ToLanes(const std::int32_t * const * blocks, std::size_t count, std::int32_t * lanes);
/** The lanes in `which` (bit k: lane k) of a lane block set back into blocks[k], all but the
 *  last (zero) value. Needs RefinementLanesAvailable(). */
void FromLanes(const std::int32_t * lanes, std::uint32_t which, std::int32_t * const * blocks);

/** Where FromLanesClamped writes a lane's block: voxel (x, y, z), for x < columns, y < rows and
 *  z < planes (each at most 16), at origin + z * planeStride + y * rowStride + x. */
struct LaneDestination
{
  std::int16_t * origin = nullptr;
  std::size_t    columns = 0, rows = 0, planes = 0;
};
/** FromLanes of the lanes in `which` straight into int16 destinations (a volume's blocks), each
 *  value clamped to int16. Needs RefinementLanesAvailable(). */
void FromLanesClamped(const std::int32_t * lanes, std::uint32_t which, const LaneDestination * destinations,
                      std::size_t rowStride, std::size_t planeStride);

/** \brief Refines the blocks in lanes 0 .. count - 1 of `blocks` (kLaneBlockValues values,
 *  LaneIndex; count <= kLanes) by one layer: each lane as DecodeRefinement of streams[lane] would
 *  refine that block, or as Rescale would for an empty stream. Returns a bit per lane that
 *  fails: a value that cannot occur, a stream not consumed exactly (rans::Decoder::Finished), a
 *  coefficient leaving the coder's range; such a lane's values are then unspecified. The lanes
 *  past `count` are left unspecified too. Needs RefinementLanesAvailable(). */
std::uint32_t DecodeRefinementLanes(const LaneStream * streams, std::size_t count, const rans::SlotTable * tables,
                                    const Refinement & layer, std::int32_t * blocks);

} // namespace tfad::coefficients

#endif
