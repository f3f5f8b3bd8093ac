#ifndef tfadRayCaster_h
#define tfadRayCaster_h

#include "tfadCamera.h"
#include "tfadClassification.h"
#include "tfadImageGeometry.h"
#include "tfadIndexRay.h"
#include "tfadInterblockSampler.h"
#include "tfadLevel.h"
#include "tfadTrilinearSampler.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace tfad
{
class RayCaster;
namespace avx2
{
template <typename TLanes, bool kAdaptive>
class PacketMarch;
void MarchPacket(const RayCaster & caster, const Ray * rays, std::size_t count, float * const * pixels);
} // namespace avx2
namespace avx512
{
template <typename TLanes, bool kAdaptive>
class PacketMarch;
void MarchPacket(const RayCaster & caster, const Ray * rays, std::size_t count, float * const * pixels);
} // namespace avx512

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
  Lighting    lighting;    ///< the coefficients of `shading`
  /** Emission (front to back) or the TF at the ray's largest (MIP) or smallest value (MinIP);
   *  MIP and MinIP take no shading or early termination, as in VTK; with empty-space skipping
   *  they cross unsampled the cells that cannot change the pixel. */
  Compositing compositing = Compositing::Emission;
  /** A multiresolution volume's blocks sampled at their own spacing (step x 16 / side), the
   *  opacity corrected for each segment's length; off (the default): every block at `step`.
   *  At Fast 15:1 and 30:1 on the real CT and the abdomen phantom 99-100% of a frame's samples
   *  lie in L16 blocks (docs/Multiresolution.md, "Where a frame's samples lie"), so it saves
   *  1-7% of the samples and the packets' lanes, apart in their lattices, take longer: a
   *  choice, not the default. */
  bool        adaptiveSampling = false;
  /** Rays marched in packets, in vector registers, where the CPU has AVX2 and the render is
   *  pre-integrated or a projection: the same image as one ray at a time within 5e-4 per channel
   *  (2e-3 shaded: float positions; tested, fixed and adaptive), two to four times as fast. */
  bool        rayPackets = true;
  /** Rays per packet: 16 (AVX-512) or 8 (AVX2); 0, the default, takes the widest the CPU has.
   *  Where the CPU lacks AVX-512, 16 falls back to 8. */
  unsigned    packetLanes = 0;
};

/** A rectangle of image pixels: columns [x0, x1), rows [y0, y1). */
struct PixelRegion
{
  std::size_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

/** \brief A volume ray caster over int16 stored values, full-resolution or multiresolution.
 *
 * Rays are marched through the volume's box (voxels of the given spacing around their
 * centres) on a lattice of `step` mm counted from the ray origin, plus the entry and exit
 * points, so the optical depth through the volume is exact for constant extinction. The
 * march walks the volume cell by cell (8^3 voxels, two per block side); the sampler
 * (trilinear, or interblock for a multiresolution volume) and the classifier (pre-integrated
 * or post-classified) are inline functors. Each segment between two samples is classified
 * and composited front to back into premultiplied linear RGBA, in float. Empty-space
 * skipping jumps over cells whose reachable values (for trilinear interpolation the cell's
 * voxels and the next one along each axis; for interblock interpolation the blocks whose
 * weight reaches into the cell) have no opacity: exactly, since a segment inside such a cell
 * cannot have any; across a macro-cell of kMacroCells^3 empty cells in one jump. Gradients
 * (central differences of the interpolated volume) are computed only with shading on, lit as
 * RenderSettings::lighting says.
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
  /** Samples per spacing 1, 2, 4, 8, 16 voxels of the block they lie in. */
  using SpacingCounts = std::array<std::uint64_t, 5>;
  /** With adaptive sampling of a multiresolution volume, the samples so far by the spacing of
   *  their blocks (L16, L8, L4, L2, L1 or discarded): where a frame's samples go. Zero otherwise. */
  SpacingCounts SamplesBySpacing() const
  {
    SpacingCounts counts{};
    for (std::size_t n = 0; n < counts.size(); ++n)
    {
      counts[n] = m_SamplesBySpacing[n];
    }
    return counts;
  }

  /** Voxels per side of the empty-space cells. */
  static constexpr std::size_t kCellSide = kBlockSide / 2;
  /** Cells per side of the macro-cells, over which a ray in empty space jumps in one step when
   *  all their cells are empty. */
  static constexpr std::size_t kMacroCells = 4;
  /** Gradients shorter than this (stored values per mm) are flat: no shading. Below any edge in
   *  CT (its noise alone is ~10 per mm), above the float rounding of interpolated values
   *  (~1e-4), which would otherwise shade flat regions with random normals. */
  static constexpr double kFlatGradient = 1e-2;
  /** The rays per packet this CPU runs for `requested` lanes (RenderSettings::packetLanes):
   *  16 with AVX-512 where asked for or by default, 8 with AVX2 and FMA, 0 without them. */
  static unsigned PacketLanes(unsigned requested = 0);

private:
  struct ValueRange
  {
    int  low = std::numeric_limits<int>::max(), high = std::numeric_limits<int>::min();
    void Add(int value) { low = std::min(low, value), high = std::max(high, value); }
  };
  /** The empty-space map from the values a sample inside each cell can take, and the
   *  macro-cells all of whose cells are empty. */
  template <typename TRangeOfCell>
  void MarkEmptyCells(TRangeOfCell rangeOfCell);
  /** Where the ray leaves the empty space around an empty `cell`: its macro-cell if that is
   *  empty as a whole, else the cell itself. */
  double LeaveEmpty(const IndexRay & ray, const std::array<std::size_t, 3> & cell) const;
  /** The cell a point in index coordinates lies in (points outside go to the nearest cell). */
  std::array<std::size_t, 3> CellOf(const glm::dvec3 & p) const;
  /** True if the TF has no opacity anywhere the point classifier reads for values in [low, high]. */
  bool TransparentBetween(float low, float high) const;

  struct CellContext; ///< what the one-ray march knows of the cell a sample lies in (tfadRayCaster.cxx)
  /** The cell and block of a point `p` on `ray`, and where the ray leaves them (`blocks`: the
   *  block grid's size). */
  template <typename TSampler>
  CellContext Locate(const TSampler & sampler, const IndexRay & ray, const std::array<std::size_t, 3> & blocks,
                     const glm::dvec3 & p) const;
  /** The ray in index coordinates and where it enters and leaves the volume; false if it misses. */
  bool Enter(const Ray & ray, IndexRay & indexRay, double & tEnter, double & tExit) const;
  template <typename TSampler, typename TClassifier>
  void March(const TSampler & sampler, const Ray & ray, const TClassifier & classify, float * pixel) const;
  /** MIP or MinIP: the largest or smallest sample on the ray's lattice, then the TF there (its
   *  opacity per unit distance, 1 mm, as VTK's). With empty-space skipping on, a cell whose
   *  values cannot pass the extreme found so far, or can pass it only through values without
   *  opacity, is crossed unsampled: the same pixel. */
  template <typename TSampler>
  void MarchExtremum(const TSampler & sampler, const Ray & ray, float * pixel) const;
  /** True if the samples of a cell with this range cannot change a projection's pixel, given
   *  the ray's extreme so far (MIP: `maximum`; MinIP). */
  bool Beaten(const ValueRange & range, float extreme, bool maximum) const;
  /** A projection's pixel: the TF at its extreme value, opacity per unit distance (1 mm). */
  void ProjectionPixel(float extreme, float * pixel) const;
  // The packet march in each lane set (tfadPacketMarch.hxx).
  template <typename TLanes, bool kAdaptive>
  friend class avx2::PacketMarch;
  template <typename TLanes, bool kAdaptive>
  friend class avx512::PacketMarch;
  friend void avx2::MarchPacket(const RayCaster &, const Ray *, std::size_t, float * const *);
  friend void avx512::MarchPacket(const RayCaster &, const Ray *, std::size_t, float * const *);
  template <typename TSampler>
  void RenderWith(const TSampler & sampler, const Camera & camera, const PixelRegion & region, float * rgba,
                  std::size_t rowPitch) const;

  ImageGeometry                 m_Geometry;
  const TransferFunctionTable & m_Table;
  RenderSettings                m_Settings;
  PointClassifier               m_Point;
  PreIntegratedClassifier       m_PreIntegrated;
  std::array<std::size_t, 3>    m_Cells{};
  std::vector<std::uint8_t>     m_EmptyCell;
  std::vector<ValueRange>       m_CellRange; ///< the values a sample inside each cell can take
  std::vector<ValueRange>       m_MacroRange; ///< the union of its cells' ranges
  std::vector<std::uint32_t>    m_OpaqueBefore; ///< TF entries with opacity before each entry
  std::array<std::size_t, 3>    m_Macros{};
  std::vector<std::uint8_t>     m_EmptyMacro;
  bool                          m_PacketIndexFits = false; ///< voxel (or pool) indices fit the packets' int32 lanes
  std::optional<TrilinearSampler>    m_Trilinear;
  std::optional<InterblockSampler>   m_Interblock;
  mutable std::atomic<std::uint64_t> m_Gradients{ 0 };
  mutable std::atomic<std::uint64_t> m_Samples{ 0 };
  mutable std::array<std::atomic<std::uint64_t>, 5> m_SamplesBySpacing{};
  /** Adds a ray's or a packet's counts (adaptive sampling only: otherwise nothing is counted);
   *  only the levels it met, as every add is an atomic the threads share. */
  void AddBySpacing(const SpacingCounts & counts) const
  {
    for (std::size_t n = 0; n < counts.size() && m_Settings.adaptiveSampling; ++n)
    {
      if (counts[n] != 0)
      {
        m_SamplesBySpacing[n] += counts[n];
      }
    }
  }
};

} // namespace tfad

#endif
