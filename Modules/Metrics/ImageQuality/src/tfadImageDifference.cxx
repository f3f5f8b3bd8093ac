#include "tfadImageDifference.h"

#include "tfadCieLuv.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tfad
{
ImageDifference
CompareImages(const float * a, const float * b, std::size_t pixels, const std::array<double, 3> & background)
{
  ImageDifference result;
  result.deltaE.resize(pixels);
  double squaredDeltaE = 0, squaredRgb = 0;
  std::size_t above6 = 0;
  for (std::size_t n = 0; n < pixels; ++n)
  {
    const float * pa = a + 4 * n;
    const float * pb = b + 4 * n;
    double        ca[3], cb[3];
    for (int c = 0; c < 3; ++c)
    {
      ca[c] = pa[c] + (1.0 - pa[3]) * background[c];
      cb[c] = pb[c] + (1.0 - pb[3]) * background[c];
      squaredRgb += (ca[c] - cb[c]) * (ca[c] - cb[c]);
    }
    const double e = DeltaE(LinearRgbToLuv(ca[0], ca[1], ca[2]), LinearRgbToLuv(cb[0], cb[1], cb[2]));
    result.deltaE[n] = static_cast<float>(e);
    squaredDeltaE += e * e;
    above6 += e > 6 ? 1 : 0;
    result.maxDeltaE = std::max(result.maxDeltaE, e);
  }
  if (pixels > 0)
  {
    result.rmsDeltaE = std::sqrt(squaredDeltaE / double(pixels));
    result.fractionAbove6 = double(above6) / double(pixels);
    const double mse = squaredRgb / double(3 * pixels);
    result.psnr = mse > 0 ? 10 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  }
  return result;
}

VolumeDifference
CompareVolumes(const short * a, const short * b, std::size_t voxels)
{
  double squared = 0;
  for (std::size_t n = 0; n < voxels; ++n)
  {
    const double d = double(a[n]) - double(b[n]);
    squared += d * d;
  }
  VolumeDifference result;
  result.rmse = voxels ? std::sqrt(squared / double(voxels)) : 0;
  result.psnr = result.rmse > 0 ? 20 * std::log10(4095.0 / result.rmse) : std::numeric_limits<double>::infinity();
  return result;
}

std::vector<unsigned char>
DeltaEMapRgb8(const std::vector<float> & deltaE)
{
  const auto byte = [](double v) { return static_cast<unsigned char>(std::lround(255 * std::clamp(v, 0.0, 1.0))); };
  std::vector<unsigned char> rgb(3 * deltaE.size());
  for (std::size_t n = 0; n < deltaE.size(); ++n)
  {
    const double    e = deltaE[n];
    unsigned char * c = rgb.data() + 3 * n;
    if (e <= 6)
    {
      c[2] = byte(e / 6 * 0.8);
      continue;
    }
    const double t = std::min(1.0, (e - 6) / 24); // 6 -> green, 18 -> yellow, 30 -> red
    c[0] = t < 0.5 ? byte(2 * t) : 255;
    c[1] = t < 0.5 ? 255 : byte(2 - 2 * t);
  }
  return rgb;
}

} // namespace tfad
