#ifndef tfadOcclusion_h
#define tfadOcclusion_h

#include "tfadBlockGrid.h"
#include "tfadBlockMetadata.h"
#include "tfadImageGeometry.h"
#include "tfadLargeBufferAllocator.h"
#include "tfadTransferFunctionContent.h"

#include <cstdint>
#include <vector>

namespace tfad
{
/** \brief The occlusion constants, fitted against renders (Testing/Benchmarks/tfadOcclusionFit).
 *
 * Fast's eq. 7 takes c_α and c_n; HQ, which decodes the voxels, takes the exponent of their
 * light (DecodedOcclusionWeights). The fits over philips-s2010, philips-tilt-s3010 and the
 * abdomen and chest phantoms at 15:1 and 30:1 are in docs/Lod.md.
 */
struct OcclusionParameters
{
  double cAlpha = 0.75;
  double cN = 1.0;
  double lightExponent = 0.625;
};

/** A block's opacity as occlusion sees it, from its histogram and the TF. */
struct BlockOpacity
{
  float alphaNonZero = 0;    ///< α_nz: average opacity per render sample of its voxels with non-zero opacity
  float fractionNonZero = 0; ///< share of its voxels with non-zero opacity
};

/** α_nz and the non-zero share per block: each histogram segment's count spread evenly over
 *  its values (prefix sums of the TF's opacity, O(1) per segment). */
std::vector<BlockOpacity> EstimateBlockOpacity(const std::vector<BlockMetadata> & metadata,
                                               const TransferFunctionContent & content, double renderStep);

/** \brief The share of light a block passes along `samples` render samples of ray.
 *
 * Eq. 7, (1 - c_α α_nz)^(c_n n_nz) with n_nz = samples x the non-zero share f, for the share f
 * of rays that meet the block's non-transparent voxels; the other rays pass untouched. Eq. 7
 * alone spreads a half-filled block's opacity over every ray through it and darkens what
 * lies beside a bone as much as what lies behind it (project decision, README "Occlusion").
 */
double Transmittance(const BlockOpacity & opacity, const OcclusionParameters & parameters, double samples);

/** The sums OcclusionWeights fills (per thread and block), kept by a caller that asks again
 *  (a viewpoint change): fresh pages cost more here than the rays. */
struct OcclusionWorkspace
{
  std::vector<std::uint64_t> light;
  std::vector<std::uint32_t> steps;
};

/** \brief Fast's occlusion, the average incoming light per block (eq. 6-7): a low-resolution ray cast over the block grid.
 *
 * Orthographic rays along `viewDirection` (from the viewer into the scene), half a block
 * apart, march in quarter-block steps; a block's weight is the light entering it, I_in,
 * averaged over the rays through it by path length, and each step attenuates by
 * I_out = I_in (1 - c_α α_nz)^(c_n n_nz) for the part of the block traversed, with n_nz the
 * render samples through a block (block side / render step) times its non-zero share. A
 * block's own opacity does not lower its weight: its front is what is seen. Blocks no ray
 * reaches keep weight 1. The same weights for any number of threads.
 */
std::vector<float> OcclusionWeights(const BlockGrid & grid, const ImageGeometry & geometry,
                                    const std::vector<BlockOpacity> & opacity, const glm::dvec3 & viewDirection,
                                    const OcclusionParameters & parameters, double renderStep,
                                    OcclusionWorkspace * workspace = nullptr);

/** \brief The TF's opacity per render step of every stored value, in 1/255 (255: opaque). */
class StepOpacityTable
{
public:
  StepOpacityTable(const TransferFunctionContent & content, double renderStep);

  /** A block's voxels' opacities: the input of DecodedOcclusionWeights. */
  void Apply(const std::int16_t * voxels, std::uint8_t * opacity) const;

private:
  int                       m_Low, m_High;
  std::vector<std::uint8_t> m_ByValue;
};

/** \brief Every voxel's opacity per render step (StepOpacityTable), block after block, kept only
 *  for the blocks that may hold some.
 *
 * A block whose values the TF leaves transparent (BlockClass::NoContent) passes all light: HQ's
 * rays neither store nor read its voxels, which keeps the memory (and the caches) to the tissue.
 */
class StepOpacityVolume
{
public:
  StepOpacityVolume() = default;
  /** Room for the blocks b with `mayBeOpaque[b]`, their voxels transparent until written. */
  explicit StepOpacityVolume(const std::vector<bool> & mayBeOpaque);

  bool Empty() const { return m_SlotOf.empty(); }
  /** Block b's kBlockVoxels opacities, or nullptr where the block is transparent. */
  std::uint8_t *       Block(std::size_t b) { return m_SlotOf[b] == kTransparent ? nullptr : &m_Voxels[Offset(b)]; }
  const std::uint8_t * Block(std::size_t b) const { return m_SlotOf[b] == kTransparent ? nullptr : &m_Voxels[Offset(b)]; }

private:
  static constexpr std::uint32_t kTransparent = ~std::uint32_t(0);
  std::size_t Offset(std::size_t b) const { return std::size_t(m_SlotOf[b]) * kBlockVoxels; }

  std::vector<std::uint32_t>                                    m_SlotOf; ///< per block: its place in m_Voxels, or kTransparent
  std::vector<std::uint8_t, LargeBufferAllocator<std::uint8_t>> m_Voxels;
};

/** How far apart HQ's occlusion rays are, in units of the finest voxel spacing. */
constexpr double kDecodedRaySpacing = 2.0;

/** \brief HQ's occlusion: the light that reaches the decoded voxels, per block.
 *
 * HQ decodes every block it may read (content and apron) at L16 exact; `stepOpacity` holds
 * each voxel's opacity per render step (StepOpacityTable) where it may be opaque. Orthographic rays
 * along `viewDirection`, kDecodedRaySpacing apart in mm, march it at the render step (nearest
 * voxel), and a block's weight is the mean light that reaches its samples, raised to
 * `lightExponent`. Unlike eq. 7's I_in, a block's own opacity lowers it, which over-darkens an
 * opaque block whose front is seen; the fitted exponent (below 1) lifts such blocks, and ΔE in
 * CIELUV falls more slowly than the light (docs/Lod.md, "Occlusion"). Blocks no ray reaches
 * keep weight 1. The same weights for any number of threads.
 */
std::vector<float> DecodedOcclusionWeights(const BlockGrid & grid, const ImageGeometry & geometry,
                                           const StepOpacityVolume & stepOpacity,
                                           const glm::dvec3 & viewDirection, double lightExponent,
                                           double renderStep, OcclusionWorkspace * workspace = nullptr);

} // namespace tfad

#endif
