#ifndef tfadPacketTesting_h
#define tfadPacketTesting_h
// What the ray-packet tests compare: the packet widths this CPU runs and two images.
#include "tfadRayCaster.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tfad::testing
{
/** 8, and 16 where the CPU has AVX-512 (RenderSettings::packetLanes). */
inline std::vector<unsigned>
PacketWidths()
{
  std::vector<unsigned> widths{ 8 };
  if (RayCaster::PacketLanes(16) == 16)
  {
    widths.push_back(16);
  }
  return widths;
}

/** The largest difference of two RGBA images, channel by channel. */
inline float
LargestDifference(const std::vector<float> & a, const std::vector<float> & b)
{
  float largest = a.size() == b.size() ? 0.0f : INFINITY;
  for (std::size_t n = 0; n < std::min(a.size(), b.size()); ++n)
  {
    largest = std::max(largest, std::abs(a[n] - b[n]));
  }
  return largest;
}

/** The largest opacity of an RGBA image. */
inline float
LargestAlpha(const std::vector<float> & rgba)
{
  float largest = 0;
  for (std::size_t n = 3; n < rgba.size(); n += 4)
  {
    largest = std::max(largest, rgba[n]);
  }
  return largest;
}
} // namespace tfad::testing

#endif
