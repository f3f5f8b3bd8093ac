#include "tfadVolumeRenderer.h"

#include "tfadParallel.h"

#include <algorithm>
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

/** Over the resident samples and the stand-ins of the discarded blocks. */
TransferFunctionTable
TableFor(const MultiresolutionVolume & volume, const TransferFunction & tf, const StoredValueEncoding & encoding)
{
  int low = std::numeric_limits<int>::max(), high = std::numeric_limits<int>::min();
  if (volume.ResidentSamples() > 0)
  {
    const auto range = ValueRange(volume.Pool().data(), volume.Pool().size());
    low = range.first;
    high = range.second;
  }
  for (std::size_t b = 0; b < volume.Grid().BlockCount(); ++b)
  {
    if (volume.LevelOf(b) == Level::Discarded)
    {
      low = std::min<int>(low, volume.At(b).standIn);
      high = std::max<int>(high, volume.At(b).standIn);
    }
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
VolumeRenderer::Render(const Camera & camera) const
{
  RgbaImage image(m_Settings.width, m_Settings.height);
  ParallelFor(0, image.height, [&](std::size_t row) {
    m_Caster.Render(camera, { 0, image.width, row, row + 1 }, image.pixels.data() + 4 * row * image.width,
                    4 * image.width);
  });
  return image;
}

} // namespace tfad
