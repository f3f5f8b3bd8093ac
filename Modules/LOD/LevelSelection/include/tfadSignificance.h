#ifndef tfadSignificance_h
#define tfadSignificance_h

#include "tfadBlockMetadata.h"
#include "tfadLevel.h"
#include "tfadTransferFunctionContent.h"

#include <array>
#include <cstdint>

namespace tfad
{
/** s of every read state, indexed as kReadStates; s(L16 exact) = 0. */
using Significance = std::array<double, kReadStateCount>;

/** One face of a block: its outermost 16 x 16 voxels towards a neighbour, the lower of the
 *  two other axes fastest. */
using BlockFace = std::array<std::int16_t, kBlockSide * kBlockSide>;
/** A block's faces towards -x, +x, -y, +y, -z, +z (face f lies on axis f / 2). */
using BlockFaces = std::array<BlockFace, 6>;
/** The faces of a block of 16^3 stored values, into `faces` (in place: HQ writes them straight
 *  into its slabs, where a copy of each cost more than making it). */
void FacesOf(const std::int16_t * block, BlockFaces & faces);
/** For each face f of a block, the face (f ^ 1) of the neighbour across it, exact; null at the
 *  volume's edge and beside a block no selection reads (its stand-in is what borders then). */
using NeighbourFaces = std::array<const BlockFace *, 6>;

/** The averages of a block's face neighbours that a selection reads (at most six). */
struct NeighbourAverages
{
  std::array<double, 6> averages{};
  std::size_t           count = 0;
};

/** \brief Fast's estimate of each read state times this matches HQ's on average.
 *
 * Fast's law s_F(1) C_acc(λ) / C_acc(1) falls faster with the level than HQ's ΔE does: against
 * HQ, the same blocks' L2 was low by a factor 0.7, L8 by 0.3–0.4, while (L16, p) came out about
 * right, so Fast's ranking stopped blocks at L8 that HQ takes to L16. The factors are exp(−mean
 * log(s_F / s_HQ)) per state over the blocks with varying TF content of philips-tilt-s3010 and
 * philips-s2010 (ct-soft-tissue-bone), the abdomen and the chest phantoms (their TFs), each data
 * set weighing the same: `Testing/Benchmarks/tfadFastFit` measures them (docs/Lod.md). L16
 * exact has s = 0.
 */
constexpr std::array<double, kReadStateCount> kFastStateCalibration{ 0.886, 1.367, 1.929, 2.485, 2.966,
                                                                     3.079, 1.168, 0.974, 1.0 };

/** \brief kFastStateCalibration for meta-data with state errors, fitted the same way
 *  (`tfadFastFit --exact-metadata`, docs/Lod.md "Fast's meta-data"). */
constexpr std::array<double, kReadStateCount> kFastStateErrorCalibration{ 1.268, 1.150, 1.086, 1.016, 1.025, 1.027, 0.756, 0.751, 1.0 };

/** \brief Fast significance (eq. 2-4) from the meta-data alone.
 *
 * s_F(1) = sum over the histogram, sampled at intervals of width 10 (midpoint x_i, the
 * voxels of the interval as weight), of ΔE(T(x_i), T(average)); s_F(λ) = s_F(1) C_acc(λ) /
 * C_acc(1) with C_acc(λ) the sum of C_RMS above λ, times the state's kFastStateCalibration. A precision is a state like a level: for
 * (L8, p) and (L16, p) C_acc counts, instead of the C_RMS of L8's (and L16's) details, the RMS
 * of what precision p leaves out of them (the layer errors of the meta-data). C_acc(1) = 0 (no
 * detail at all): every state shows the block exactly, s = 0.
 *
 * As HQ's, s_F(1) also counts the render's interpolation across borders: for each neighbour
 * read, a face's share (1/16) of the histogram at the midpoints with the neighbour's average,
 * against the block's average at the midpoint.
 *
 * Meta-data with state errors (BlockMetadata::hasStateErrors) replace the law for the block's
 * own voxels: each state's ΔE is summed over where the bins' voxels lie (their centroids) and
 * where the state moves them (its error's mean and spread); the border term keeps the law, and
 * the calibration is kFastStateErrorCalibration.
 */
Significance FastSignificance(const BlockMetadata & metadata, const TransferFunctionContent & content,
                              const NeighbourAverages & neighbours = {});

/** \brief High-quality significance (eq. 1) and what the render's interpolation adds to it.
 *
 * The summed ΔE of TF content between each state and L16 exact over the block's voxels inside
 * the volume, plus over each pair of a face voxel and the neighbour's voxel beside it, the ΔE
 * of the content at their midpoint (the neighbour taken exact): the renderer interpolates
 * across block borders, so a block whose own voxels are all transparent or all of one colour
 * still changes what its neighbours' border looks like. `peak`, if given, gets each state's
 * largest ΔE of one voxel or pair.
 */
Significance HighQualitySignificance(const BlockStates & states, const std::array<std::size_t, 3> & valid,
                                     const TransferFunctionContent & content, const NeighbourFaces & neighbours = {},
                                     Significance * peak = nullptr);

/** \brief HighQualitySignificance in steps, for a selection that cannot keep every block's
 *  states until its neighbours are decoded: the voxels first, then face by face, 0 to 5, which
 *  sums in the same order and so gives the same figures. */
struct HighQualitySums
{
  Significance sum{};
  Significance peak{};
};
/** One face of a block at every state but the full one. */
using FaceStates = std::array<BlockFace, kFullState>;
/** Every face of a block at every state but the full one: [face][state]. */
using StateFaces = std::array<FaceStates, 6>;
void StateFacesOf(const BlockStates & states, StateFaces & faces);
/** Adds the block's voxels inside the volume. */
void AddVoxelDeltaE(const BlockStates & states, const std::array<std::size_t, 3> & valid,
                    const TransferFunctionContent & content, HighQualitySums & sums);
/** Adds face f's pairs with the neighbour's face across it (`beside`), given the block's own
 *  face f at every state (`states`) and exact (`exact`). */
void AddFaceDeltaE(const FaceStates & states, const BlockFace & exact, std::size_t f, const BlockFace & beside,
                   const std::array<std::size_t, 3> & valid, const TransferFunctionContent & content,
                   HighQualitySums & sums);

/** RecE, TF-blind: the RMS difference of stored values between each state and L16 exact. */
Significance ReconstructionErrorSignificance(const BlockStates & states, const std::array<std::size_t, 3> & valid);

} // namespace tfad

#endif
