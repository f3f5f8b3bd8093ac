#ifndef tfadRgbaImage_h
#define tfadRgbaImage_h

#include <cstddef>
#include <vector>

namespace tfad
{
/** \brief A rendered image: premultiplied linear RGBA floats, rows from the top. */
struct RgbaImage
{
  std::size_t        width = 0;
  std::size_t        height = 0;
  std::vector<float> pixels; ///< width * height * 4

  RgbaImage() = default;
  RgbaImage(std::size_t w, std::size_t h)
    : width(w)
    , height(h)
    , pixels(w * h * 4, 0.0f)
  {}

  const float * Pixel(std::size_t i, std::size_t j) const { return pixels.data() + 4 * (j * width + i); }
};

} // namespace tfad

#endif
