#include "tfadCieLuv.h"
#include "tfadImageDifference.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(CieLuv, ReferenceColours)
{
  const tfad::Luv red = tfad::LinearRgbToLuv(1, 0, 0);
  EXPECT_NEAR(red.L, 53.24, 0.05);
  EXPECT_NEAR(red.u, 175.0, 0.05);
  EXPECT_NEAR(red.v, 37.76, 0.05);
  const tfad::Luv white = tfad::LinearRgbToLuv(1, 1, 1);
  EXPECT_NEAR(white.L, 100, 1e-9);
  EXPECT_NEAR(white.u, 0, 1e-9);
  EXPECT_NEAR(white.v, 0, 1e-9);
}

TEST(CieLuv, BlackAndVeryDarkColoursAreFiniteAndContinuous)
{
  const tfad::Luv black = tfad::LinearRgbToLuv(0, 0, 0);
  EXPECT_EQ(black.L, 0);
  EXPECT_EQ(black.u, 0);
  EXPECT_EQ(black.v, 0);
  for (double y : { 1e-6, 1e-9, 1e-12 })
  {
    const tfad::Luv dark = tfad::LinearRgbToLuv(y, 0, y);
    EXPECT_TRUE(std::isfinite(dark.L) && std::isfinite(dark.u) && std::isfinite(dark.v));
    EXPECT_LT(tfad::DeltaE(dark, black), 0.02);
  }
  // The linear segment meets the cube root at (6/29)^3.
  const double    edge = std::pow(6.0 / 29.0, 3);
  const tfad::Luv below = tfad::LinearRgbToLuv(edge * 0.999999, edge * 0.999999, edge * 0.999999);
  const tfad::Luv above = tfad::LinearRgbToLuv(edge * 1.000001, edge * 1.000001, edge * 1.000001);
  EXPECT_NEAR(below.L, above.L, 1e-3);
  EXPECT_NEAR(below.L, 8.0, 1e-3);
}

TEST(ImageDifference, IdenticalImagesDifferByNothing)
{
  const std::vector<float> image{ 0.2f, 0.1f, 0.0f, 0.5f, 0, 0, 0, 0, 1, 1, 1, 1 };
  const auto               d = tfad::CompareImages(image.data(), image.data(), 3);
  EXPECT_EQ(d.rmsDeltaE, 0);
  EXPECT_EQ(d.maxDeltaE, 0);
  EXPECT_EQ(d.fractionAbove6, 0);
  EXPECT_TRUE(std::isinf(d.psnr));
}

TEST(ImageDifference, SummariesOfKnownDifferences)
{
  // Pixel 0 black vs white: ΔE 100; pixel 1 equal; pixel 2 black vs white over a white background.
  const std::vector<float> a{ 0, 0, 0, 1, 0.5f, 0.5f, 0.5f, 1, 0, 0, 0, 0 };
  const std::vector<float> b{ 1, 1, 1, 1, 0.5f, 0.5f, 0.5f, 1, 1, 1, 1, 1 };
  const auto               onBlack = tfad::CompareImages(a.data(), b.data(), 3);
  EXPECT_NEAR(onBlack.deltaE[0], 100, 1e-4);
  EXPECT_EQ(onBlack.deltaE[1], 0);
  EXPECT_NEAR(onBlack.rmsDeltaE, std::sqrt(2.0 * 100 * 100 / 3), 1e-3);
  EXPECT_NEAR(onBlack.fractionAbove6, 2.0 / 3.0, 1e-12);
  const auto onWhite = tfad::CompareImages(a.data(), b.data(), 3, { 1, 1, 1 });
  EXPECT_NEAR(onWhite.deltaE[2], 0, 1e-6); // transparent over white is white
}

TEST(VolumeDifference, RmseAndPsnrAgainstTwelveBitPeak)
{
  const std::vector<short> a{ 0, 10, 20, 30 }, b{ 0, 10, 20, 34 };
  const auto               d = tfad::CompareVolumes(a.data(), b.data(), 4);
  EXPECT_DOUBLE_EQ(d.rmse, 2.0);
  EXPECT_NEAR(d.psnr, 20 * std::log10(4095.0 / 2.0), 1e-12);
  EXPECT_TRUE(std::isinf(tfad::CompareVolumes(a.data(), a.data(), 4).psnr));
}

TEST(DeltaEMap, ThePaperColours)
{
  const std::vector<unsigned char> rgb = tfad::DeltaEMapRgb8({ 0.0f, 6.0f, 18.0f, 30.0f, 100.0f });
  const std::vector<unsigned char> expected{ 0, 0, 0, 0, 0, 204, 255, 255, 0, 255, 0, 0, 255, 0, 0 };
  EXPECT_EQ(rgb, expected);
}
