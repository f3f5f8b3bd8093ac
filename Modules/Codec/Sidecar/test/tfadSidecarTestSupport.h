#ifndef tfadSidecarTestSupport_h
#define tfadSidecarTestSupport_h

#include "tfadSidecarWriter.h"

#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace tfad::test
{
inline VolumeDescription
Describe(std::size_t x, std::size_t y, std::size_t z)
{
  VolumeDescription d;
  d.geometry.size = { x, y, z };
  d.geometry.spacing = { 0.7, 0.8, 1.25 };
  d.geometry.origin = { -10, 20.5, 300 };
  d.seriesInstanceUID = "1.2.826.0.1.3680043.9.7147.1";
  return d;
}

/** A smooth field with noise: CT-like statistics in a few lines. */
inline std::vector<std::int16_t>
SmoothWithNoise(const std::array<std::size_t, 3> & size, std::uint32_t seed)
{
  std::mt19937                     random(seed);
  std::normal_distribution<double> noise(0, 12);
  std::vector<std::int16_t>        v(size[0] * size[1] * size[2]);
  std::size_t                      n = 0;
  for (std::size_t z = 0; z < size[2]; ++z)
    for (std::size_t y = 0; y < size[1]; ++y)
      for (std::size_t x = 0; x < size[0]; ++x)
      {
        const double r = std::hypot(double(x) - 0.5 * double(size[0]), double(y) - 0.5 * double(size[1]));
        const double base = r < 0.35 * double(size[0]) ? 1064 + 200 * std::sin(0.3 * double(z)) : 24;
        v[n++] = static_cast<std::int16_t>(base + noise(random));
      }
  return v;
}

} // namespace tfad::test

#endif
