// libFuzzer target: any bytes as the one file of a DICOM folder (written to a fresh folder,
// as the reader takes paths). Reading the series must succeed or throw std::runtime_error
// naming the problem; a crash, a sanitizer report or another exception is a bug. Seed it
// with phantom slices (docs/Fuzzing.md) so mutations start from valid files.
#include "tfadDicomVolumeReader.h"
#include "tfadParallel.h"

#include <unistd.h>

#include <cstdlib>
#include <cstdint>
#include <vector>
#include <filesystem>
#include <fstream>
#include <stdexcept>

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  tfad::SetThreadCount(1); // a thread pool under ASan costs more than the small inputs' work
  // Below libFuzzer's 2 GB: a header announcing 65535 x 65535 pixels is refused, not allocated.
  ::setenv("TFAD_MEMORY_LIMIT", "256M", 1);
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  static const std::filesystem::path folder = [] {
    const auto path = std::filesystem::temp_directory_path() / ("tfad-fuzz-dicom-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  std::ofstream(folder / "IM00001.dcm", std::ios::binary).write(reinterpret_cast<const char *>(data), std::streamsize(size));
  try
  {
    tfad::DicomReadOptions    options;
    std::vector<std::int16_t> voxels;
    options.minimumSlices = 1;
    tfad::ReadDicomVolume(folder.string(), options, [&](const tfad::ImageGeometry & geometry) {
      voxels.resize(geometry.VoxelCount());
      return voxels.data();
    });
  }
  catch (const std::runtime_error &)
  {
  }
  return 0;
}
