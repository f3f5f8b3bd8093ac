#include "tfadVolumeRenderer.h"

#include "tfadParallel.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace tfad
{
std::pair<std::int16_t, std::int16_t>
ValueRange(const std::int16_t * voxels, std::size_t count)
{
  if (count == 0)
  {
    throw std::invalid_argument("an empty volume has no value range");
  }
  constexpr std::size_t chunk = 1 << 20;
  std::int16_t          low = std::numeric_limits<std::int16_t>::max(), high = std::numeric_limits<std::int16_t>::min();
  std::mutex            mutex;
  ParallelFor(0, (count + chunk - 1) / chunk, [&](std::size_t c) {
    const std::int16_t * begin = voxels + c * chunk;
    const auto [lo, hi] = std::minmax_element(begin, begin + std::min(chunk, count - c * chunk));
    std::lock_guard<std::mutex> lock(mutex);
    low = std::min(low, *lo);
    high = std::max(high, *hi);
  });
  return { low, high };
}

namespace
{
TransferFunctionTable
TableFor(const std::int16_t * voxels, const ImageGeometry & geometry, const TransferFunction & tf,
         const StoredValueEncoding & encoding)
{
  const auto [low, high] = ValueRange(voxels, geometry.VoxelCount());
  return TransferFunctionTable(tf, encoding, low, high);
}

/** Over the blocks' value ranges: their resident samples and the stand-ins of the discarded ones. */
TransferFunctionTable
TableFor(const MultiresolutionVolume & volume, const TransferFunction & tf, const StoredValueEncoding & encoding)
{
  int low = std::numeric_limits<int>::max(), high = std::numeric_limits<int>::min();
  for (std::size_t b = 0; b < volume.Grid().BlockCount(); ++b)
  {
    low = std::min<int>(low, volume.RangeOf(b).low);
    high = std::max<int>(high, volume.RangeOf(b).high);
  }
  return TransferFunctionTable(tf, encoding, low, high);
}
} // namespace

VolumeRenderer::VolumeRenderer(const std::int16_t * voxels, const ImageGeometry & geometry, const TransferFunction & tf,
                               const StoredValueEncoding & encoding, const RenderSettings & settings)
  : m_Table(TableFor(voxels, geometry, tf, encoding))
  , m_Caster(voxels, geometry, m_Table, settings)
  , m_Settings(settings)
{}

void
VolumeRenderer::Render(const Camera & camera, const PixelRegion & region, float * rgba, std::size_t rowPitch) const
{
  m_Caster.Render(camera, region, rgba, rowPitch);
}

VolumeRenderer::VolumeRenderer(const MultiresolutionVolume & volume, const ImageGeometry & geometry,
                               const TransferFunction & tf, const StoredValueEncoding & encoding,
                               const RenderSettings & settings)
  : m_Table(TableFor(volume, tf, encoding))
  , m_Caster(volume, geometry, m_Table, settings)
  , m_Settings(settings)
{}

RgbaImage
VolumeRenderer::Render(const Camera & camera, const ProgressCallback & progress) const
{
  // Tiles of neighbouring rays read neighbouring voxels: better for the caches than rows.
  constexpr std::size_t tile = 16;
  RgbaImage             image(m_Settings.width, m_Settings.height);
  const std::size_t     across = (image.width + tile - 1) / tile, down = (image.height + tile - 1) / tile;
  std::atomic<std::size_t> finished{ 0 };
  ParallelFor(0, across * down, [&](std::size_t t) {
    const PixelRegion region{ (t % across) * tile, std::min(image.width, (t % across + 1) * tile), (t / across) * tile,
                              std::min(image.height, (t / across + 1) * tile) };
    m_Caster.Render(camera, region, image.pixels.data() + 4 * (region.y0 * image.width + region.x0), 4 * image.width);
    if (progress)
    {
      progress(double(++finished) / double(across * down));
    }
  });
  return image;
}

} // namespace tfad
