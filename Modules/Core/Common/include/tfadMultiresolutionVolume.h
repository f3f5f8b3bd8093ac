#ifndef tfadMultiresolutionVolume_h
#define tfadMultiresolutionVolume_h

#include "tfadBlockGrid.h"
#include "tfadLevel.h"

#include <cstdint>
#include <vector>

namespace tfad
{
/** \brief A volume held block by block, each block at its own level: one pool and a small index.
 *
 * Block b at level L holds Side(L)^3 stored values, x fastest, sample (i, j, k) centred on
 * voxel (i, j, k) * 16 / Side(L) of the block (the 5/3 low-pass values); a discarded block
 * holds none, only its stand-in value. Memory: the resident samples x 2 bytes plus the index
 * and two values per block, its range (MemoryBytes). Filled and updated by UpdateMultiresolutionVolume (LOD/Selection).
 */
class MultiresolutionVolume
{
public:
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
  /** Every resident sample, block after block. */
  const std::vector<std::int16_t> & Pool() const { return m_Pool; }
  std::size_t                  ResidentSamples() const { return m_Pool.size(); }
  std::size_t                  MemoryBytes() const
  {
    return m_Pool.size() * sizeof(std::int16_t) + m_Index.size() * (sizeof(Entry) + sizeof(ValueRange));
  }

  /** Replaces the contents: the index and the pool its offsets point into; finds each block's
   *  value range (in parallel), which the renderer's empty-space map and TF table need. */
  void Assign(std::vector<Entry> index, std::vector<std::int16_t> pool);

private:
  BlockGrid                 m_Grid;
  std::vector<Entry>        m_Index;
  std::vector<std::int16_t> m_Pool;
  std::vector<ValueRange>   m_Ranges;
};

} // namespace tfad

#endif
