#include "tfadDisplayColor.h"
#include "tfadRgbaToSrgbImageFilter.h"

#include <gtest/gtest.h>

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
    const auto expected = tfad::CompositeToSrgb8(pixels[n], { 0.1, 0.5, 1.0 });
    EXPECT_EQ(out[n].GetRed(), expected[0]) << n;
    EXPECT_EQ(out[n].GetGreen(), expected[1]) << n;
    EXPECT_EQ(out[n].GetBlue(), expected[2]) << n;
  }
  // Transparent shows the background; opaque white is 255; sRGB of linear 0.2 is 124.
  EXPECT_EQ(out[0].GetBlue(), 255);
  EXPECT_EQ(out[0].GetRed(), 89);
  EXPECT_EQ(out[1].GetGreen(), 255);
  EXPECT_EQ(out[3].GetRed(), 124);
}
