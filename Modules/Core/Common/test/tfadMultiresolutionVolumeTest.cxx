// The value ranges a multiresolution volume keeps per block and per octant, on constructed blocks.
#include "tfadMultiresolutionVolume.h"

#include <gtest/gtest.h>

namespace
{
using tfad::Level;

/** Two blocks side by side along x: block 0 at L16 (zero, but `bright` at the voxels given),
 *  block 1 at L8 (5, but 50 at sample (7, 0, 0)). */
tfad::MultiresolutionVolume
TwoBlocks(const std::vector<std::array<std::size_t, 3>> & bright)
{
  tfad::MultiresolutionVolume volume(tfad::BlockGrid({ 32, 16, 16 }));
  std::vector<std::int16_t> l16(tfad::kBlockVoxels, 0), l8(512, 5);
  for (std::size_t n = 0; n < bright.size(); ++n)
  {
    const auto & v = bright[n];
    l16[(v[2] * 16 + v[1]) * 16 + v[0]] = std::int16_t(100 * (n + 1));
  }
  l8[7] = 50;
  using Volume = tfad::MultiresolutionVolume;
  Volume::SamplePool pool(Volume::HeldSamples(Level::L16) + Volume::HeldSamples(Level::L8));
  Volume::Store(Level::L16, l16.data(), pool.data());
  Volume::Store(Level::L8, l8.data(), pool.data() + Volume::HeldSamples(Level::L16));
  std::vector<Volume::Entry> index(2);
  index[0].level = Level::L16;
  index[1] = { Volume::HeldSamples(Level::L16), Level::L8, 0, tfad::kExactPrecision };
  volume.Assign(std::move(index), std::move(pool));
  return volume;
}

std::array<int, 8>
Highs(const tfad::MultiresolutionVolume & volume, std::size_t block)
{
  std::array<int, 8> highs{};
  for (std::size_t octant = 0; octant < 8; ++octant)
  {
    highs[octant] = volume.OctantRange(block, octant).high;
  }
  return highs;
}
} // namespace

TEST(MultiresolutionVolume, AnOctantsRangeHoldsTheSamplesItsPointsInterpolate)
{
  // Voxel (3, 3, 3) lies in octant 0 alone; (8, 2, 12) on the face between octants 4 and 5,
  // which both read it; (8, 8, 8) on the corner every octant shares.
  const auto volume = TwoBlocks({ { 3, 3, 3 }, { 8, 2, 12 }, { 8, 8, 8 } });
  EXPECT_EQ(Highs(volume, 0), (std::array<int, 8>{ 300, 300, 300, 300, 300, 300, 300, 300 }));
  const auto withoutCentre = TwoBlocks({ { 3, 3, 3 }, { 8, 2, 12 } });
  EXPECT_EQ(Highs(withoutCentre, 0), (std::array<int, 8>{ 100, 0, 0, 0, 200, 200, 0, 0 }));
  for (std::size_t octant = 0; octant < 8; ++octant)
  {
    EXPECT_EQ(withoutCentre.OctantRange(0, octant).low, 0);
  }
  // L8, samples 2 voxels apart: sample 7 along x (voxel 14) is read by the upper half along x
  // (samples 4 to 7) only, and only where y and z are in their lower halves (samples 0 to 5).
  EXPECT_EQ(Highs(volume, 1), (std::array<int, 8>{ 5, 50, 5, 5, 5, 5, 5, 5 }));
  // The block's range is what it holds; block 0's apron is incomplete (block 1 is at L8), so
  // the apron repeats block 0's own voxels.
  EXPECT_FALSE(volume.HasCompleteApron(0));
  EXPECT_EQ(volume.RangeOf(0).high, 300);
  EXPECT_EQ(volume.RangeOf(1).low, 5);
  EXPECT_EQ(volume.RangeOf(1).high, 50);
}
