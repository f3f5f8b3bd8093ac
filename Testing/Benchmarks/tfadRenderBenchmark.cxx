// Rendering benchmark: per-frame time of 512x512 images of the abdomen phantom (512x512x384)
// and of ../shared/data/dcm_qa_ct/philips-s2010 with one and all threads, shading off and on.
// Each iteration turns the camera by one degree (small camera steps). Medians of 5 runs.
#include "tfadDicomSeriesReader.h"
#include "tfadItkImageAdapters.h"
#include "tfadPhantomSeriesWriter.h"
#include "tfadThreadCountScope.h"
#include "tfadVolumeRenderer.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>
#include <thread>

namespace
{
struct RenderVolume
{
  std::string               name;
  tfad::ImageGeometry       geometry;
  tfad::StoredValueEncoding encoding;
  std::vector<std::int16_t> voxels;
  tfad::TransferFunction    tf;
};

std::vector<RenderVolume>
LoadVolumes()
{
  std::vector<RenderVolume> volumes;
  const std::string         source = TFAD_SOURCE_DIR;
  const tfad::Phantom       phantom = tfad::Phantom::Create("abdomen", 1);
  tfad::PhantomSeriesOptions options;
  const tfad::PhantomScan scan(phantom, options);
  RenderVolume            abdomen{ "abdomen-512x512x384", {}, scan.Encoding(), {},
                        tfad::TransferFunction::Load(source + "/ExampleData/TransferFunctions/abdomen.json") };
  abdomen.geometry = scan.VolumeGeometry();
  abdomen.voxels = scan.RenderVolume();
  volumes.push_back(std::move(abdomen));

  const std::string philips = std::string(TFAD_SHARED_DATA_DIR) + "/dcm_qa_ct/philips-s2010";
  if (std::filesystem::exists(philips))
  {
    const tfad::DicomSeries series = tfad::ReadDicomSeries(philips, {});
    // The skull phantom: bone and the denser inserts.
    RenderVolume v{ "philips-s2010", tfad::GeometryOf(*series.image), series.metadata.encoding, {},
                    tfad::TransferFunction("skull", { { 100, 0.9, 0.6, 0.4 }, { 1000, 1, 1, 0.95 } },
                                           { { 60, 0 }, { 120, 0.05 }, { 300, 0.3 }, { 800, 0.9 } }) };
    v.voxels.assign(series.image->GetBufferPointer(), series.image->GetBufferPointer() + v.geometry.VoxelCount());
    volumes.push_back(std::move(v));
  }
  else
  {
    std::cerr << "note: " << philips << " is absent; benchmarking the phantom only\n";
  }
  return volumes;
}

void
RenderFrames(benchmark::State & state, const RenderVolume * v, unsigned threads, bool shading)
{
  const tfad::test::ThreadCountScope scope(threads);
  tfad::RenderSettings               settings;
  settings.shading = shading;
  settings.step = std::min({ 1.0, v->geometry.spacing[0], v->geometry.spacing[1], v->geometry.spacing[2] });
  const tfad::VolumeRenderer renderer(v->voxels.data(), v->geometry, v->tf, v->encoding, settings);
  double                     azimuth = 0;
  for (auto _ : state)
  {
    const tfad::RgbaImage image = renderer.Render(tfad::Camera::Orbit(v->geometry, azimuth, 10, 0, 1.3));
    benchmark::DoNotOptimize(image.pixels.data());
    azimuth += 1;
  }
  state.counters["step_mm"] = settings.step;
}
} // namespace

int
main(int argc, char ** argv)
{
  benchmark::Initialize(&argc, argv);
  static const std::vector<RenderVolume> volumes = LoadVolumes();
  const unsigned                         all = std::max(1u, std::thread::hardware_concurrency());
  for (const RenderVolume & v : volumes)
  {
    for (bool shading : { false, true })
    {
      for (unsigned threads : { 1u, all })
      {
        const std::string name = "render_512x512/" + v.name + (shading ? "/shaded" : "/unshaded") +
                                 "/threads:" + std::to_string(threads);
        benchmark::RegisterBenchmark(name.c_str(), RenderFrames, &v, threads, shading)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
