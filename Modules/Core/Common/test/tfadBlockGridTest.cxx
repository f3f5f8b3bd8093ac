#include "tfadBlockGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

TEST(BlockGrid, CountsAndExtentsOfAnOddVolume)
{
  const tfad::BlockGrid grid({ 17, 33, 5 });
  EXPECT_EQ(grid.BlockCounts(), (std::array<std::size_t, 3>{ 2, 3, 1 }));
  EXPECT_EQ(grid.BlockCount(), 6u);
  EXPECT_EQ(grid.ValidExtent(0), (std::array<std::size_t, 3>{ 16, 16, 5 }));
  EXPECT_EQ(grid.ValidExtent(5), (std::array<std::size_t, 3>{ 1, 1, 5 }));
  EXPECT_EQ(grid.BlockCoordinates(5), (std::array<std::size_t, 3>{ 1, 2, 0 }));
  EXPECT_THROW(tfad::BlockGrid({ 0, 4, 4 }), std::invalid_argument);
}

TEST(BlockGrid, ExtractReplicatesTheEdgeAndInsertRestoresTheVolume)
{
  const std::array<std::size_t, 3> size{ 17, 18, 3 };
  std::vector<std::int16_t>        volume(size[0] * size[1] * size[2]);
  for (std::size_t n = 0; n < volume.size(); ++n)
  {
    volume[n] = static_cast<std::int16_t>(n * 7 - 1000);
  }
  const tfad::BlockGrid     grid(size);
  std::vector<std::int32_t> block(tfad::kBlockVoxels);
  std::vector<std::int16_t> restored(volume.size(), 0);
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    grid.Extract(volume.data(), b, block.data());
    grid.Insert(block.data(), b, restored.data());
  }
  EXPECT_EQ(restored, volume);
  // Block 1 holds column x = 16 only: every x repeats it, every z >= 3 repeats z = 2.
  grid.Extract(volume.data(), 1, block.data());
  const auto at = [&](std::size_t x, std::size_t y, std::size_t z) { return volume[(z * size[1] + y) * size[0] + x]; };
  EXPECT_EQ(block[(15 * 16 + 4) * 16 + 9], at(16, 4, 2));
  EXPECT_EQ(block[(0 * 16 + 1) * 16 + 0], at(16, 1, 0));
}

TEST(BlockGrid, InsertClampedWritesTheValidPartOfEachBlockClampedToInt16)
{
  // Whole rows (block 0) and a cut row (block 1, x = 16 only), values beyond int16 both ways.
  const std::array<std::size_t, 3> size{ 17, 18, 3 };
  const tfad::BlockGrid            grid(size);
  std::vector<std::int16_t>        volume(size[0] * size[1] * size[2], 7);
  const auto value = [](std::size_t n) { return static_cast<std::int32_t>(n % 5 == 0 ? -70000 - n : n % 5 == 1 ? 40000 + n : n * 3 - 6000); };
  const auto clamped = [](std::int32_t v) { return static_cast<std::int16_t>(std::clamp(v, -32768, 32767)); };
  std::vector<std::int32_t> block(tfad::kBlockVoxels);
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    for (std::size_t n = 0; n < block.size(); ++n)
    {
      block[n] = value(n + b);
    }
    grid.InsertClamped(block.data(), b, volume.data());
  }
  for (std::size_t z = 0; z < size[2]; ++z)
    for (std::size_t y = 0; y < size[1]; ++y)
      for (std::size_t x = 0; x < size[0]; ++x)
      {
        const std::size_t b = (x / 16) + 2 * (y / 16);
        const std::size_t n = ((z % 16) * 16 + y % 16) * 16 + x % 16;
        ASSERT_EQ(volume[(z * size[1] + y) * size[0] + x], clamped(value(n + b))) << x << ' ' << y << ' ' << z;
      }
}
