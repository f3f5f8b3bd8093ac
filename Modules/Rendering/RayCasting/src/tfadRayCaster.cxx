#include "tfadRayCaster.h"

#include "tfadLevel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tfad
{
namespace
{
constexpr std::size_t kBlock = kBlockSide;
} // namespace

RayCaster::RayCaster(const std::int16_t * volume, const ImageGeometry & geometry, const TransferFunctionTable & table,
                     const RenderSettings & settings)
  : m_Volume(volume)
  , m_Geometry(geometry)
  , m_Table(table)
  , m_Settings(settings)
  , m_Point(table)
  , m_PreIntegrated(table)
{
  // Trilinear interpolation inside a block reaches one voxel past each face.
  MarkEmptyBlocks([&](std::size_t bx, std::size_t by, std::size_t bz) {
    const auto &               size = geometry.size;
    const std::array<std::size_t, 3> b{ bx, by, bz };
    std::array<std::size_t, 3> first{}, last{};
    for (std::size_t a = 0; a < 3; ++a)
    {
      first[a] = b[a] * kBlock > 0 ? b[a] * kBlock - 1 : 0;
      last[a] = std::min(size[a] - 1, b[a] * kBlock + kBlock);
    }
    ValueRange range;
    for (std::size_t z = first[2]; z <= last[2]; ++z)
      for (std::size_t y = first[1]; y <= last[1]; ++y)
        for (std::size_t x = first[0]; x <= last[0]; ++x)
        {
          range.Add(volume[(z * size[1] + y) * size[0] + x]);
        }
    return range;
  });
}

RayCaster::RayCaster(const MultiresolutionVolume & volume, const ImageGeometry & geometry,
                     const TransferFunctionTable & table, const RenderSettings & settings)
  : m_Geometry(geometry)
  , m_Table(table)
  , m_Settings(settings)
  , m_Point(table)
  , m_PreIntegrated(table)
  , m_Interblock(std::in_place, volume, geometry.size)
{
  // A block's own samples (or stand-in), then its neighbours': the blends across the gaps
  // after a block reach the blocks after it, and its neighbours' reach into it.
  const BlockGrid &       grid = volume.Grid();
  std::vector<ValueRange> own(grid.BlockCount());
  for (std::size_t b = 0; b < own.size(); ++b)
  {
    const std::int16_t * samples = volume.Samples(b);
    if (!samples)
    {
      own[b].Add(volume.At(b).standIn);
    }
    for (std::size_t n = 0; samples && n < SampleCount(volume.LevelOf(b)); ++n)
    {
      own[b].Add(samples[n]);
    }
  }
  const auto & counts = grid.BlockCounts();
  MarkEmptyBlocks([&](std::size_t bx, std::size_t by, std::size_t bz) {
    ValueRange range;
    for (std::size_t z = bz > 0 ? bz - 1 : 0; z <= std::min(bz + 1, counts[2] - 1); ++z)
      for (std::size_t y = by > 0 ? by - 1 : 0; y <= std::min(by + 1, counts[1] - 1); ++y)
        for (std::size_t x = bx > 0 ? bx - 1 : 0; x <= std::min(bx + 1, counts[0] - 1); ++x)
        {
          range.Add(own[(z * counts[1] + y) * counts[0] + x]);
        }
    return range;
  });
}

template <typename TRangeOfBlock>
void
RayCaster::MarkEmptyBlocks(TRangeOfBlock rangeOfBlock)
{
  if (!(m_Settings.step > 0))
  {
    throw std::invalid_argument("the sampling step must be positive");
  }
  // Blocks with no opacity anywhere in the values a sample inside them can take.
  const auto &               entries = m_Table.Entries();
  std::vector<std::uint32_t> opaqueBefore(entries.size() + 1, 0);
  for (std::size_t n = 0; n < entries.size(); ++n)
  {
    opaqueBefore[n + 1] = opaqueBefore[n] + (entries[n].tau > 0 ? 1 : 0);
  }
  for (std::size_t a = 0; a < 3; ++a)
  {
    m_Blocks[a] = (m_Geometry.size[a] + kBlock - 1) / kBlock;
  }
  m_EmptyBlock.assign(m_Blocks[0] * m_Blocks[1] * m_Blocks[2], 0);
  for (std::size_t bz = 0; bz < m_Blocks[2]; ++bz)
    for (std::size_t by = 0; by < m_Blocks[1]; ++by)
      for (std::size_t bx = 0; bx < m_Blocks[0]; ++bx)
      {
        const ValueRange range = rangeOfBlock(bx, by, bz);
        const int        low = std::clamp(range.low, m_Table.Low(), m_Table.High());
        const int        high = std::clamp(range.high, m_Table.Low(), m_Table.High());
        const std::uint32_t opaque =
          opaqueBefore[std::size_t(high - m_Table.Low() + 1)] - opaqueBefore[std::size_t(low - m_Table.Low())];
        m_EmptyBlock[(bz * m_Blocks[1] + by) * m_Blocks[0] + bx] = opaque == 0 ? 1 : 0;
      }
}

float
RayCaster::Sample(double x, double y, double z) const
{
  if (m_Interblock)
  {
    return (*m_Interblock)(x, y, z);
  }
  const auto & n = m_Geometry.size;
  // Clamp into the voxel centres' range; the +1 neighbour stays inside (step 0 on a 1-voxel axis).
  const auto axis = [](double p, std::size_t count, std::size_t stride, std::size_t & offset, std::size_t & next) {
    const double clamped = std::min(std::max(p, 0.0), double(count - 1));
    const auto   i = static_cast<std::size_t>(clamped);
    const auto   i0 = i < count - 1 ? i : (count > 1 ? count - 2 : 0);
    offset = i0 * stride;
    next = count > 1 ? stride : 0;
    return static_cast<float>(clamped - double(i0));
  };
  std::size_t       ox, dx, oy, dy, oz, dz;
  const float       fx = axis(x, n[0], 1, ox, dx);
  const float       fy = axis(y, n[1], n[0], oy, dy);
  const float       fz = axis(z, n[2], n[0] * n[1], oz, dz);
  const std::int16_t * v = m_Volume + ox + oy + oz;
  const float c00 = float(v[0]) + fx * float(v[dx] - v[0]);
  const float c10 = float(v[dy]) + fx * float(v[dy + dx] - v[dy]);
  const float c01 = float(v[dz]) + fx * float(v[dz + dx] - v[dz]);
  const float c11 = float(v[dz + dy]) + fx * float(v[dz + dy + dx] - v[dz + dy]);
  const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

glm::dvec3
RayCaster::Gradient(double x, double y, double z) const
{
  ++m_Gradients;
  const double gx = 0.5 * (Sample(x + 1, y, z) - Sample(x - 1, y, z)) / m_Geometry.spacing[0];
  const double gy = 0.5 * (Sample(x, y + 1, z) - Sample(x, y - 1, z)) / m_Geometry.spacing[1];
  const double gz = 0.5 * (Sample(x, y, z + 1) - Sample(x, y, z - 1)) / m_Geometry.spacing[2];
  return gx * m_Geometry.axes[0] + gy * m_Geometry.axes[1] + gz * m_Geometry.axes[2];
}

bool
RayCaster::BlockIsEmpty(double x, double y, double z) const
{
  const auto block = [&](double p, std::size_t a) {
    return std::min(m_Blocks[a] - 1, static_cast<std::size_t>(std::clamp(p, 0.0, double(m_Geometry.size[a] - 1))) / kBlock);
  };
  return m_EmptyBlock[(block(z, 2) * m_Blocks[1] + block(y, 1)) * m_Blocks[0] + block(x, 0)] != 0;
}

template <typename TClassifier>
void
RayCaster::March(const Ray & ray, const TClassifier & classify, float * pixel) const
{
  // The ray in continuous index coordinates: p(t) = a + t b.
  const glm::dvec3 a = m_Geometry.ContinuousIndex(ray.origin);
  const glm::dvec3 b = m_Geometry.ContinuousIndex(ray.origin + ray.direction) - a;
  double        tEnter = 0, tExit = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis)
  {
    const double low = -0.5, high = double(m_Geometry.size[axis]) - 0.5; // the voxels' outer faces
    if (std::abs(b[axis]) < 1e-12)
    {
      if (a[axis] < low || a[axis] > high)
      {
        return;
      }
      continue;
    }
    double t0 = (low - a[axis]) / b[axis], t1 = (high - a[axis]) / b[axis];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  if (!(tEnter < tExit))
  {
    return;
  }
  const double step = m_Settings.step;
  const double stop = m_Settings.earlyTermination;
  const bool   adaptive = m_Settings.adaptiveSampling && m_Interblock;
  double       r = 0, g = 0, bl = 0, alpha = 0;
  double       tPrevious = tEnter;
  const auto   at = [&](double t) { return a + t * b; };
  // Where the ray leaves the 16^3 block around q (in t).
  const auto leaveBlock = [&](const glm::dvec3 & q) {
    double leave = tExit;
    for (int axis = 0; axis < 3; ++axis)
    {
      if (std::abs(b[axis]) > 1e-12)
      {
        const double lowFace =
          std::floor(std::clamp(q[axis], 0.0, double(m_Geometry.size[axis] - 1)) / double(kBlock)) * double(kBlock);
        leave = std::min(leave, ((b[axis] > 0 ? lowFace + double(kBlock) : lowFace) - a[axis]) / b[axis]);
      }
    }
    return leave;
  };
  glm::dvec3    p = at(tEnter);
  auto          previous = classify.Prepare(Sample(p[0], p[1], p[2]));
  auto          k = static_cast<long long>(std::floor(tEnter / step)) + 1;
  std::uint64_t samples = 1;
  while (tPrevious < tExit && alpha < stop)
  {
    // Fixed: every point k of the lattice of `step` mm. Adaptive: in a block of spacing r only
    // every r-th lattice point, but the first one past its face (where a finer block may
    // begin) too; all at L16 this is the fixed lattice.
    if (adaptive)
    {
      const auto   stride = static_cast<long long>(m_Interblock->SpacingAt(p[0], p[1], p[2]));
      const double leave = leaveBlock(p); // a face behind (outside the voxel centres) bounds nothing
      k = ((k - 1) / stride + 1) * stride;
      if (leave > tPrevious)
      {
        k = std::min(k, static_cast<long long>(std::floor(leave / step)) + 1);
      }
    }
    const double t = std::min(double(k) * step, tExit);
    p = at(t);
    ++samples;
    const auto   value = classify.Prepare(Sample(p[0], p[1], p[2]));
    SegmentColor segment = classify.Segment(previous, value, static_cast<float>(t - tPrevious));
    if (m_Settings.shading && segment.a > 0)
    {
      const glm::dvec3 gradient = Gradient(p[0], p[1], p[2]);
      const double  length = glm::length(gradient);
      if (length > 1e-6)
      {
        // A headlight: diffuse from the gradient's angle to the ray, a little specular.
        const double cosine = std::abs(glm::dot(gradient, ray.direction)) / length;
        const double shade = 0.3 + 0.7 * cosine;
        const double specular = 0.2 * std::pow(cosine, 40) * segment.a;
        segment.r = float(segment.r * shade + specular);
        segment.g = float(segment.g * shade + specular);
        segment.b = float(segment.b * shade + specular);
      }
    }
    const double transparency = 1 - alpha;
    r += transparency * segment.r;
    g += transparency * segment.g;
    bl += transparency * segment.b;
    alpha += transparency * segment.a;
    previous = value;
    tPrevious = t;
    ++k;
    if (m_Settings.emptySpaceSkipping && t < tExit && BlockIsEmpty(p[0], p[1], p[2]))
    {
      // Jump to the last sample point inside this block: the segment up to there lies in the
      // block, where no value has opacity, so it adds nothing.
      const auto last = static_cast<long long>(std::floor(leaveBlock(p) / step));
      if (last >= k && double(last) * step < tExit)
      {
        k = last;
        tPrevious = double(k) * step;
        p = at(tPrevious);
        previous = classify.Prepare(Sample(p[0], p[1], p[2]));
        ++samples;
        ++k;
      }
    }
  }
  m_Samples += samples;
  pixel[0] = float(r);
  pixel[1] = float(g);
  pixel[2] = float(bl);
  pixel[3] = float(alpha);
}

void
RayCaster::Render(const Camera & camera, const PixelRegion & region, float * rgba, std::size_t rowPitch) const
{
  const PixelRays rays(camera, m_Settings.width, m_Settings.height);
  for (std::size_t j = region.y0; j < region.y1; ++j)
  {
    for (std::size_t i = region.x0; i < region.x1; ++i)
    {
      float *   pixel = rgba + (j - region.y0) * rowPitch + 4 * (i - region.x0);
      const Ray ray = rays(double(i), double(j));
      std::fill(pixel, pixel + 4, 0.0f);
      if (m_Settings.preIntegration)
      {
        March(ray, m_PreIntegrated, pixel);
      }
      else
      {
        March(ray, m_Point, pixel);
      }
    }
  }
}

} // namespace tfad
