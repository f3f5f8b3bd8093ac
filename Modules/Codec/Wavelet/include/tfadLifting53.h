#ifndef tfadLifting53_h
#define tfadLifting53_h

#include "tfadLevel.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tfad
{
/** \brief The reversible integer LeGall 5/3 wavelet of JPEG 2000 on one 16^3 block.
 *
 * Separable lifting along x, then y, then z, four decomposition levels (16 -> 8 -> 4 -> 2
 * -> 1), whole-sample symmetric extension at the block border, Mallat layout: after the
 * forward transform the n^3 corner of the block (n = 1, 2, 4, 8, 16) holds level Ln.
 * Inverse53(Forward53(x)) == x bit for bit for any int16 input (coefficients need int32).
 */
namespace wavelet
{
/** Forward transform in place. */
void Forward53(std::int32_t * block);

/** \brief Inverse transform in place, reconstructing a read level at 16^3.
 *
 * Coefficients outside the level^3 corner are taken as zero (and not read), which makes the
 * finer levels interpolate linearly inside the block and repeat at its border.
 */
void Inverse53(std::int32_t * block, Level level = Level::L16);

/** \brief Inverse transform in place up to a read level only: the level's side^3 corner then
 *  holds the block at that resolution, sample (i, j, k) centred on voxel (i, j, k) * 16 / side.
 *
 * These are the 5/3 low-pass values, so a block at L8 is its 8^3 samples rather than their
 * expansion to 16^3. Coefficients outside the corner are left as they are.
 */
void InverseToSamples(std::int32_t * block, Level level);

/** \brief Forward transform of a block held at level `from` (its samples in the from^3 corner)
 *  down to level `to`: the to^3 corner then holds the block's samples at `to`, exactly what
 *  InverseToSamples gives at `to` from the block's coefficients. */
void ForwardToSamples(std::int32_t * block, Level from, Level to);

/** Block positions of the coefficients of a part (0 .. kReadLevelCount - 1), in coding order (subband by subband, raster in each). */
const std::vector<std::uint16_t> & PartScan(std::size_t part);

} // namespace wavelet
} // namespace tfad

#endif
