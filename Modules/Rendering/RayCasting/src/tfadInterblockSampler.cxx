#include "tfadInterblockSampler.h"

namespace tfad
{
InterblockSampler::InterblockSampler(const MultiresolutionVolume & volume, const std::array<std::size_t, 3> & volumeSize)
  : m_Block(volume.Grid().BlockCount())
  , m_Blocks(volume.Grid().BlockCounts())
  , m_Last{ float(volumeSize[0] - 1), float(volumeSize[1] - 1), float(volumeSize[2] - 1) }
{
  const BlockGrid & grid = volume.Grid();
  for (std::size_t b = 0; b < m_Block.size(); ++b)
  {
    const Level level = volume.LevelOf(b);
    const auto  c = grid.BlockCoordinates(b);
    Block &     block = m_Block[b];
    const bool  apron = volume.HasCompleteApron(b);
    block.samples = volume.Samples(b);
    block.side = level == Level::Discarded ? 1 : unsigned(Side(level)) + (apron ? 1 : 0);
    block.rowLength = level == Level::Discarded ? 1 : unsigned(MultiresolutionVolume::RowLength(level));
    // A block of one value (L1, or discarded) is constant; adaptive sampling steps it voxel by voxel.
    block.spacing = block.side == 1 ? 1 : unsigned(kBlockSide / Side(level));
    block.inverseSpacing = 1.0f / float(block.spacing);
    block.standIn = float(volume.At(b).standIn);
    const std::size_t stride[3] = { 1, m_Blocks[0], m_Blocks[0] * m_Blocks[1] };
    for (std::size_t a = 0; a < 3; ++a)
    {
      block.origin[a] = float(c[a] * kBlockSide);
      block.aloneUpTo[a] = float(c[a] * kBlockSide + kBlockSide - (apron ? 0 : 1));
      block.next[a] = c[a] + 1 < m_Blocks[a] ? b + stride[a] : kNone;
    }
  }
  m_Arrays.pool = volume.Pool().data();
  m_Arrays.poolSize = volume.Pool().size();
  m_Arrays.blocks = m_Blocks;
  m_Arrays.last = m_Last;
  for (std::size_t b = 0; b < m_Block.size(); ++b)
  {
    const Block & block = m_Block[b];
    m_Arrays.firstSample.push_back(block.samples ? int(block.samples - m_Arrays.pool) : 0);
    m_Arrays.side.push_back(int(block.side));
    m_Arrays.discarded.push_back(block.samples ? 0 : -1);
    m_Arrays.inverseSpacing.push_back(block.inverseSpacing);
    m_Arrays.standIn.push_back(block.standIn);
  }
}

float
InterblockSampler::Blend(std::size_t block, const std::array<float, 3> & p) const
{
  const std::size_t stride[3] = { 1, m_Blocks[0], m_Blocks[0] * m_Blocks[1] };
  std::size_t       low[3];
  low[0] = block % m_Blocks[0];
  low[1] = (block / m_Blocks[0]) % m_Blocks[1];
  low[2] = block / stride[2];
  float weighted = 0, total = 0;
  for (unsigned corner = 0; corner < 8; ++corner)
  {
    std::size_t candidate = block;
    bool        inside = true;
    for (std::size_t a = 0; a < 3; ++a)
    {
      if ((corner >> a) & 1u)
      {
        inside = inside && low[a] + 1 < m_Blocks[a];
        candidate += stride[a];
      }
    }
    if (!inside)
    {
      continue;
    }
    float weight = 1;
    for (std::size_t a = 0; a < 3 && weight > 0; ++a)
    {
      // The ramp across the last voxel of the lower block along axis a.
      const bool  upper = (corner >> a) & 1u;
      const float rampStart = float(low[a] * kBlockSide + kBlockSide - 1);
      if (p[a] <= rampStart || low[a] + 1 >= m_Blocks[a])
      {
        weight = upper ? 0.0f : weight; // before the ramp, or no block after it
        continue;
      }
      const float t = std::min(p[a] - rampStart, 1.0f);
      weight *= upper ? t : 1.0f - t;
    }
    if (weight > 0)
    {
      weighted += weight * Own(m_Block[candidate], p[0], p[1], p[2], kBlockSide);
      total += weight;
    }
  }
  return weighted / total;
}

} // namespace tfad
