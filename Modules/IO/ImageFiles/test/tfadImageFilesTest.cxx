#include "tfadImageFiles.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

TEST(RgbaImage, ExrRoundTripsFloatsExactly)
{
  const auto folder = std::filesystem::path(TFAD_TEST_OUTPUT_DIR) / "RgbaImage";
  std::filesystem::create_directories(folder);
  tfad::RgbaImage image;
  image.width = 5;
  image.height = 3;
  for (std::size_t n = 0; n < 15 * 4; ++n)
  {
    image.pixels.push_back(float(n) / 7.0f);
  }
  const auto path = (folder / "image.exr").string();
  tfad::WriteExr(image, path);
  const tfad::RgbaImage read = tfad::ReadExr(path);
  EXPECT_EQ(read.width, 5u);
  EXPECT_EQ(read.height, 3u);
  EXPECT_EQ(read.pixels, image.pixels);
  EXPECT_THROW(tfad::ReadExr((folder / "missing.exr").string()), std::runtime_error);
}

TEST(RgbaImage, PngIsSrgbEncodedOverTheBackground)
{
  EXPECT_NEAR(tfad::SrgbEncode(0.0031308), 0.04045, 1e-5);
  EXPECT_NEAR(tfad::SrgbEncode(0.5), 0.735357, 1e-5);
  EXPECT_NEAR(tfad::SrgbEncode(2.0), 1.0, 1e-12);
  const auto folder = std::filesystem::path(TFAD_TEST_OUTPUT_DIR) / "RgbaImage";
  std::filesystem::create_directories(folder);
  tfad::RgbaImage image(2, 1);
  image.pixels = { 0, 0, 0, 0, 0.5f, 0, 0, 0.5f };
  const auto      path = folder / "image.png";
  tfad::WritePng(image, { 1, 1, 1 }, path.string());
  std::ifstream in(path, std::ios::binary);
  char          signature[8];
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
}
