#ifndef tfadPriorityScheme_h
#define tfadPriorityScheme_h

#include "tfadBlockGrid.h"
#include "tfadLevel.h"
#include "tfadSignificance.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tfad
{
/** Bytes a block reads at each read state (its segments), indexed as kReadStates. 32 bits
 *  hold any block (its parts have 16-bit lengths), and a fresh selection of a 512^3 volume
 *  then faults 1.2 MB fewer pages. */
using StateBytes = std::array<std::uint32_t, kReadStateCount>;

/** \brief A per-block state map (level and precision) and what it costs; distribution counts the blocks per level. */
struct LevelSelection
{
  std::vector<Level>         levels;
  std::vector<std::uint8_t>  precisions; ///< per block; kExactPrecision for the levels without layers
  std::vector<std::int16_t>  standIns;   ///< per block, the value a discarded one is filled with (LodSelector sets them)
  LevelCounts                distribution;
  std::uint64_t              dataBytes = 0; ///< of the selected blocks' segments
  bool                       budgetMet = true;

  BlockState StateOf(std::size_t block) const { return { levels[block], precisions[block] }; }
  void       Set(std::size_t block, BlockState state)
  {
    levels[block] = state.level;
    precisions[block] = state.precision;
  }
  /** Blocks whose L8 or L16 is read below exact precision. */
  std::size_t ReducedPrecisionCount() const;
  void        Count();
};

/** \brief The states a selection may choose: all, or (without precision layers) only the exact ones. */
struct StateChoice
{
  bool precisionLayers = true;

  bool Allows(std::size_t state) const { return precisionLayers || kReadStates[state].precision == kExactPrecision; }
};

/** \brief The blocks without content that touch a block with content (26 neighbours): what the
 *  renderer's interpolation reaches across a kept block's faces, edges and corners. */
std::vector<bool> InterpolationApron(const BlockGrid & grid, const std::vector<BlockClass> & classes);

/** \brief The start of every scheme: blocks without content discarded, the rest at L1.
 *
 * A discarded block in `apron` (a neighbour of content, whose values the renderer's
 * interpolation reaches) is read at L1 instead, so borders blend with its own coarse values.
 */
LevelSelection InitialSelection(const std::vector<BlockClass> & classes, const std::vector<StateBytes> & bytes,
                                const std::vector<bool> & apron = {});

/** \brief HQ and Fast priority (sec. 3.2, with precision states): the best gain per byte first.
 *
 * The states that the choice allows of each block read from the start (InitialSelection) form
 * points (bytes read, s); from L1 the
 * block can only profit along the lower convex hull of those points, whose steps have falling
 * gains Δs / Δbytes (docs/Method.md, "Priority"). Every step of every block
 * is sorted once by gain (ties: lower block first); the sorted steps are applied in order, a
 * block's in its hull's order, while they fit the budget; a step that does not fit ends its
 * block's rise, the others go on. This is the paper's HQ queue (each block's best transition
 * from its current state, states skipped where they do not pay) for any number of states, in
 * one sort as its Fast scheme; the schemes differ in their significance.
 */
LevelSelection Prioritize(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
                          const std::vector<StateBytes> & bytes, std::uint64_t dataBudget, StateChoice choice = {},
                          const std::vector<bool> & apron = {});

/** \brief Every block's steps along its hull, gains falling: block b's are [first[b], first[b + 1]).
 *
 * Weighting a block's significance (occlusion) scales its gains and keeps its hull, so a
 * viewpoint change ranks the same steps again without rebuilding them.
 */
struct BlockHulls
{
  std::vector<std::uint32_t> first;
  std::vector<double>        gains;
  std::vector<std::uint8_t>  states; ///< the state each step reaches (kReadStates)
};
BlockHulls Hulls(const std::vector<Significance> & s, const std::vector<StateBytes> & bytes, StateChoice choice = {});

/** The sort keys of Prioritize, kept by a caller that ranks again (a viewpoint change). */
struct QueueWorkspace
{
  std::vector<std::uint64_t> keys, buffer;
};

/** Prioritize with the hulls made already and each block's gains times weights[b] (none: 1);
 *  a step of weighted gain 0 is never applied. */
LevelSelection Prioritize(const std::vector<BlockClass> & classes, const BlockHulls & hulls,
                          const std::vector<float> & weights, const std::vector<StateBytes> & bytes,
                          std::uint64_t dataBudget, const std::vector<bool> & apron = {},
                          QueueWorkspace * workspace = nullptr);

/** \brief Virtually lossless: each block read from the start (InitialSelection) at its cheapest
 *  allowed state whose largest voxel ΔE (`peak`, HighQualitySignificance) is at most `threshold`. */
LevelSelection VirtuallyLossless(const std::vector<BlockClass> & classes, const std::vector<Significance> & peak,
                                 const std::vector<StateBytes> & bytes, double threshold, StateChoice choice = {},
                                 const std::vector<bool> & apron = {});

/** Every block at one level, exact (Uni: 8; full: 16); discarded only where `shown` (if not
 *  empty) says the image cannot show it. */
LevelSelection Uniform(std::size_t blocks, Level level, const std::vector<StateBytes> & bytes,
                       const std::vector<bool> & shown = {});

} // namespace tfad

#endif
