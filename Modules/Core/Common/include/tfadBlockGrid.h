#ifndef tfadBlockGrid_h
#define tfadBlockGrid_h

#include "tfadLevel.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace tfad
{
/** \brief The partition of a volume into 16^3 blocks, x fastest.
 *
 * Edge blocks of volumes whose size is not a multiple of 16 are padded by replicating the
 * last voxel; `ValidExtent` tells how much of a block is real data.
 */
class BlockGrid
{
public:
  BlockGrid() = default;
  explicit BlockGrid(const std::array<std::size_t, 3> & volumeSize);

  const std::array<std::size_t, 3> & BlockCounts() const { return m_BlockCounts; }
  std::size_t                        BlockCount() const { return m_BlockCounts[0] * m_BlockCounts[1] * m_BlockCounts[2]; }

  std::array<std::size_t, 3> BlockCoordinates(std::size_t block) const
  {
    return { block % m_BlockCounts[0], (block / m_BlockCounts[0]) % m_BlockCounts[1],
             block / (m_BlockCounts[0] * m_BlockCounts[1]) };
  }
  /** Voxels of the block that lie inside the volume, per axis (1..16). */
  std::array<std::size_t, 3> ValidExtent(std::size_t block) const;

  /** Copies block `block` of a volume (x fastest) into 16^3 values, replicating the edge. */
  template <typename TIn, typename TOut>
  void Extract(const TIn * volume, std::size_t block, TOut * out) const;
  /** Writes the valid part of a 16^3 block into a volume. */
  template <typename TIn, typename TOut>
  void Insert(const TIn * blockValues, std::size_t block, TOut * volume) const;
  /** Insert of a block's int32 values (an inverse transform's), each clamped to int16. */
  void InsertClamped(const std::int32_t * blockValues, std::size_t block, std::int16_t * volume) const;
  /** Writes one value over the valid part of a block in a volume. */
  template <typename TOut>
  void Fill(TOut value, std::size_t block, TOut * volume) const;

private:
  std::array<std::size_t, 3> m_VolumeSize{ 0, 0, 0 };
  std::array<std::size_t, 3> m_BlockCounts{ 0, 0, 0 };
};

template <typename TIn, typename TOut>
void
BlockGrid::Extract(const TIn * volume, std::size_t block, TOut * out) const
{
  const auto c = BlockCoordinates(block);
  const auto valid = ValidExtent(block);
  const std::size_t nx = m_VolumeSize[0], ny = m_VolumeSize[1];
  for (std::size_t z = 0; z < kBlockSide; ++z)
  {
    const std::size_t vz = c[2] * kBlockSide + (z < valid[2] ? z : valid[2] - 1);
    for (std::size_t y = 0; y < kBlockSide; ++y)
    {
      const std::size_t vy = c[1] * kBlockSide + (y < valid[1] ? y : valid[1] - 1);
      const TIn *       row = volume + (vz * ny + vy) * nx + c[0] * kBlockSide;
      TOut *            outRow = out + (z * kBlockSide + y) * kBlockSide;
      for (std::size_t x = 0; x < valid[0]; ++x)
      {
        outRow[x] = static_cast<TOut>(row[x]);
      }
      for (std::size_t x = valid[0]; x < kBlockSide; ++x)
      {
        outRow[x] = static_cast<TOut>(row[valid[0] - 1]);
      }
    }
  }
}

template <typename TIn, typename TOut>
void
BlockGrid::Insert(const TIn * blockValues, std::size_t block, TOut * volume) const
{
  const auto        c = BlockCoordinates(block);
  const auto        valid = ValidExtent(block);
  const std::size_t nx = m_VolumeSize[0], ny = m_VolumeSize[1];
  for (std::size_t z = 0; z < valid[2]; ++z)
  {
    for (std::size_t y = 0; y < valid[1]; ++y)
    {
      TOut *      row = volume + ((c[2] * kBlockSide + z) * ny + c[1] * kBlockSide + y) * nx + c[0] * kBlockSide;
      const TIn * in = blockValues + (z * kBlockSide + y) * kBlockSide;
      for (std::size_t x = 0; x < valid[0]; ++x)
      {
        row[x] = static_cast<TOut>(in[x]);
      }
    }
  }
}

template <typename TOut>
void
BlockGrid::Fill(TOut value, std::size_t block, TOut * volume) const
{
  const auto        c = BlockCoordinates(block);
  const auto        valid = ValidExtent(block);
  const std::size_t nx = m_VolumeSize[0], ny = m_VolumeSize[1];
  for (std::size_t z = 0; z < valid[2]; ++z)
  {
    for (std::size_t y = 0; y < valid[1]; ++y)
    {
      std::fill_n(volume + ((c[2] * kBlockSide + z) * ny + c[1] * kBlockSide + y) * nx + c[0] * kBlockSide, valid[0], value);
    }
  }
}

} // namespace tfad

#endif
