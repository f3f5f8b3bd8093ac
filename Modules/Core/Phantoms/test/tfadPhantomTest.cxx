#include "tfadPhantom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace
{
/** An axial slice at height z through the physical origin, 1 mm pixels. */
tfad::SliceGrid
AxialGrid(double z, std::size_t size = 361)
{
  tfad::SliceGrid grid;
  const double    half = 0.5 * double(size - 1);
  grid.origin = { -half, -half, z };
  grid.columns = grid.rows = size;
  return grid;
}

float
ValueAt(const std::vector<float> & slice, const tfad::SliceGrid & grid, double x, double y)
{
  const auto i = static_cast<std::size_t>(std::lround(x - grid.origin[0]));
  const auto j = static_cast<std::size_t>(std::lround(y - grid.origin[1]));
  return slice[j * grid.columns + i];
}
} // namespace

TEST(Phantom, UnknownNameIsRefusedWithTheKnownNames)
{
  try
  {
    tfad::Phantom::Create("pelvis", 1);
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument & e)
  {
    EXPECT_STREQ(e.what(), "unknown phantom 'pelvis' (known: abdomen, chest, heart)");
  }
}

TEST(Phantom, AbdomenHasItsTissuesWhereTheyBelong)
{
  const tfad::Phantom   abdomen = tfad::Phantom::Create("abdomen", 7);
  const tfad::SliceGrid grid = AxialGrid(100);
  std::vector<float>    slice(grid.columns * grid.rows);
  abdomen.SampleSlice(grid, 1.0, slice.data());
  EXPECT_FLOAT_EQ(ValueAt(slice, grid, 0, -170), -1000);  // air in front of the body
  EXPECT_FLOAT_EQ(ValueAt(slice, grid, 0, -113), -100);   // subcutaneous fat
  EXPECT_FLOAT_EQ(ValueAt(slice, grid, 15, 22), 330);     // aortic lumen with contrast
  EXPECT_FLOAT_EQ(ValueAt(slice, grid, -60, -10), 105);   // liver
  EXPECT_FLOAT_EQ(ValueAt(slice, grid, 0, 55), 230);      // trabecular bone of a vertebra
  // The aortic wall is a partial-volume ramp, not a step.
  const float edge = ValueAt(slice, grid, 27, 22);
  EXPECT_GT(edge, -80);
  EXPECT_LT(edge, 330);
}

TEST(Phantom, ChestAndHeartShowTheirKeyStructures)
{
  const tfad::SliceGrid grid = AxialGrid(20);
  std::vector<float>    slice(grid.columns * grid.rows);
  tfad::Phantom::Create("chest", 7).SampleSlice(grid, 1.0, slice.data());
  EXPECT_FLOAT_EQ(ValueAt(slice, grid, -100, 30), -860); // lung parenchyma
  EXPECT_FLOAT_EQ(ValueAt(slice, grid, 25, 45), 250);    // descending aorta

  tfad::Phantom::Create("heart", 7).SampleSlice(AxialGrid(-9), 1.0, slice.data());
  EXPECT_FLOAT_EQ(ValueAt(slice, grid, 14, 6), 420); // contrast in the left ventricle
}

TEST(Phantom, SameSeedSameImageOtherSeedOtherBowel)
{
  const tfad::SliceGrid grid = AxialGrid(-60);
  std::vector<float>    a(grid.columns * grid.rows), b(a.size()), c(a.size());
  tfad::Phantom::Create("abdomen", 1).SampleSlice(grid, 1.0, a.data());
  tfad::Phantom::Create("abdomen", 1).SampleSlice(grid, 1.0, b.data());
  tfad::Phantom::Create("abdomen", 2).SampleSlice(grid, 1.0, c.data());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Phantom, NoiseHasTheRequestedSigmaAndIsCorrelatedInPlane)
{
  const std::size_t  n = 256;
  std::vector<float> noise(n * n, 0.0f);
  tfad::Phantom::AddCorrelatedNoise(noise.data(), n, n, 15.0, 3, 9);
  const double mean = std::accumulate(noise.begin(), noise.end(), 0.0) / double(noise.size());
  double       variance = 0, lagOne = 0;
  for (std::size_t j = 0; j < n; ++j)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      const double v = noise[j * n + i] - mean;
      variance += v * v;
      if (i + 1 < n)
      {
        lagOne += v * (noise[j * n + i + 1] - mean);
      }
    }
  }
  variance /= double(noise.size());
  lagOne /= double(n * (n - 1));
  EXPECT_NEAR(std::sqrt(variance), 15.0, 0.6);
  EXPECT_NEAR(lagOne / variance, 2.0 / 3.0, 0.05); // [1 2 1] smoothing: correlation 4/6 at lag one
  std::vector<float> again(n * n, 0.0f);
  tfad::Phantom::AddCorrelatedNoise(again.data(), n, n, 15.0, 3, 9);
  EXPECT_EQ(noise, again);
}
