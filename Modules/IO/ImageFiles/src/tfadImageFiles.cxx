#include "tfadImageFiles.h"

#include "tfadAtomicFile.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <OpenEXRConfig.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <stdexcept>

namespace tfad
{
void
WriteExr(const RgbaImage & image, AtomicFile & file)
{
  const std::string & path = file.FinalPath();
  try
  {
    Imf::Header header(int(image.width), int(image.height));
    for (const char * channel : { "R", "G", "B", "A" })
    {
      header.channels().insert(channel, Imf::Channel(Imf::FLOAT));
    }
    Imf::OutputFile  out(file.TemporaryPath().c_str(), header);
    Imf::FrameBuffer frame;
    const char *     names[] = { "R", "G", "B", "A" };
    for (std::size_t c = 0; c < 4; ++c)
    {
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, (char *)(image.pixels.data() + c), 4 * sizeof(float),
                                        4 * sizeof(float) * image.width));
    }
    out.setFrameBuffer(frame);
    out.writePixels(int(image.height));
  }
  catch (const std::exception & e)
  {
    throw std::runtime_error(path + ": cannot write OpenEXR (" + e.what() + ")");
  }
}

void
WriteExr(const RgbaImage & image, const std::string & path)
{
  AtomicFile file(path);
  WriteExr(image, file);
  file.Commit();
}

RgbaImage
ReadExr(const std::string & path)
{
  try
  {
    Imf::InputFile   in(path.c_str());
    const auto       window = in.header().dataWindow();
    RgbaImage        image;
    image.width = std::size_t(window.max.x - window.min.x + 1);
    image.height = std::size_t(window.max.y - window.min.y + 1);
    image.pixels.assign(image.width * image.height * 4, 0.0f);
    Imf::FrameBuffer frame;
    const char *     names[] = { "R", "G", "B", "A" };
    char *           base = (char *)(image.pixels.data()) -
                  (std::ptrdiff_t(window.min.x) + std::ptrdiff_t(window.min.y) * std::ptrdiff_t(image.width)) * 4 *
                    std::ptrdiff_t(sizeof(float));
    for (std::size_t c = 0; c < 4; ++c)
    {
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), 4 * sizeof(float),
                                        4 * sizeof(float) * image.width, 1, 1, c == 3 ? 1.0 : 0.0));
    }
    in.setFrameBuffer(frame);
    in.readPixels(window.min.y, window.max.y);
    return image;
  }
  catch (const std::exception & e)
  {
    throw std::runtime_error(path + ": cannot read OpenEXR (" + e.what() + ")");
  }
}

void
WritePngRgb8(const std::vector<unsigned char> & rgb, std::size_t width, std::size_t height, AtomicFile & file)
{
  const std::string & path = file.FinalPath();
  FILE *              out = std::fopen(file.TemporaryPath().c_str(), "wb");
  if (out == nullptr)
  {
    throw std::runtime_error(path + ": cannot create the PNG file (" + std::strerror(errno) + ")");
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop   info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png)))
  {
    png_destroy_write_struct(&png, &info);
    std::fclose(out);
    throw std::runtime_error(path + ": cannot write PNG");
  }
  png_init_io(png, out);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (std::size_t j = 0; j < height; ++j)
  {
    png_write_row(png, rgb.data() + 3 * width * j);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(out) != 0)
  {
    throw std::runtime_error(path + ": cannot write PNG (" + std::strerror(errno) + ")");
  }
}

void
WritePngRgb8(const std::vector<unsigned char> & rgb, std::size_t width, std::size_t height, const std::string & path)
{
  AtomicFile file(path);
  WritePngRgb8(rgb, width, height, file);
  file.Commit();
}

void
WritePng(const RgbaImage & image, const std::array<double, 3> & background, AtomicFile & file)
{
  std::vector<unsigned char> rgb(image.width * image.height * 3);
  for (std::size_t n = 0; n < image.width * image.height; ++n)
  {
    const auto srgb = CompositeToSrgb8(image.pixels.data() + 4 * n, background);
    std::copy(srgb.begin(), srgb.end(), rgb.begin() + std::ptrdiff_t(3 * n));
  }
  WritePngRgb8(rgb, image.width, image.height, file);
}

void
WritePng(const RgbaImage & image, const std::array<double, 3> & background, const std::string & path)
{
  AtomicFile file(path);
  WritePng(image, background, file);
  file.Commit();
}

std::string
ImageLibraryVersions()
{
  return std::string("OpenEXR " OPENEXR_VERSION_STRING ", libpng ") + png_get_libpng_ver(nullptr) + ", zlib " +
         zlibVersion();
}

} // namespace tfad
