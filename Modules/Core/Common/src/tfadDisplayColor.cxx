#include "tfadDisplayColor.h"

#include <algorithm>
#include <cmath>

namespace tfad
{
double
SrgbEncode(double linear)
{
  const double v = std::clamp(linear, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double
SrgbDecode(double encoded)
{
  const double v = std::clamp(encoded, 0.0, 1.0);
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

std::array<std::uint8_t, 3>
CompositeToSrgb8(const float * rgba, const std::array<double, 3> & background)
{
  std::array<std::uint8_t, 3> out{};
  for (std::size_t c = 0; c < 3; ++c)
  {
    const double linear = rgba[c] + (1.0 - rgba[3]) * background[c];
    out[c] = static_cast<std::uint8_t>(std::lround(255.0 * SrgbEncode(linear)));
  }
  return out;
}

} // namespace tfad
