#ifndef tfadPriorityScheme_h
#define tfadPriorityScheme_h

#include "tfadLevel.h"
#include "tfadSignificance.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tfad
{
/** Bytes a block reads at each read level (its prefix), indexed by PartIndex. */
using LevelBytes = std::array<std::uint64_t, kReadLevelCount>;

/** \brief A per-block level map and what it costs; distribution counts the blocks per level. */
struct LevelSelection
{
  std::vector<Level>         levels;
  std::vector<std::int16_t>  standIns; ///< per block, the value a discarded one is filled with (LodSelector sets them)
  LevelCounts                distribution;
  std::uint64_t              dataBytes = 0; ///< of the selected block prefixes
  bool                       budgetMet = true;

  void Count();
};

/** The start of every scheme: no content discarded, the rest at L1. */
LevelSelection InitialSelection(const std::vector<BlockClass> & classes, const std::vector<LevelBytes> & bytes);

/** \brief The HQ priority scheme (sec. 3.2), iterative.
 *
 * Each varying block has one queue entry, its best transition from its current level to
 * any higher one by Δs = (s(from) - s(to)) / (N_to - N_from), N the voxels of a level. The
 * best entry is applied while its bytes fit the budget; the block's next best transition is
 * then queued. Ties go to the lower block index and, within a block, to the smaller jump.
 */
LevelSelection PrioritizeHighQuality(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
                                     const std::vector<LevelBytes> & bytes, std::uint64_t dataBudget);

/** \brief The Fast priority scheme (sec. 3.2), one pass.
 *
 * All six transitions without L2 (1->4, 1->8, 1->16, 4->8, 4->16, 8->16) of every varying
 * block are sorted by Δs once; a transition whose predecessor (a transition reaching its
 * start level) could come later is given a Δs just below its predecessor's. The sorted list
 * is traversed, skipping transitions that do not start at the block's current level, until
 * the next one does not fit the budget.
 */
LevelSelection PrioritizeFast(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
                              const std::vector<LevelBytes> & bytes, std::uint64_t dataBudget);

/** Virtually lossless: every block with non-zero significance at L16, constant ones at L1. */
LevelSelection VirtuallyLossless(const std::vector<BlockClass> & classes, const std::vector<Significance> & s,
                                 const std::vector<LevelBytes> & bytes);

/** Every block at one level (Uni: 8; full: 16), nothing discarded. */
LevelSelection Uniform(std::size_t blocks, Level level, const std::vector<LevelBytes> & bytes);

} // namespace tfad

#endif
