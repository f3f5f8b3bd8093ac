#include "tfadMultiresolutionVolume.h"

#include "tfadParallel.h"

#include <algorithm>
#include <stdexcept>

namespace tfad
{
void
MultiresolutionVolume::Assign(std::vector<Entry> index, std::vector<std::int16_t> pool)
{
  if (index.size() != m_Grid.BlockCount())
  {
    throw std::invalid_argument("a multiresolution volume's index needs one entry per block");
  }
  m_Index = std::move(index);
  m_Pool = std::move(pool);
  m_Ranges.assign(m_Index.size(), {});
  constexpr std::size_t chunk = 256;
  ParallelFor(0, (m_Index.size() + chunk - 1) / chunk, [&](std::size_t c) {
    for (std::size_t b = c * chunk; b < std::min(m_Index.size(), (c + 1) * chunk); ++b)
    {
      const std::int16_t * samples = Samples(b);
      if (!samples)
      {
        m_Ranges[b] = { m_Index[b].standIn, m_Index[b].standIn };
        continue;
      }
      const auto [low, high] = std::minmax_element(samples, samples + SampleCount(m_Index[b].level));
      m_Ranges[b] = { *low, *high };
    }
  });
}

} // namespace tfad
