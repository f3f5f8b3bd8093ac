// libFuzzer target: any bytes as a volume (three size bytes, then int16 voxels). Compression
// followed by decoding must give every voxel back; otherwise abort.
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  if (size < 3)
  {
    return 0;
  }
  tfad::VolumeDescription volume;
  volume.geometry.size = { std::size_t(data[0] % 40) + 1, std::size_t(data[1] % 40) + 1, std::size_t(data[2] % 20) + 1 };
  const std::size_t         count = volume.geometry.VoxelCount();
  std::vector<std::int16_t> voxels(count, 0);
  std::memcpy(voxels.data(), data + 3, std::min((size - 3) / 2, count) * 2);

  char path[] = "/tmp/tfad-fuzz-XXXXXX.tfad";
  const int fd = ::mkstemps(path, 5);
  if (fd < 0)
  {
    return 0;
  }
  ::close(fd);
  tfad::CompressVolume(voxels.data(), volume, {}, path);
  const tfad::SidecarReader reader(path);
  std::vector<std::int16_t> decoded(count);
  reader.DecodeVolume(tfad::Level::L16, decoded.data());
  std::remove(path);
  if (decoded != voxels)
  {
    std::abort();
  }
  return 0;
}
