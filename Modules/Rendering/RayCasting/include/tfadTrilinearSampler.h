#ifndef tfadTrilinearSampler_h
#define tfadTrilinearSampler_h

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace tfad
{
/** \brief Trilinear interpolation of a full-resolution volume of stored values, x fastest.
 *
 * Points are continuous voxel indices, clamped into the voxel centres' range. The same
 * interface as InterblockSampler, so the ray caster's march is one template for both: At()
 * takes the block around the point, which a full-resolution volume does not need.
 */
class TrilinearSampler
{
public:
  TrilinearSampler(const std::int16_t * voxels, const std::array<std::size_t, 3> & size)
    : m_Voxels(voxels)
    , m_Size{ int(size[0]), int(size[1]), int(size[2]) }
    , m_Last{ float(size[0] - 1), float(size[1] - 1), float(size[2] - 1) }
    , m_Stride{ size[0] > 1 ? 1 : 0, size[1] > 1 ? int(size[0]) : 0,
                size[2] > 1 ? int(size[0] * size[1]) : 0 }
  {}

  float operator()(float x, float y, float z) const
  {
    // min/max rather than std::clamp: they compile to minss/maxss, not branches.
    const float p[3] = { std::min(std::max(x, 0.0f), m_Last[0]), std::min(std::max(y, 0.0f), m_Last[1]),
                         std::min(std::max(z, 0.0f), m_Last[2]) };
    std::ptrdiff_t offset = 0;
    float          f[3];
    for (int a = 0; a < 3; ++a)
    {
      // The +1 neighbour stays inside: the last cell's lower corner is size - 2 (0 on a 1-voxel axis).
      const int i = std::min(static_cast<int>(p[a]), std::max(m_Size[a] - 2, 0));
      f[a] = p[a] - float(i);
      offset += std::ptrdiff_t(i) * (a == 0 ? 1 : a == 1 ? m_Size[0] : std::ptrdiff_t(m_Size[0]) * m_Size[1]);
    }
    const std::int16_t * v = m_Voxels + offset;
    const int            dx = m_Stride[0], dy = m_Stride[1], dz = m_Stride[2];
    const float          c00 = float(v[0]) + f[0] * float(v[dx] - v[0]);
    const float          c10 = float(v[dy]) + f[0] * float(v[dy + dx] - v[dy]);
    const float          c01 = float(v[dz]) + f[0] * float(v[dz + dx] - v[dz]);
    const float          c11 = float(v[dz + dy]) + f[0] * float(v[dz + dy + dx] - v[dz + dy]);
    const float          c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
    return c0 + f[2] * (c1 - c0);
  }
  float    At(std::size_t, float x, float y, float z) const { return (*this)(x, y, z); }
  const std::int16_t * Voxels() const { return m_Voxels; }
  unsigned Spacing(std::size_t) const { return 1; }

private:
  const std::int16_t * m_Voxels;
  std::array<int, 3>   m_Size;
  std::array<float, 3> m_Last;
  std::array<int, 3>   m_Stride; ///< to the +1 neighbour along each axis (0 on a 1-voxel axis)
};

} // namespace tfad

#endif
