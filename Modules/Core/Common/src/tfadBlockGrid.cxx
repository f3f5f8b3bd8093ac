#include "tfadBlockGrid.h"

#include <algorithm>
#include <stdexcept>

namespace tfad
{
BlockGrid::BlockGrid(const std::array<std::size_t, 3> & volumeSize)
  : m_VolumeSize(volumeSize)
{
  for (std::size_t a = 0; a < 3; ++a)
  {
    if (volumeSize[a] == 0)
    {
      throw std::invalid_argument("a block grid needs a volume of at least one voxel per axis");
    }
    m_BlockCounts[a] = (volumeSize[a] + kBlockSide - 1) / kBlockSide;
  }
}

std::array<std::size_t, 3>
BlockGrid::ValidExtent(std::size_t block) const
{
  const auto                 c = BlockCoordinates(block);
  std::array<std::size_t, 3> valid{};
  for (std::size_t a = 0; a < 3; ++a)
  {
    valid[a] = std::min(kBlockSide, m_VolumeSize[a] - c[a] * kBlockSide);
  }
  return valid;
}

} // namespace tfad
