#include "tfadInterblockSampler.h"

#include <algorithm>
#include <cmath>

namespace tfad
{
InterblockSampler::InterblockSampler(const MultiresolutionVolume & volume, const std::array<std::size_t, 3> & volumeSize)
  : m_Volume(volume)
  , m_Size(volumeSize)
  , m_Blocks(volume.Grid().BlockCounts())
  , m_AloneUpTo(volume.Grid().BlockCount())
{
  // Along axis a a point of block b meets the gaps of the rows through b and its neighbours
  // after it on the other two axes; before the earliest of those gaps b is alone.
  for (std::size_t b = 0; b < m_AloneUpTo.size(); ++b)
  {
    const auto c = volume.Grid().BlockCoordinates(b);
    for (std::size_t a = 0; a < 3; ++a)
    {
      const std::size_t u = (a + 1) % 3, v = (a + 2) % 3;
      std::size_t       widest = 0;
      for (std::size_t du = 0; du < 2 && c[u] + du < m_Blocks[u]; ++du)
        for (std::size_t dv = 0; dv < 2 && c[v] + dv < m_Blocks[v]; ++dv)
        {
          std::array<std::size_t, 3> n = c;
          n[u] += du;
          n[v] += dv;
          widest = std::max(widest, Spacing((n[2] * m_Blocks[1] + n[1]) * m_Blocks[0] + n[0]));
        }
      m_AloneUpTo[b][a] = double(c[a] * kBlockSide + kBlockSide - widest);
    }
  }
}

std::size_t
InterblockSampler::Spacing(std::size_t block) const
{
  const Level level = m_Volume.LevelOf(block);
  return level == Level::Discarded ? 1 : kBlockSide / Side(level);
}

std::size_t
InterblockSampler::SpacingAt(double x, double y, double z) const
{
  const std::array<double, 3> p{ x, y, z };
  std::array<std::size_t, 3>  b{};
  for (std::size_t a = 0; a < 3; ++a)
  {
    b[a] = std::min(static_cast<std::size_t>(std::clamp(p[a], 0.0, double(m_Size[a] - 1))) / kBlockSide, m_Blocks[a] - 1);
  }
  return Spacing((b[2] * m_Blocks[1] + b[1]) * m_Blocks[0] + b[0]);
}

float
InterblockSampler::BlockValue(std::size_t block, const std::array<std::size_t, 3> & c,
                              const std::array<double, 3> & p) const
{
  const Level level = m_Volume.LevelOf(block);
  if (level == Level::Discarded)
  {
    return float(m_Volume.At(block).standIn);
  }
  const std::size_t          n = Side(level), r = kBlockSide / n;
  std::array<std::size_t, 3> i0{}, step{};
  std::array<float, 3>       f{};
  const std::size_t          stride[3] = { 1, n, n * n };
  for (std::size_t a = 0; a < 3; ++a)
  {
    // Local sample coordinate, clamped into the box [0, n - 1].
    const double u = std::clamp((p[a] - double(c[a] * kBlockSide)) / double(r), 0.0, double(n - 1));
    i0[a] = std::min(static_cast<std::size_t>(u), n > 1 ? n - 2 : 0);
    f[a] = static_cast<float>(u - double(i0[a]));
    step[a] = n > 1 ? stride[a] : 0;
  }
  const std::int16_t * s = m_Volume.Samples(block) + i0[0] + i0[1] * n + i0[2] * n * n;
  const auto           v = [&](std::size_t dx, std::size_t dy, std::size_t dz) {
    return float(s[dx * step[0] + dy * step[1] + dz * step[2]]);
  };
  const float c00 = v(0, 0, 0) + f[0] * (v(1, 0, 0) - v(0, 0, 0));
  const float c10 = v(0, 1, 0) + f[0] * (v(1, 1, 0) - v(0, 1, 0));
  const float c01 = v(0, 0, 1) + f[0] * (v(1, 0, 1) - v(0, 0, 1));
  const float c11 = v(0, 1, 1) + f[0] * (v(1, 1, 1) - v(0, 1, 1));
  const float c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
  return c0 + f[2] * (c1 - c0);
}

float
InterblockSampler::operator()(double x, double y, double z) const
{
  std::array<double, 3>      p{ x, y, z };
  std::array<std::size_t, 3> low{};
  for (std::size_t a = 0; a < 3; ++a)
  {
    p[a] = std::clamp(p[a], 0.0, double(m_Size[a] - 1));
    low[a] = std::min(static_cast<std::size_t>(p[a]) / kBlockSide, m_Blocks[a] - 1);
  }
  const auto index = [&](const std::array<std::size_t, 3> & b) {
    return (b[2] * m_Blocks[1] + b[1]) * m_Blocks[0] + b[0];
  };
  // Most points lie where no gap reaches: their block alone (the loop below gives the same).
  const std::size_t own = index(low);
  if (p[0] <= m_AloneUpTo[own][0] && p[1] <= m_AloneUpTo[own][1] && p[2] <= m_AloneUpTo[own][2])
  {
    return BlockValue(own, low, p);
  }
  double weighted = 0, total = 0;
  for (unsigned corner = 0; corner < 8; ++corner)
  {
    std::array<std::size_t, 3> b{};
    double                     weight = 1;
    for (std::size_t a = 0; a < 3 && weight > 0; ++a)
    {
      const bool upper = (corner >> a) & 1u;
      b[a] = low[a] + (upper ? 1 : 0);
      if (b[a] >= m_Blocks[a])
      {
        weight = 0;
        break;
      }
    }
    if (weight == 0)
    {
      continue;
    }
    for (std::size_t a = 0; a < 3 && weight > 0; ++a)
    {
      // The ramp across the gap after the lower block of this block's row along axis a.
      std::array<std::size_t, 3> lower = b;
      lower[a] = low[a];
      const double boxEnd = double(low[a] * kBlockSide + kBlockSide - Spacing(index(lower)));
      const double next = double((low[a] + 1) * kBlockSide);
      const bool   upper = b[a] != low[a];
      if (p[a] <= boxEnd || low[a] + 1 >= m_Blocks[a])
      {
        weight *= upper ? 0.0 : 1.0; // inside the lower block's box, or no block after it
      }
      else
      {
        const double t = (p[a] - boxEnd) / (next - boxEnd);
        weight *= upper ? t : 1.0 - t;
      }
    }
    if (weight > 0)
    {
      weighted += weight * double(BlockValue(index(b), b, p));
      total += weight;
    }
  }
  return static_cast<float>(weighted / total);
}

} // namespace tfad
