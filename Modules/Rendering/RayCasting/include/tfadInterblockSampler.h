#ifndef tfadInterblockSampler_h
#define tfadInterblockSampler_h

#include "tfadMultiresolutionVolume.h"

#include <array>
#include <vector>

namespace tfad
{
/** \brief Samples a multiresolution volume at any point, continuously across blocks of any levels.
 *
 * Interblock interpolation after Ljung, Lundström and Ynnerman (EuroVis 2006), on this
 * toolkit's samples. A block at level L (r = 16 / Side(L) voxels between its samples) holds
 * samples on the voxels 16 B + r i, i = 0 .. Side(L) - 1, so its sample box along an axis is
 * [16 B, 16 B + 16 - r], and the gap to the first sample of block B + 1 is r_B voxels. The
 * value at a point blends the (up to eight) blocks around it, each taken at the point clamped
 * into its own box and interpolated trilinearly there, with weights that are products over
 * the axes of linear ramps across the gaps: the ramp along an axis is that of the pair of
 * blocks in the block's own row (the edge weights of the paper's figure 2), and the weights
 * are normalised to sum to one. So the value is continuous for any mix of levels, exactly
 * trilinear where the blocks around are at L16 (every gap is then one voxel), and needs no
 * padding or replicated samples. A block is alone, its own trilinear interpolation, up to the
 * earliest gap of the rows through it: next to a coarser neighbour across another axis that
 * neighbour's row begins blending before this block's own box ends (a project decision; the
 * paper's min/max-distance variants move the ramps instead).
 *
 * A discarded block stands for a constant block at full resolution holding its stand-in
 * value (transparent for the TF it was discarded under): its box is the whole block, so the
 * blend into it spans the lower neighbour's gap only, as in an expanded volume, and no
 * visible block's values reach further into it.
 *
 * Points are continuous voxel indices of the full-resolution volume, clamped into it.
 */
class InterblockSampler
{
public:
  InterblockSampler(const MultiresolutionVolume & volume, const std::array<std::size_t, 3> & volumeSize);

  float operator()(double x, double y, double z) const;

  /** Voxels between the samples of the block around a point (1 for a discarded block). */
  std::size_t SpacingAt(double x, double y, double z) const;

private:
  /** The value of one block (at block coordinates c) at a point clamped into its sample box. */
  float BlockValue(std::size_t block, const std::array<std::size_t, 3> & c, const std::array<double, 3> & p) const;
  /** Voxels between the block's samples (1 for a discarded block: its box is the whole block). */
  std::size_t Spacing(std::size_t block) const;

  const MultiresolutionVolume &      m_Volume;
  std::array<std::size_t, 3>         m_Size;
  std::array<std::size_t, 3>         m_Blocks;
  std::vector<std::array<double, 3>> m_AloneUpTo; ///< per block and axis: up to here no other block has weight
};

} // namespace tfad

#endif
