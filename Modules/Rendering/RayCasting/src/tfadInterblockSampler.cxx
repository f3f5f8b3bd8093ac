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
    block.samples = volume.Samples(b);
    block.side = level == Level::Discarded ? 1 : unsigned(Side(level));
    // A block of one value (L1, or discarded) is constant over the whole block, as its expanded
    // reconstruction is: its box is the block, and the blend into the next spans one voxel.
    block.spacing = block.side == 1 ? 1 : unsigned(kBlockSide / Side(level));
    block.inverseSpacing = 1.0f / float(block.spacing);
    block.standIn = float(volume.At(b).standIn);
    const std::size_t stride[3] = { 1, m_Blocks[0], m_Blocks[0] * m_Blocks[1] };
    for (std::size_t a = 0; a < 3; ++a)
    {
      block.origin[a] = float(c[a] * kBlockSide);
      block.boxEnd[a] = float(c[a] * kBlockSide + kBlockSide - block.spacing);
      block.inverseGap[a] = 1.0f / float(block.spacing);
      block.next[a] = c[a] + 1 < m_Blocks[a] ? b + stride[a] : kNone;
    }
  }
  // Along axis a a point of block b meets the gaps of the rows through b and its neighbours
  // after it on the other two axes; before the earliest of those gaps b is alone.
  for (std::size_t b = 0; b < m_Block.size(); ++b)
  {
    const auto c = grid.BlockCoordinates(b);
    for (std::size_t a = 0; a < 3; ++a)
    {
      const std::size_t u = (a + 1) % 3, v = (a + 2) % 3;
      unsigned          widest = 0;
      for (std::size_t du = 0; du < 2 && c[u] + du < m_Blocks[u]; ++du)
        for (std::size_t dv = 0; dv < 2 && c[v] + dv < m_Blocks[v]; ++dv)
        {
          std::array<std::size_t, 3> n = c;
          n[u] += du;
          n[v] += dv;
          widest = std::max(widest, m_Block[(n[2] * m_Blocks[1] + n[1]) * m_Blocks[0] + n[0]].spacing);
        }
      m_Block[b].aloneUpTo[a] = float(c[a] * kBlockSide + kBlockSide - widest);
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
    for (std::size_t a = 0; a < 3; ++a)
    {
      m_Arrays.aloneUpTo[a].push_back(block.aloneUpTo[a]);
    }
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
      // The ramp across the gap after the lower block of the candidate's row along axis a.
      const bool        upper = (corner >> a) & 1u;
      const std::size_t lower = upper ? candidate - stride[a] : candidate;
      const float       boxEnd = float(low[a] * kBlockSide + kBlockSide - m_Block[lower].spacing);
      if (p[a] <= boxEnd || low[a] + 1 >= m_Blocks[a])
      {
        weight = upper ? 0.0f : weight; // inside the lower block's box, or no block after it
        continue;
      }
      const float next = float((low[a] + 1) * kBlockSide);
      const float t = std::min((p[a] - boxEnd) / (next - boxEnd), 1.0f);
      weight *= upper ? t : 1.0f - t;
    }
    if (weight > 0)
    {
      weighted += weight * Own(m_Block[candidate], p[0], p[1], p[2]);
      total += weight;
    }
  }
  return weighted / total;
}

} // namespace tfad
