#ifndef tfadRayCaster_h
#define tfadRayCaster_h

#include "tfadCamera.h"
#include "tfadClassification.h"
#include "tfadImageGeometry.h"
#include "tfadInterblockSampler.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace tfad
{
/** What a render computes: each effect costs only when asked for. */
struct RenderSettings
{
  std::size_t width = 512;
  std::size_t height = 512;
  double      step = 0.5;            ///< mm between samples
  bool        preIntegration = true;
  double      earlyTermination = 0.995; ///< a ray stops at this opacity; 1 or more never stops early
  bool        emptySpaceSkipping = true;
  bool        shading = false;
  /** A multiresolution volume's blocks sampled at their own spacing (step x 16 / side), the
   *  opacity corrected for each segment's length; off: every block at `step`. */
  bool        adaptiveSampling = true;
};

/** A rectangle of image pixels: columns [x0, x1), rows [y0, y1). */
struct PixelRegion
{
  std::size_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

/** \brief A floating-point volume ray caster over int16 stored values.
 *
 * Rays are marched through the volume's box (voxels of the given spacing around their
 * centres) on a lattice of `step` mm counted from the ray origin, plus the entry and exit
 * points, so the optical depth through the volume is exact for constant extinction. Samples
 * are trilinear; each segment between two samples is classified by the chosen functor
 * (pre-integrated or post-classified) and composited front to back into premultiplied
 * linear RGBA. Empty-space skipping jumps over 16^3 blocks whose values (with a one-voxel
 * apron, the reach of trilinear interpolation) have no opacity: exactly, since a segment
 * inside such a block cannot have any. Gradients (central differences of the interpolated
 * volume) are computed only with shading on.
 */
class RayCaster
{
public:
  /** A full-resolution volume of stored values, x fastest, trilinear. */
  RayCaster(const std::int16_t * volume, const ImageGeometry & geometry, const TransferFunctionTable & table,
            const RenderSettings & settings);
  /** A multiresolution volume, each block at its own level, with interblock interpolation. */
  RayCaster(const MultiresolutionVolume & volume, const ImageGeometry & geometry, const TransferFunctionTable & table,
            const RenderSettings & settings);

  /** \brief Renders the pixels of `region` of the width x height image.
   *
   * `rgba` points at the region's first pixel (x0, y0); rows are `rowPitch` floats apart.
   */
  void Render(const Camera & camera, const PixelRegion & region, float * rgba, std::size_t rowPitch) const;

  /** Gradient evaluations so far: zero unless shading is on. */
  std::uint64_t GradientEvaluations() const { return m_Gradients; }
  /** Volume samples taken along rays so far. */
  std::uint64_t Samples() const { return m_Samples; }

private:
  struct ValueRange
  {
    int  low = std::numeric_limits<int>::max(), high = std::numeric_limits<int>::min();
    void Add(int value) { low = std::min(low, value), high = std::max(high, value); }
    void Add(const ValueRange & other) { low = std::min(low, other.low), high = std::max(high, other.high); }
  };
  /** The empty-space map from the values a sample inside each block can take. */
  template <typename TRangeOfBlock>
  void MarkEmptyBlocks(TRangeOfBlock rangeOfBlock);

  template <typename TClassifier>
  void March(const Ray & ray, const TClassifier & classify, float * pixel) const;

  float   Sample(double x, double y, double z) const;
  glm::dvec3 Gradient(double x, double y, double z) const;
  bool    BlockIsEmpty(double x, double y, double z) const;

  const std::int16_t *          m_Volume = nullptr;
  ImageGeometry                 m_Geometry;
  const TransferFunctionTable & m_Table;
  RenderSettings                m_Settings;
  PointClassifier               m_Point;
  PreIntegratedClassifier       m_PreIntegrated;
  std::array<std::size_t, 3>    m_Blocks{};
  std::vector<std::uint8_t>     m_EmptyBlock;
  std::optional<InterblockSampler>   m_Interblock;
  mutable std::atomic<std::uint64_t> m_Gradients{ 0 };
  mutable std::atomic<std::uint64_t> m_Samples{ 0 };
};

} // namespace tfad

#endif
