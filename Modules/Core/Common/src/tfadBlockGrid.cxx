#include "tfadBlockGrid.h"

#include <algorithm>
#include <stdexcept>

#if defined(__SSE2__)
#  include <emmintrin.h>
#endif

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

void
BlockGrid::InsertClamped(const std::int32_t * blockValues, std::size_t block, std::int16_t * volume) const
{
  const auto        c = BlockCoordinates(block);
  const auto        valid = ValidExtent(block);
  const std::size_t nx = m_VolumeSize[0], ny = m_VolumeSize[1];
  for (std::size_t z = 0; z < valid[2]; ++z)
  {
    for (std::size_t y = 0; y < valid[1]; ++y)
    {
      std::int16_t *       row = volume + ((c[2] * kBlockSide + z) * ny + c[1] * kBlockSide + y) * nx + c[0] * kBlockSide;
      const std::int32_t * in = blockValues + (z * kBlockSide + y) * kBlockSide;
      std::size_t          x = 0;
#if defined(__SSE2__)
      // A whole row in two saturating packs (the clamp): the compiler's loop for SSE2 has no
      // 32-bit min and max, and copies a row through a call.
      if (valid[0] == kBlockSide)
      {
        for (; x < kBlockSide; x += 8)
        {
          const __m128i low = _mm_loadu_si128(reinterpret_cast<const __m128i *>(in + x));
          const __m128i high = _mm_loadu_si128(reinterpret_cast<const __m128i *>(in + x + 4));
          _mm_storeu_si128(reinterpret_cast<__m128i *>(row + x), _mm_packs_epi32(low, high));
        }
      }
#endif
      for (; x < valid[0]; ++x)
      {
        row[x] = static_cast<std::int16_t>(std::clamp(in[x], -32768, 32767));
      }
    }
  }
}

} // namespace tfad
