#ifndef tfadMultiresolutionVolume_h
#define tfadMultiresolutionVolume_h

#include "tfadBlockGrid.h"
#include "tfadLargeBufferAllocator.h"
#include "tfadLevel.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tfad
{
/** \brief A volume held block by block, each block at its own level: one pool and a small index.
 *
 * Block b at level L holds Side(L)^3 stored values, x fastest, sample (i, j, k) centred on
 * voxel (i, j, k) * 16 / Side(L) of the block (the 5/3 low-pass values); a discarded block
 * holds none, only its stand-in value. A block at L16 holds 17^3: its 16^3 voxels and an apron,
 * the first voxel of the blocks after it along each axis (i, j or k = 16), so that trilinear
 * interpolation across its far faces reads one block. The apron holds what those blocks hold
 * there: the voxel of an L16 block, the value of an L1 block, the stand-in of a discarded one;
 * beyond the volume's blocks it repeats the block's own last voxel. Where a block after it is
 * at L2, L4 or L8 (whose values between its samples are not stored values) that part of the
 * apron repeats the block's own voxel too, and HasCompleteApron is false.
 * Memory: the resident samples x 2 bytes plus the index, two values per block (its range), two
 * per octant of a block (what its points interpolate from) and whether its apron is complete
 * (MemoryBytes). Filled and updated by UpdateMultiresolutionVolume
 * (LOD/LevelSelection).
 */
class MultiresolutionVolume
{
public:
  /** The resident samples, block after block (huge pages: filling it faults far fewer pages). */
  using SamplePool = std::vector<std::int16_t, LargeBufferAllocator<std::int16_t>>;

  struct Entry
  {
    std::uint64_t offset = 0; ///< of the block's first sample in the pool
    Level         level = Level::Discarded;
    std::int16_t  standIn = 0; ///< the value a discarded block stands for
    std::uint8_t  precision = kExactPrecision; ///< of L8's and L16's details (tfadLevel.h)
  };

  /** The smallest and largest value a block holds (its stand-in for a discarded block). */
  struct ValueRange
  {
    std::int16_t low = 0, high = 0;
  };

  MultiresolutionVolume() = default;
  explicit MultiresolutionVolume(const BlockGrid & grid)
    : m_Grid(grid)
    , m_Index(grid.BlockCount())
    , m_Ranges(grid.BlockCount())
    , m_OctantRanges(grid.BlockCount())
    , m_CompleteApron(grid.BlockCount(), 0)
  {}

  const BlockGrid &            Grid() const { return m_Grid; }
  const Entry &                At(std::size_t block) const { return m_Index[block]; }
  Level                        LevelOf(std::size_t block) const { return m_Index[block].level; }
  BlockState                   StateOf(std::size_t block) const { return { m_Index[block].level, m_Index[block].precision }; }
  /** The block's samples, or null for a discarded block. */
  const std::int16_t *         Samples(std::size_t block) const
  {
    return m_Index[block].level == Level::Discarded ? nullptr : m_Pool.data() + m_Index[block].offset;
  }
  const ValueRange &           RangeOf(std::size_t block) const { return m_Ranges[block]; }
  /** \brief The values the block's own samples give a point of its octant `octant` (8^3 voxels,
   *  bit 0, 1, 2: the upper half along x, y, z), faces included: the range of the samples
   *  trilinear interpolation reads there (within its sample box, with the apron of an L16 block
   *  whose apron is complete). Tighter than RangeOf for the renderer's 8^3 empty-space cells. */
  const ValueRange &           OctantRange(std::size_t block, std::size_t octant) const { return m_OctantRanges[block][octant]; }
  /** Whether an L16 block's apron holds the values of every block after it (false for other levels). */
  bool                         HasCompleteApron(std::size_t block) const { return m_CompleteApron[block] != 0; }
  /** Every resident sample, block after block. */
  const SamplePool &           Pool() const { return m_Pool; }
  std::size_t                  ResidentSamples() const { return m_Pool.size(); }
  std::size_t                  MemoryBytes() const
  {
    return m_Pool.size() * sizeof(std::int16_t) +
           m_Index.size() * (sizeof(Entry) + sizeof(ValueRange) + sizeof(OctantRanges) + sizeof(std::uint8_t));
  }

  /** Samples per row of a block at this level in the pool: Side(L), and 17 at L16 (its apron). */
  static constexpr std::size_t RowLength(Level level) { return level == Level::L16 ? kBlockSide + 1 : Side(level); }
  /** Samples a block at this level takes in the pool. */
  static constexpr std::size_t HeldSamples(Level level) { return RowLength(level) * RowLength(level) * RowLength(level); }
  /** Copies a block's Side(L)^3 samples (x fastest) to where it holds them in the pool (`held`,
   *  HeldSamples(L) values); Assign fills an L16 block's apron. */
  static void Store(Level level, const std::int16_t * samples, std::int16_t * held);
  /** Copies a block's Side(L)^3 samples out of what it holds (the reverse of Store). */
  static void Load(Level level, const std::int16_t * held, std::int16_t * samples);

  /** Replaces the contents: the index and the pool its offsets point into (each block's samples
   *  placed by Store); fills the aprons of the L16 blocks and finds each block's value range (in
   *  parallel), which the renderer's empty-space map and TF table need. */
  void Assign(std::vector<Entry> index, SamplePool pool);

private:
  BlockGrid                 m_Grid;
  std::vector<Entry>        m_Index;
  SamplePool                m_Pool;
  using OctantRanges = std::array<ValueRange, 8>;
  std::vector<ValueRange>   m_Ranges;
  std::vector<OctantRanges> m_OctantRanges;
  std::vector<std::uint8_t> m_CompleteApron;

  /** Fills block b's apron (an L16 block) from the blocks after it; whether they all hold stored values there. */
  bool FillApron(std::size_t block);
  /** The block's range and its octants' ranges, after its apron is filled. */
  void FindRanges(std::size_t block);
};

} // namespace tfad

#endif
