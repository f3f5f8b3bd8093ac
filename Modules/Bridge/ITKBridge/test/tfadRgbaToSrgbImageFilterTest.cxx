#include "tfadRgbaToSrgbImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
/** The expected 8-bit value, from IEC 61966-2-1 directly (not TFAD's SrgbEncode): premultiplied
 *  linear colour over the background, then the sRGB curve, rounded. */
int
ExpectedSrgb8(double premultiplied, double alpha, double background)
{
  const double linear = std::clamp(premultiplied + (1 - alpha) * background, 0.0, 1.0);
  const double encoded = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return int(std::lround(255 * encoded));
}
} // namespace

TEST(RgbaToSrgbImageFilter, CompositesOverTheBackgroundAndEncodesAsTheRendersPng)
{
  using Input = tfad::RgbaToSrgbImageFilter::InputImageType;
  auto image = Input::New();
  image->SetRegions(Input::RegionType(Input::SizeType{ { 3, 2 } }));
  image->Allocate();
  const float pixels[6][4] = { { 0, 0, 0, 0 },       { 1, 1, 1, 1 },  { 0.5f, 0.25f, 0, 0.5f },
                               { 0.2f, 0.2f, 0.2f, 1 }, { 0, 0, 0, 1 }, { 0.01f, 0.02f, 0.03f, 0.05f } };
  for (std::size_t n = 0; n < 6; ++n)
  {
    image->GetBufferPointer()[n].Set(pixels[n][0], pixels[n][1], pixels[n][2], pixels[n][3]);
  }
  auto filter = tfad::RgbaToSrgbImageFilter::New();
  filter->SetInput(image);
  tfad::RgbaToSrgbImageFilter::BackgroundType background;
  background[0] = 0.1;
  background[1] = 0.5;
  background[2] = 1.0;
  filter->SetBackground(background);
  filter->Update();
  const auto * out = filter->GetOutput()->GetBufferPointer();
  for (std::size_t n = 0; n < 6; ++n)
  {
    EXPECT_EQ(int(out[n].GetRed()), ExpectedSrgb8(pixels[n][0], pixels[n][3], 0.1)) << n;
    EXPECT_EQ(int(out[n].GetGreen()), ExpectedSrgb8(pixels[n][1], pixels[n][3], 0.5)) << n;
    EXPECT_EQ(int(out[n].GetBlue()), ExpectedSrgb8(pixels[n][2], pixels[n][3], 1.0)) << n;
  }
  // Transparent shows the background; opaque white is 255; sRGB of linear 0.2 is 124.
  EXPECT_EQ(out[0].GetBlue(), 255);
  EXPECT_EQ(out[0].GetRed(), 89);
  EXPECT_EQ(out[1].GetGreen(), 255);
  EXPECT_EQ(out[3].GetRed(), 124);
}
