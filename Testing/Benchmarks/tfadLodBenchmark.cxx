// LOD selection benchmark on the paper-sized phantoms (chest 512^3, abdomen 512x512x384) with
// their example TFs: Fast selection with occlusion at ratio 15 from nothing cached, a
// viewpoint-only update (with and without the image's frame; HQ's too), HQ selection, and Fast on
// the state errors no file holds yet (exact meta-data, docs/Lod.md "Fast's meta-data"). Medians of 5
// runs (HQ: 3).
#include "tfadExactMetadata.h"
#include "tfadLodSelector.h"
#include "tfadParallel.h"
#include "tfadPhantomSeriesWriter.h"
#include "tfadSidecarWriter.h"

#include <benchmark/benchmark.h>
#include <glm/trigonometric.hpp>

#include <filesystem>
#include <thread>

namespace
{
struct LodVolume
{
  std::string                          name;
  std::shared_ptr<tfad::SidecarReader> reader;
  tfad::TransferFunction               tf;
  mutable std::vector<tfad::BlockMetadata> exactMetadata; ///< with the state errors, made when first asked for
};

LodVolume
MakeVolume(const std::string & phantomName)
{
  const tfad::Phantom        phantom = tfad::Phantom::Create(phantomName, 1);
  tfad::PhantomSeriesOptions options;
  const tfad::PhantomScan scan(phantom, options);
  tfad::VolumeDescription volume;
  volume.geometry = scan.VolumeGeometry();
  volume.encoding = scan.Encoding();
  const std::vector<std::int16_t> voxels = scan.RenderVolume();
  const auto path = (std::filesystem::temp_directory_path() / ("tfad-lod-bench-" + phantomName + ".tfad")).string();
  tfad::CompressionOptions compression;
  tfad::CompressVolume(voxels.data(), volume, compression, path);
  LodVolume v{ phantomName, std::make_shared<tfad::SidecarReader>(path),
               tfad::TransferFunction::Load(std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/" +
                                            phantomName + ".json") };
  std::filesystem::remove(path); // the open reader keeps the data
  return v;
}

tfad::SelectionRequest
Request(const LodVolume & v, tfad::LodScheme scheme)
{
  tfad::SelectionRequest request;
  request.scheme = scheme;
  request.ratio = 15;
  request.transferFunction = v.tf;
  request.occlusion = tfad::OcclusionMode::On;
  return request;
}

/** A selection with nothing cached: every stage runs; `exact`: on the exact meta-data. */
void
FromScratch(benchmark::State & state, const LodVolume * v, tfad::LodScheme scheme, bool exact)
{
  if (exact && v->exactMetadata.empty())
  {
    v->exactMetadata = tfad::bench::ExactMetadataOf(*v->reader);
  }
  tfad::SelectionOutcome outcome;
  for (auto _ : state)
  {
    tfad::LodSelector selector = exact ? tfad::LodSelector(*v->reader, v->exactMetadata) : tfad::LodSelector(*v->reader);
    outcome = selector.Select(Request(*v, scheme));
  }
  state.counters["ratio"] = outcome.achievedRatio;
  state.counters["significance_ms"] = outcome.significanceMs;
  state.counters["occlusion_ms"] = outcome.occlusionMs;
  state.counters["queue_ms"] = outcome.queueMs;
}

/** A new view direction each time; `framed`: with the 512^2 image's frame of an orbit camera, as tfad render asks. */
void
ViewpointUpdate(benchmark::State & state, const LodVolume * v, tfad::LodScheme scheme, bool framed)
{
  tfad::LodSelector      selector(*v->reader);
  tfad::SelectionRequest request = Request(*v, scheme);
  selector.Select(request);
  double angle = 0;
  for (auto _ : state)
  {
    angle += 0.05;
    const tfad::Camera camera = tfad::Camera::Orbit(v->reader->Header().geometry, glm::degrees(angle), 0, 0, 1);
    request.viewDirection = camera.ViewDirection();
    if (framed)
    {
      request.frame = tfad::ViewFrame{ camera, 512, 512 };
    }
    benchmark::DoNotOptimize(selector.Select(request));
  }
  state.counters["significance_runs"] = double(selector.StageCounts().significance);
}

} // namespace

int
main(int argc, char ** argv)
{
  benchmark::Initialize(&argc, argv);
  static const std::vector<LodVolume> volumes{ MakeVolume("chest"), MakeVolume("abdomen") };
  for (const LodVolume & v : volumes)
  {
    for (const bool exact : { false, true })
    {
      benchmark::RegisterBenchmark(((exact ? "lod_fast_state_errors_ratio15/" : "lod_fast_occlusion_ratio15/") + v.name).c_str(),
                                   FromScratch, &v, tfad::LodScheme::Fast, exact)
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
    }
    for (const bool framed : { false, true })
    {
      benchmark::RegisterBenchmark(((framed ? "lod_viewpoint_update_framed/" : "lod_viewpoint_update/") + v.name).c_str(),
                                   ViewpointUpdate, &v, tfad::LodScheme::Fast, framed)
        ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
    }
    benchmark::RegisterBenchmark(("lod_hq_viewpoint_update/" + v.name).c_str(), ViewpointUpdate, &v,
                                 tfad::LodScheme::HighQuality, false)
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3)->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark(("lod_hq_ratio15/" + v.name).c_str(), FromScratch, &v, tfad::LodScheme::HighQuality, false)
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
