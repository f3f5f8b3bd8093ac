// Codec benchmark: TFAD's lossless ratio and encode/decode speed against CharLS (JPEG-LS) and
// OpenJPEG (JPEG 2000, reversible 5/3) on the same volumes in the same process; partial
// decodes against the bytes they select; peak memory of a full decode; the 5/3 transform of a
// block alone, forward and inverse. Medians of 5 runs.
//
//   tfadCodecBenchmark [--volumes=philips-s2010,philips-tilt-s3010,abdomen,chest,heart] [google benchmark flags]
#include "tfadBenchmarkVolumes.h"
#include "tfadLifting53.h"
#include "tfadParallel.h"
#include "tfadReferenceCodecs.h"
#include "tfadSidecarReader.h"
#include "tfadThreadCountScope.h"
#include "tfadSidecarWriter.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <thread>

namespace
{
using TestVolume = tfad::benchmarks::BenchmarkVolume;

std::string
SidecarPath(const TestVolume & v)
{
  return (std::filesystem::temp_directory_path() / ("tfad-bench-" + v.name + ".tfad")).string();
}

tfad::VolumeDescription
Describe(const TestVolume & v)
{
  tfad::VolumeDescription d;
  d.geometry = v.geometry;
  return d;
}

void
TfadEncode(benchmark::State & state, const TestVolume * v, unsigned threads)
{
  const tfad::test::ThreadCountScope scope(threads);
  tfad::CompressionOptions           options;
  tfad::CompressionResult result;
  for (auto _ : state)
  {
    result = tfad::CompressVolume(v->voxels.data(), Describe(*v), options, SidecarPath(*v));
  }
  state.SetBytesProcessed(std::int64_t(state.iterations() * v->voxels.size() * 2));
  state.counters["ratio"] = v->TwelveBitBytes() / double(result.CodedBytes());
  state.counters["ratio_data"] = v->TwelveBitBytes() / double(result.dataBytes);
}

void
TfadDecode(benchmark::State & state, const TestVolume * v, unsigned threads, double share)
{
  const tfad::test::ThreadCountScope scope(threads);
  const tfad::SidecarReader          reader(SidecarPath(*v));
  const std::size_t         blocks = reader.Grid().BlockCount();
  // `share` of the blocks at L16, spread evenly, the others discarded.
  std::vector<tfad::Level>  levels(blocks, tfad::Level::Discarded);
  const auto                chosen = static_cast<std::size_t>(share * double(blocks) + 0.5);
  for (std::size_t n = 0; n < chosen; ++n)
  {
    levels[n * blocks / chosen] = tfad::Level::L16;
  }
  std::vector<std::int16_t> out(v->voxels.size());
  std::uint64_t             bytes = 0;
  for (auto _ : state)
  {
    bytes = reader.DecodeVolume(levels, out.data(), 0);
    benchmark::DoNotOptimize(out.data());
  }
  if (share == 1.0 && out != v->voxels)
  {
    state.SkipWithError("decoded volume differs");
  }
  state.SetBytesProcessed(std::int64_t(state.iterations() * out.size() * 2));
  state.counters["bytes_read"] = double(bytes);
  state.counters["ns_per_byte_read"] =
    benchmark::Counter(double(bytes) * double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/** The 5/3 transform of 1024 blocks of 12-bit noise (its loops do not depend on the data),
 *  forward to L1 or inverse from L1 to the samples at L16; time per 1024 blocks. */
void
Transform(benchmark::State & state, bool inverse)
{
  constexpr std::size_t     kBlocks = 1024;
  std::vector<std::int32_t> noise(kBlocks * tfad::kBlockVoxels);
  std::mt19937              random(3);
  for (auto & v : noise)
  {
    v = std::int32_t(random() % 4096);
  }
  std::vector<std::int32_t> blocks(noise.size());
  for (auto _ : state)
  {
    state.PauseTiming(); // every round from the noise: transforms of transforms would grow without bound
    std::copy(noise.begin(), noise.end(), blocks.begin());
    state.ResumeTiming();
    for (std::size_t b = 0; b < kBlocks; ++b)
    {
      std::int32_t * block = blocks.data() + b * tfad::kBlockVoxels;
      if (inverse)
      {
        tfad::wavelet::InverseToSamples(block, tfad::Level::L16);
      }
      else
      {
        tfad::wavelet::Forward53(block);
      }
    }
    benchmark::DoNotOptimize(blocks.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations() * kBlocks));
}

/** A reference codec, slice by slice: every slice coded once for the ratio, then the whole volume
 *  encoded or decoded per iteration. */
template <typename TEncode, typename TDecode>
void
SliceCodec(benchmark::State & state, const TestVolume * v, bool decode, TEncode encodeSlice, TDecode decodeSlice)
{
  const auto w = std::uint32_t(v->geometry.size[0]), h = std::uint32_t(v->geometry.size[1]);
  std::vector<std::vector<std::uint8_t>> encoded(v->geometry.size[2]);
  const auto                             encodeAll = [&] {
    for (std::size_t k = 0; k < encoded.size(); ++k)
    {
      encoded[k] = encodeSlice(v->voxels.data() + k * v->SliceVoxels(), w, h);
    }
  };
  encodeAll();
  std::size_t total = 0;
  for (const auto & e : encoded)
  {
    total += e.size();
  }
  std::vector<std::int16_t> slice(v->SliceVoxels());
  for (auto _ : state)
  {
    if (decode)
    {
      for (const auto & e : encoded)
      {
        decodeSlice(e, slice.data());
        benchmark::DoNotOptimize(slice.data());
      }
    }
    else
    {
      encodeAll();
    }
  }
  state.SetBytesProcessed(std::int64_t(state.iterations() * v->voxels.size() * 2));
  state.counters["ratio"] = v->TwelveBitBytes() / double(total);
}

std::size_t
StatusKilobytes(const char * field)
{
  std::ifstream in("/proc/self/status");
  std::string   line;
  while (std::getline(in, line))
  {
    if (line.rfind(field, 0) == 0)
    {
      return std::stoul(line.substr(std::strlen(field)));
    }
  }
  return 0;
}

/** Peak resident memory added by a full decode (reader, output volume, buffers) over the output size. */
void
ReportDecodeMemory(const TestVolume & v)
{
  std::ofstream("/proc/self/clear_refs") << "5"; // reset the high-water mark
  const std::size_t before = StatusKilobytes("VmRSS:");
  {
    const tfad::SidecarReader reader(SidecarPath(v));
    std::vector<std::int16_t> out(v.voxels.size());
    reader.DecodeVolume(tfad::Level::L16, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  const double peak = double(StatusKilobytes("VmHWM:") - before) * 1024.0;
  const double output = double(v.voxels.size() * 2);
  std::cout << "peak memory of a full decode of " << v.name << ": " << peak / 1e6 << " MB for a " << output / 1e6
            << " MB volume (" << peak / output << "x)\n";
}
} // namespace

int
main(int argc, char ** argv)
{
  const std::vector<std::string> names = tfad::benchmarks::VolumeNamesFromArguments(argc, argv);
  benchmark::Initialize(&argc, argv);
  static const std::vector<TestVolume> volumes = tfad::benchmarks::LoadBenchmarkVolumes(names, TFAD_SHARED_DATA_DIR);
  const unsigned                       all = std::max(1u, std::thread::hardware_concurrency());
  for (const bool inverse : { false, true })
  {
    benchmark::RegisterBenchmark(inverse ? "tfad_transform/inverse" : "tfad_transform/forward", Transform, inverse)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime()
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
  }
  for (const TestVolume & v : volumes)
  {
    tfad::CompressVolume(v.voxels.data(), Describe(v), {}, SidecarPath(v)); // for the decode benchmarks
    const auto add = [](benchmark::internal::Benchmark * b) {
      b->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
    };
    for (unsigned threads : { 1u, all })
    {
      const std::string suffix = "/" + v.name + "/threads:" + std::to_string(threads);
      add(benchmark::RegisterBenchmark(("tfad_encode" + suffix).c_str(), TfadEncode, &v, threads));
      add(benchmark::RegisterBenchmark(("tfad_decode" + suffix).c_str(), TfadDecode, &v, threads, 1.0));
    }
    for (double share : { 0.25, 0.5 })
    {
      const std::string name = "tfad_decode_partial/" + v.name + "/L16_share:" + std::to_string(int(share * 100));
      add(benchmark::RegisterBenchmark(name.c_str(), TfadDecode, &v, 1u, share));
    }
    using namespace tfad::benchmarks;
    for (const bool decode : { false, true })
    {
      const std::string direction = decode ? "_decode/" : "_encode/";
      add(benchmark::RegisterBenchmark(("charls" + direction + v.name).c_str(), [&v, decode](benchmark::State & s) {
        SliceCodec(s, &v, decode, CharLsEncode, CharLsDecode);
      }));
      add(benchmark::RegisterBenchmark(("openjpeg" + direction + v.name).c_str(), [&v, decode](benchmark::State & s) {
        SliceCodec(s, &v, decode, OpenJpegEncode, OpenJpegDecode);
      }));
      add(benchmark::RegisterBenchmark(("openjph" + direction + v.name).c_str(), [&v, decode](benchmark::State & s) {
        SliceCodec(s, &v, decode, OpenJphEncode, OpenJphDecode);
      }));
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  for (const TestVolume & v : volumes)
  {
    ReportDecodeMemory(v);
    std::filesystem::remove(SidecarPath(v));
  }
  benchmark::Shutdown();
  return 0;
}
