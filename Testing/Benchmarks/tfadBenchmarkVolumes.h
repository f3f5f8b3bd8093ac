#ifndef tfadBenchmarkVolumes_h
#define tfadBenchmarkVolumes_h

#include "tfadDicomSeriesReader.h"
#include "tfadPhantomSeriesWriter.h"
#include "tfadSidecarWriter.h"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace tfad::benchmarks
{
/** A volume the codec measurements run on: the real CT of ../shared/data and the phantoms at their paper sizes. */
struct BenchmarkVolume
{
  std::string               name;
  ImageGeometry             geometry;
  std::vector<std::int16_t> voxels;
  double                    TwelveBitBytes() const { return tfad::TwelveBitBytes(voxels.size()); }
  std::size_t               SliceVoxels() const { return geometry.size[0] * geometry.size[1]; }
};

inline std::vector<std::string>
BenchmarkVolumeNames()
{
  return { "philips-s2010", "philips-tilt-s3010", "abdomen", "chest", "heart" };
}

/** The names a `--volumes=a,b,...` argument lists (removed from argv, so Google Benchmark does not
 *  see it), else every name of BenchmarkVolumeNames(). */
inline std::vector<std::string>
VolumeNamesFromArguments(int & argc, char ** argv)
{
  const std::string        flag = "--volumes=";
  std::vector<std::string> names;
  int                      kept = 1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument.rfind(flag, 0) != 0)
    {
      argv[kept++] = argv[i];
      continue;
    }
    std::stringstream list(argument.substr(flag.size()));
    for (std::string name; std::getline(list, name, ',');)
    {
      names.push_back(name);
    }
  }
  argc = kept;
  return names.empty() ? BenchmarkVolumeNames() : names;
}

/** Loads the named volumes (BenchmarkVolumeNames()); a real series whose folder is absent is left out with a note. */
inline std::vector<BenchmarkVolume>
LoadBenchmarkVolumes(const std::vector<std::string> & names, const std::string & sharedDataDirectory)
{
  std::vector<BenchmarkVolume> volumes;
  for (const std::string & name : names)
  {
    if (name.rfind("philips-", 0) == 0)
    {
      const std::string folder = sharedDataDirectory + "/dcm_qa_ct/" + name;
      if (!std::filesystem::exists(folder))
      {
        std::cerr << "note: " << folder << " is absent; left out\n";
        continue;
      }
      const DicomSeries series = ReadDicomSeries(folder, {});
      BenchmarkVolume   v{ name, GeometryOf(*series.image), {} };
      v.voxels.assign(series.image->GetBufferPointer(), series.image->GetBufferPointer() + v.geometry.VoxelCount());
      volumes.push_back(std::move(v));
      continue;
    }
    const Phantom     phantom = Phantom::Create(name, 1); // the scan refers to it
    const PhantomScan scan(phantom, PhantomSeriesOptions{});
    BenchmarkVolume   v{ name, scan.VolumeGeometry(), scan.RenderVolume() };
    const auto &      size = v.geometry.size;
    v.name += "-" + std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" + std::to_string(size[2]);
    volumes.push_back(std::move(v));
  }
  return volumes;
}
} // namespace tfad::benchmarks

#endif
