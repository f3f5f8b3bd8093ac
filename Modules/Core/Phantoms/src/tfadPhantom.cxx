#include "tfadPhantom.h"

#include "tfadRayGeometry.h"
#include "tfadRandom.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tfad
{
Phantom MakeAbdomenPhantom(std::uint64_t seed);
Phantom MakeChestPhantom(std::uint64_t seed);
Phantom MakeHeartPhantom(std::uint64_t seed);

namespace
{

} // namespace

Phantom
Phantom::Create(const std::string & name, std::uint64_t seed)
{
  if (name == "abdomen")
  {
    return MakeAbdomenPhantom(seed);
  }
  if (name == "chest")
  {
    return MakeChestPhantom(seed);
  }
  if (name == "heart")
  {
    return MakeHeartPhantom(seed);
  }
  throw std::invalid_argument("unknown phantom '" + name + "' (known: abdomen, chest, heart)");
}

std::vector<std::string>
Phantom::Names()
{
  return { "abdomen", "chest", "heart" };
}

void
Phantom::Add(std::unique_ptr<Shape> shape, float hu)
{
  const Box bounds = shape->Bounds();
  m_Layers.push_back(Layer{ std::move(shape), bounds, hu });
}

void
Phantom::SampleSlice(const SliceGrid & grid, double edgeWidth, float * hu) const
{
  std::fill(hu, hu + grid.columns * grid.rows, m_Background);
  const glm::dvec3 rowStep = grid.columnSpacing * grid.rowAxis;
  const glm::dvec3 rowEnd = (double(grid.columns) - 1) * rowStep;
  const glm::dvec3 columnEnd = (double(grid.rows) - 1) * grid.rowSpacing * grid.columnAxis;
  Box           sliceBounds{ grid.origin, grid.origin };
  for (const glm::dvec3 & corner : { grid.origin + rowEnd, grid.origin + columnEnd, grid.origin + rowEnd + columnEnd })
  {
    for (int a = 0; a < 3; ++a)
    {
      sliceBounds.lower[a] = std::min(sliceBounds.lower[a], corner[a]);
      sliceBounds.upper[a] = std::max(sliceBounds.upper[a], corner[a]);
    }
  }

  const double halfEdge = 0.5 * edgeWidth;
  for (const Layer & layer : m_Layers)
  {
    const Box reach = layer.bounds.Grown(halfEdge);
    if (!reach.Intersects(sliceBounds))
    {
      continue;
    }
    for (std::size_t j = 0; j < grid.rows; ++j)
    {
      const glm::dvec3 rowOrigin = grid.origin + (double(j) * grid.rowSpacing) * grid.columnAxis;
      const LineSpan   span = ClipLineToBox(rowOrigin, rowStep, reach.lower, reach.upper);
      const double     t0 = span.enter, t1 = span.exit;
      if (span.Empty() || t1 < 0 || t0 > double(grid.columns) - 1)
      {
        continue;
      }
      const auto first = static_cast<std::size_t>(std::max(0.0, std::ceil(t0)));
      const auto last = static_cast<std::size_t>(std::min(double(grid.columns) - 1, std::floor(t1)));
      float *    row = hu + j * grid.columns;
      for (std::size_t i = first; i <= last; ++i)
      {
        const double distance = layer.shape->SignedDistance(rowOrigin + double(i) * rowStep);
        const double cover = std::clamp(0.5 - distance / edgeWidth, 0.0, 1.0);
        if (cover > 0)
        {
          row[i] += static_cast<float>(cover) * (layer.hu - row[i]);
        }
      }
    }
  }
}

void
Phantom::AddCorrelatedNoise(float * hu, std::size_t columns, std::size_t rows, double sigma, std::uint64_t seed,
                            std::uint64_t sliceIndex)
{
  // White Gaussian noise (Box-Muller) smoothed by [1 2 1]/4 along rows and columns: the
  // separable filter keeps sum(w^2) = (6/16)^2 of the variance, so scale by 16/6.
  const std::size_t  paddedColumns = columns + 2, paddedRows = rows + 2;
  std::vector<float> white(paddedColumns * paddedRows);
  // Mix the slice into the seed: states a multiple of the generator's own increment apart
  // would give neighbouring slices the same stream shifted by one.
  Random             random(Random(seed).Next() ^ (sliceIndex * 0xD1B54A32D192ED03ull));
  const double       scale = sigma * 16.0 / 6.0;
  for (std::size_t n = 0; n + 1 < white.size(); n += 2)
  {
    const double r = std::sqrt(-2.0 * std::log(random.Uniform()));
    const double angle = 6.283185307179586 * random.Uniform();
    white[n] = static_cast<float>(scale * r * std::cos(angle));
    white[n + 1] = static_cast<float>(scale * r * std::sin(angle));
  }
  std::vector<float> alongRows(paddedColumns * paddedRows, 0.0f);
  for (std::size_t j = 0; j < paddedRows; ++j)
  {
    for (std::size_t i = 1; i + 1 < paddedColumns; ++i)
    {
      const std::size_t n = j * paddedColumns + i;
      alongRows[n] = 0.25f * white[n - 1] + 0.5f * white[n] + 0.25f * white[n + 1];
    }
  }
  for (std::size_t j = 0; j < rows; ++j)
  {
    for (std::size_t i = 0; i < columns; ++i)
    {
      const std::size_t n = (j + 1) * paddedColumns + i + 1;
      hu[j * columns + i] +=
        0.25f * alongRows[n - paddedColumns] + 0.5f * alongRows[n] + 0.25f * alongRows[n + paddedColumns];
    }
  }
}

} // namespace tfad
