#ifndef tfadVolumeRenderer_h
#define tfadVolumeRenderer_h

#include "tfadProgress.h"
#include "tfadRayCaster.h"
#include "tfadRgbaImage.h"
#include "tfadStoredValueEncoding.h"
#include "tfadTransferFunction.h"

#include <cstdint>
#include <utility>

namespace tfad
{
/** \brief The render pipeline of a volume of stored values, in one place.
 *
 * Built once per volume, TF and settings: the volume's value range (in parallel), the TF
 * table over it, and the ray caster with its empty-space map. Renders any camera, a region
 * at a time (the ITK filter's work units) or the whole image over the shared thread pool.
 * The voxels (or the multiresolution volume) must outlive the renderer.
 */
class VolumeRenderer
{
public:
  VolumeRenderer(const std::int16_t * voxels, const ImageGeometry & geometry, const TransferFunction & tf,
                 const StoredValueEncoding & encoding, const RenderSettings & settings);
  /** A multiresolution volume of this geometry, sampled with interblock interpolation. */
  VolumeRenderer(const MultiresolutionVolume & volume, const ImageGeometry & geometry, const TransferFunction & tf,
                 const StoredValueEncoding & encoding, const RenderSettings & settings);

  /** The pixels of `region`; `rgba` points at its first pixel, rows `rowPitch` floats apart. */
  void Render(const Camera & camera, const PixelRegion & region, float * rgba, std::size_t rowPitch) const;
  /** The whole image, tiles over the shared thread pool; `progress` hears the fraction of tiles done. */
  RgbaImage Render(const Camera & camera, const ProgressCallback & progress = {}) const;

  const RayCaster & Caster() const { return m_Caster; }

private:
  TransferFunctionTable m_Table;
  RayCaster             m_Caster;
  RenderSettings        m_Settings;
};

/** The smallest and largest of `count` stored values (in parallel). */
std::pair<std::int16_t, std::int16_t> ValueRange(const std::int16_t * voxels, std::size_t count);

} // namespace tfad

#endif
