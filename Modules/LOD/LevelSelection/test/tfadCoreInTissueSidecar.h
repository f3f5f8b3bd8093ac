#ifndef tfadCoreInTissueSidecar_h
#define tfadCoreInTissueSidecar_h

#include "tfadTestFolder.h"
#include "tfadSidecarWriter.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace tfad::test
{
/** \brief A small lossless sidecar (stored = HU + 1024): a dense core (400 HU rising with z) in
 *  noisy soft tissue, with air around, centred at (24, 24); written to `folder`/`name` under
 *  the test output folder, its path returned. */
inline std::string
CoreInTissueSidecar(const std::string & folder, const std::string & name, std::array<std::size_t, 3> size = { 48, 48, 32 })
{
  // The running test's own folder: ctest runs tests in parallel processes, and two writing
  // one path would collide (a new output is never replaced by another writer's).
  const auto directory = FreshTestFolder(folder);
  std::vector<std::int16_t> voxels;
  for (std::size_t z = 0; z < size[2]; ++z)
    for (std::size_t y = 0; y < size[1]; ++y)
      for (std::size_t x = 0; x < size[0]; ++x)
      {
        const double r = std::hypot(double(x) - 24, double(y) - 24);
        const double hu = r < 8 ? 400 + 3 * double(z) : r < 20 ? 40 + double((x * 7 + y * 3 + z) % 11) : -1000;
        voxels.push_back(static_cast<std::int16_t>(hu + 1024));
      }
  VolumeDescription volume;
  volume.geometry.size = size;
  const auto path = (directory / name).string();
  CompressVolume(voxels.data(), volume, {}, path);
  return path;
}
} // namespace tfad::test

#endif
