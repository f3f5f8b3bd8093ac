#ifndef tfadSignificance_h
#define tfadSignificance_h

#include "tfadBlockMetadata.h"
#include "tfadLevel.h"
#include "tfadTransferFunctionContent.h"

#include <array>
#include <cstdint>

namespace tfad
{
/** s(λ) for λ = L1, L2, L4, L8, L16, indexed by PartIndex; s(L16) = 0. */
using Significance = std::array<double, kReadLevelCount>;

/** A block reconstructed at every read level, 16^3 stored values each, indexed by PartIndex. */
using BlockLevels = std::array<std::array<std::int16_t, kBlockVoxels>, kReadLevelCount>;

/** \brief Fast significance (eq. 2-4) from the meta-data alone.
 *
 * s_F(1) = sum over the histogram, sampled at intervals of width 10 (midpoint x_i, the
 * voxels of the interval as weight), of ΔE(T(x_i), T(average)); s_F(λ) = s_F(1) C_acc(λ) /
 * C_acc(1) with C_acc(λ) the sum of C_RMS above λ. C_acc(1) = 0 (no detail at all): every
 * level shows the block exactly, s = 0.
 */
Significance FastSignificance(const BlockMetadata & metadata, const TransferFunctionContent & content);

/** \brief High-quality significance (eq. 1): the summed ΔE of TF content between each level and L16,
 *  over the block's voxels inside the volume. */
Significance HighQualitySignificance(const BlockLevels & levels, const std::array<std::size_t, 3> & valid,
                                     const TransferFunctionContent & content);

/** RecE, TF-blind: the RMS difference of stored values between each level and L16. */
Significance ReconstructionErrorSignificance(const BlockLevels & levels, const std::array<std::size_t, 3> & valid);

} // namespace tfad

#endif
