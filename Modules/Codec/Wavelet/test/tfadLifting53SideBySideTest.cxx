#include "tfadLifting53.h"
#include "tfadLifting53SideBySide.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

namespace w = tfad::wavelet;

namespace
{
constexpr std::size_t kBlocks = 32;

/** kBlocks blocks of coefficients: forward transforms of int16 samples, and a few of values that
 *  no transform gives (the extremes of int32, where every step wraps). */
std::vector<std::vector<std::int32_t>>
Blocks(std::uint32_t seed)
{
  std::mt19937                           random(seed);
  std::uniform_int_distribution<int>     sample(-32768, 32767);
  std::uniform_int_distribution<int>     extreme(std::numeric_limits<std::int32_t>::min(),
                                                 std::numeric_limits<std::int32_t>::max());
  std::vector<std::vector<std::int32_t>> blocks(kBlocks, std::vector<std::int32_t>(tfad::kBlockVoxels));
  for (std::size_t k = 0; k < kBlocks; ++k)
  {
    for (auto & v : blocks[k])
    {
      v = k % 8 == 7 ? extreme(random) : sample(random);
    }
    if (k % 8 != 7)
    {
      w::Forward53(blocks[k].data());
    }
  }
  return blocks;
}
} // namespace

TEST(Lifting53SideBySide, EveryBlockEndsAsItsOwnInverseAtEveryLevel)
{
  if (!w::SideBySideInverseAvailable())
  {
    GTEST_SKIP() << "no AVX-512 on this processor";
  }
  for (tfad::Level level : tfad::kReadLevels)
  {
    const auto                blocks = Blocks(static_cast<std::uint32_t>(level));
    std::vector<std::int32_t> sideBySide(tfad::kBlockVoxels * kBlocks);
    for (std::size_t k = 0; k < kBlocks; ++k)
    {
      for (std::size_t n = 0; n < tfad::kBlockVoxels; ++n)
      {
        sideBySide[n * kBlocks + k] = blocks[k][n];
      }
    }
    w::Inverse53SideBySide(sideBySide.data(), kBlocks, level);
    for (std::size_t k = 0; k < kBlocks; ++k)
    {
      auto alone = blocks[k];
      w::Inverse53(alone.data(), level);
      for (std::size_t n = 0; n < tfad::kBlockVoxels; ++n)
      {
        ASSERT_EQ(sideBySide[n * kBlocks + k], alone[n]) << "level " << tfad::Side(level) << " block " << k << " at " << n;
      }
    }
  }
}

TEST(Lifting53SideBySide, RefusesADiscardedLevelAndACountOfBlocksNotAMultipleOf16)
{
  std::vector<std::int32_t> blocks(tfad::kBlockVoxels * 16);
  EXPECT_THROW(w::Inverse53SideBySide(blocks.data(), 16, tfad::Level::Discarded), std::invalid_argument);
  EXPECT_THROW(w::Inverse53SideBySide(blocks.data(), 8, tfad::Level::L16), std::invalid_argument);
}
