#include "tfadLifting53.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <vector>

namespace w = tfad::wavelet;

namespace
{
std::vector<std::int32_t>
RandomBlock(std::uint32_t seed, int low, int high)
{
  std::mt19937                       random(seed);
  std::uniform_int_distribution<int> value(low, high);
  std::vector<std::int32_t>          block(tfad::kBlockVoxels);
  for (auto & v : block)
  {
    v = value(random);
  }
  return block;
}

int
At(std::size_t x, std::size_t y, std::size_t z)
{
  return static_cast<int>(z * 256 + y * 16 + x);
}
} // namespace

TEST(Lifting53, InverseUndoesForwardBitForBitOverTheInt16Range)
{
  for (std::uint32_t seed = 0; seed < 20; ++seed)
  {
    const auto original = RandomBlock(seed, -32768, 32767);
    auto       block = original;
    w::Forward53(block.data());
    EXPECT_NE(block, original);
    w::Inverse53(block.data());
    ASSERT_EQ(block, original) << "seed " << seed;
  }
  // The extremes, alternating: the largest detail coefficients there are.
  std::vector<std::int32_t> extreme(tfad::kBlockVoxels);
  for (std::size_t n = 0; n < extreme.size(); ++n)
  {
    extreme[n] = ((n + n / 16 + n / 256) % 2) ? 32767 : -32768;
  }
  auto block = extreme;
  w::Forward53(block.data());
  w::Inverse53(block.data());
  EXPECT_EQ(block, extreme);
}

TEST(Lifting53, ConstantBlockIsItsL1CoefficientAlone)
{
  std::vector<std::int32_t> block(tfad::kBlockVoxels, -873);
  w::Forward53(block.data());
  EXPECT_EQ(block[0], -873);
  EXPECT_TRUE(std::all_of(block.begin() + 1, block.end(), [](std::int32_t c) { return c == 0; }));
  w::Inverse53(block.data(), tfad::Level::L1);
  EXPECT_TRUE(std::all_of(block.begin(), block.end(), [](std::int32_t v) { return v == -873; }));
}

TEST(Lifting53, InverseAtALevelIsTheFullInverseWithTheFinerCoefficientsZero)
{
  // Inverse53 below L16 interpolates without reading the finer coefficients; it must give what
  // the full inverse gives with them set to zero, bit for bit, also where sums wrap.
  for (std::uint32_t seed = 0; seed < 8; ++seed)
  {
    const auto coefficients = RandomBlock(seed, seed < 6 ? -40000 : -2147483647, seed < 6 ? 40000 : 2147483647);
    for (const tfad::Level level : { tfad::Level::L1, tfad::Level::L2, tfad::Level::L4, tfad::Level::L8 })
    {
      const std::size_t side = tfad::Side(level);
      auto              zeroed = coefficients;
      for (std::size_t n = 0; n < zeroed.size(); ++n)
      {
        if (n % 16 >= side || n / 16 % 16 >= side || n / 256 >= side)
        {
          zeroed[n] = 0;
        }
      }
      w::Inverse53(zeroed.data(), tfad::Level::L16);
      auto block = coefficients;
      w::Inverse53(block.data(), level);
      ASSERT_EQ(block, zeroed) << "seed " << seed << " at " << tfad::LevelName(level);
    }
  }
}

TEST(Lifting53, ZeroDetailExpansionOfARampIsTheRampInside)
{
  // A linear ramp: inside the block every detail coefficient is zero, so dropping them
  // interpolates exactly; only the border (where the symmetric extension folds) differs.
  const auto ramp = [](std::size_t x, std::size_t y, std::size_t z) { return int(8 * x + 16 * y) - int(8 * z) + 500; };
  std::vector<std::int32_t> original(tfad::kBlockVoxels);
  for (std::size_t z = 0; z < 16; ++z)
    for (std::size_t y = 0; y < 16; ++y)
      for (std::size_t x = 0; x < 16; ++x)
        original[At(x, y, z)] = ramp(x, y, z);
  auto coefficients = original;
  w::Forward53(coefficients.data());
  // Exact region per level: the last 2 * (16 / level) - 1 voxels along each axis see the fold.
  for (const auto & [level, inside] : { std::pair<tfad::Level, std::size_t>{ tfad::Level::L8, 13 }, { tfad::Level::L4, 9 }, { tfad::Level::L2, 1 } })
  {
    auto block = coefficients;
    w::Inverse53(block.data(), level);
    for (std::size_t z = 0; z < inside; ++z)
      for (std::size_t y = 0; y < inside; ++y)
        for (std::size_t x = 0; x < inside; ++x)
          ASSERT_EQ(block[At(x, y, z)], ramp(x, y, z)) << tfad::LevelName(level) << " at " << x << "," << y << "," << z;
    EXPECT_NE(block, original) << tfad::LevelName(level);
  }
}

TEST(Lifting53, PartScansPartitionTheBlockByLevel)
{
  std::set<std::uint16_t> seen;
  std::size_t             total = 0;
  for (std::size_t part = 0; part < tfad::kReadLevelCount; ++part)
  {
    const auto & scan = w::PartScan(part);
    const std::size_t level = tfad::Side(tfad::LevelOfPart(part));
    EXPECT_EQ(scan.size(), level * level * level - (part ? level * level * level / 8 : 0));
    for (std::uint16_t position : scan)
    {
      EXPECT_LT(position % 16, level);
      EXPECT_LT((position / 16) % 16, level);
      EXPECT_LT(position / 256, level);
      seen.insert(position);
    }
    total += scan.size();
    EXPECT_EQ(tfad::PartIndex(tfad::LevelOfPart(part)), part);
  }
  EXPECT_EQ(total, tfad::kBlockVoxels);
  EXPECT_EQ(seen.size(), tfad::kBlockVoxels);
  EXPECT_THROW(tfad::LevelOfSide(3), std::invalid_argument);
  EXPECT_THROW(w::Inverse53(std::vector<std::int32_t>(tfad::kBlockVoxels).data(), tfad::Level::Discarded),
               std::invalid_argument);
}
