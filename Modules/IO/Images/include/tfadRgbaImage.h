#ifndef tfadRgbaImage_h
#define tfadRgbaImage_h

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace tfad
{
/** \brief A rendered image: premultiplied linear RGBA floats, rows from the top. */
struct RgbaImage
{
  std::size_t        width = 0;
  std::size_t        height = 0;
  std::vector<float> pixels; ///< width * height * 4

  const float * Pixel(std::size_t i, std::size_t j) const { return pixels.data() + 4 * (j * width + i); }
};

/** Writes float RGBA OpenEXR (linear, premultiplied), atomically; throws std::runtime_error naming the file. */
void WriteExr(const RgbaImage & image, const std::string & path);
/** Reads the R, G, B, A channels of an OpenEXR file (A = 1 if absent). */
RgbaImage ReadExr(const std::string & path);

/** Writes an 8-bit sRGB PNG of the image composited over `background` (linear RGB), atomically. */
void WritePng(const RgbaImage & image, const std::array<double, 3> & background, const std::string & path);
/** Writes 8-bit RGB pixels (already encoded for display) as a PNG, atomically. */
void WritePngRgb8(const std::vector<unsigned char> & rgb, std::size_t width, std::size_t height, const std::string & path);

/** The sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0, 1]. */
double SrgbEncode(double linear);

} // namespace tfad

#endif
