#ifndef tfadInterblockSampler_h
#define tfadInterblockSampler_h

#include "tfadMultiresolutionVolume.h"

#include <array>

namespace tfad
{
/** \brief Samples a multiresolution volume at any point, continuously across blocks of any levels.
 *
 * Interblock interpolation after Ljung, Lundström and Ynnerman (EuroVis 2006), on this
 * toolkit's samples. A block at level L (r = 16 / Side(L) voxels between its samples) holds
 * samples on the voxels 16 B + r i, i = 0 .. Side(L) - 1, so its sample box along an axis is
 * [16 B, 16 B + 16 - r]; inside it the value is plain trilinear interpolation of that block's
 * samples. Between the box of block B and the first sample of block B + 1 (a gap of r_B
 * voxels) the value blends the blocks around the point, each taken at the point clamped into
 * its own box, with weights that are products over the axes of linear ramps across the gap
 * (the ramp along an axis belongs to the lower block of the pair in the same row), normalised
 * to sum to one. So the value is continuous for any mix of levels, exactly trilinear where the
 * blocks around are at L16 (the gap is then one voxel), and needs no padding or replicated
 * samples.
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

private:
  /** The value of one block at a point clamped into its sample box. */
  float BlockValue(std::size_t block, const std::array<double, 3> & p) const;
  /** Voxels between the block's samples (1 for a discarded block: its box is the whole block). */
  std::size_t Spacing(std::size_t block) const;

  const MultiresolutionVolume & m_Volume;
  std::array<std::size_t, 3>    m_Size;
  std::array<std::size_t, 3>    m_Blocks;
};

} // namespace tfad

#endif
