// Codec benchmark: TFAD's lossless ratio and encode/decode speed against CharLS (JPEG-LS) and
// OpenJPEG (JPEG 2000, reversible 5/3) on the same volumes in the same process; partial
// decodes against the bytes they select; peak memory of a full decode. Medians of 5 runs.
//
//   tfadCodecBenchmark [--volumes=philips-s2010,philips-tilt-s3010,abdomen,chest,heart] [google benchmark flags]
#include "tfadBenchmarkVolumes.h"
#include "tfadParallel.h"
#include "tfadSidecarReader.h"
#include "tfadThreadCountScope.h"
#include "tfadSidecarWriter.h"

#include <benchmark/benchmark.h>
#include <charls/charls.h>
#include <openjpeg.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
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

void
CharlsCodec(benchmark::State & state, const TestVolume * v, bool decode)
{
  const charls::frame_info             frame{ std::uint32_t(v->geometry.size[0]), std::uint32_t(v->geometry.size[1]), 12, 1 };
  std::vector<std::vector<std::uint8_t>> encoded(v->geometry.size[2]);
  std::vector<std::uint16_t>           slice(v->SliceVoxels());
  const auto                           encodeAll = [&] {
    for (std::size_t k = 0; k < encoded.size(); ++k)
    {
      std::memcpy(slice.data(), v->voxels.data() + k * slice.size(), slice.size() * 2);
      charls::jpegls_encoder encoder;
      encoder.frame_info(frame);
      encoded[k].resize(encoder.estimated_destination_size());
      encoder.destination(encoded[k]);
      encoded[k].resize(encoder.encode(slice));
    }
  };
  encodeAll();
  std::size_t total = 0;
  for (const auto & e : encoded)
  {
    total += e.size();
  }
  for (auto _ : state)
  {
    if (decode)
    {
      for (const auto & e : encoded)
      {
        charls::jpegls_decoder::decode(e, slice);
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

/** An OpenJPEG stream over a byte vector, both ways. */
struct MemoryStream
{
  std::vector<std::uint8_t> bytes;
  std::size_t               position = 0;

  opj_stream_t * Open(bool input)
  {
    opj_stream_t * stream = opj_stream_create(1 << 16, input ? OPJ_TRUE : OPJ_FALSE);
    opj_stream_set_user_data(stream, this, nullptr);
    opj_stream_set_user_data_length(stream, bytes.size());
    opj_stream_set_read_function(stream, [](void * buffer, OPJ_SIZE_T n, void * user) -> OPJ_SIZE_T {
      auto *            s = static_cast<MemoryStream *>(user);
      const std::size_t left = s->bytes.size() - s->position;
      if (left == 0)
      {
        return OPJ_SIZE_T(-1);
      }
      n = std::min<std::size_t>(n, left);
      std::memcpy(buffer, s->bytes.data() + s->position, n);
      s->position += n;
      return n;
    });
    opj_stream_set_write_function(stream, [](void * buffer, OPJ_SIZE_T n, void * user) -> OPJ_SIZE_T {
      auto * s = static_cast<MemoryStream *>(user);
      s->bytes.resize(std::max(s->bytes.size(), s->position + n));
      std::memcpy(s->bytes.data() + s->position, buffer, n);
      s->position += n;
      return n;
    });
    opj_stream_set_skip_function(stream, [](OPJ_OFF_T n, void * user) -> OPJ_OFF_T {
      auto * s = static_cast<MemoryStream *>(user);
      s->position = std::size_t(OPJ_OFF_T(s->position) + n);
      return n;
    });
    opj_stream_set_seek_function(stream, [](OPJ_OFF_T n, void * user) -> OPJ_BOOL {
      static_cast<MemoryStream *>(user)->position = std::size_t(n);
      return OPJ_TRUE;
    });
    return stream;
  }
};

std::vector<std::uint8_t>
OpenJpegEncode(const std::int16_t * pixels, std::uint32_t width, std::uint32_t height)
{
  opj_image_cmptparm_t component{};
  component.dx = component.dy = 1;
  component.w = width;
  component.h = height;
  component.prec = 12;
  component.sgnd = 0;
  opj_image_t * image = opj_image_create(1, &component, OPJ_CLRSPC_GRAY);
  image->x1 = width;
  image->y1 = height;
  for (std::size_t n = 0; n < std::size_t(width) * height; ++n)
  {
    image->comps[0].data[n] = pixels[n];
  }
  opj_cparameters_t parameters;
  opj_set_default_encoder_parameters(&parameters);
  parameters.tcp_numlayers = 1;
  parameters.tcp_rates[0] = 0; // lossless
  parameters.cp_disto_alloc = 1;
  parameters.irreversible = 0; // the reversible 5/3
  opj_codec_t * codec = opj_create_compress(OPJ_CODEC_J2K);
  opj_setup_encoder(codec, &parameters, image);
  MemoryStream   memory;
  opj_stream_t * stream = memory.Open(false);
  const bool     ok = opj_start_compress(codec, image, stream) && opj_encode(codec, stream) && opj_end_compress(codec, stream);
  opj_stream_destroy(stream);
  opj_destroy_codec(codec);
  opj_image_destroy(image);
  if (!ok)
  {
    throw std::runtime_error("OpenJPEG could not encode");
  }
  return memory.bytes;
}

void
OpenJpegDecode(const std::vector<std::uint8_t> & bytes, std::int16_t * out)
{
  MemoryStream memory{ bytes, 0 };
  opj_dparameters_t parameters;
  opj_set_default_decoder_parameters(&parameters);
  opj_codec_t * codec = opj_create_decompress(OPJ_CODEC_J2K);
  opj_setup_decoder(codec, &parameters);
  opj_stream_t * stream = memory.Open(true);
  opj_image_t *  image = nullptr;
  const bool     ok = opj_read_header(stream, codec, &image) && opj_decode(codec, stream, image) &&
                  opj_end_decompress(codec, stream);
  if (ok)
  {
    const std::size_t count = std::size_t(image->comps[0].w) * image->comps[0].h;
    for (std::size_t n = 0; n < count; ++n)
    {
      out[n] = static_cast<std::int16_t>(image->comps[0].data[n]);
    }
  }
  opj_image_destroy(image);
  opj_stream_destroy(stream);
  opj_destroy_codec(codec);
  if (!ok)
  {
    throw std::runtime_error("OpenJPEG could not decode");
  }
}

void
OpenJpegCodec(benchmark::State & state, const TestVolume * v, bool decode)
{
  const auto w = std::uint32_t(v->geometry.size[0]), h = std::uint32_t(v->geometry.size[1]);
  std::vector<std::vector<std::uint8_t>> encoded(v->geometry.size[2]);
  const auto encodeAll = [&] {
    for (std::size_t k = 0; k < encoded.size(); ++k)
    {
      encoded[k] = OpenJpegEncode(v->voxels.data() + k * v->SliceVoxels(), w, h);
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
        OpenJpegDecode(e, slice.data());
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
    add(benchmark::RegisterBenchmark(("charls_encode/" + v.name).c_str(), CharlsCodec, &v, false));
    add(benchmark::RegisterBenchmark(("charls_decode/" + v.name).c_str(), CharlsCodec, &v, true));
    add(benchmark::RegisterBenchmark(("openjpeg_encode/" + v.name).c_str(), OpenJpegCodec, &v, false));
    add(benchmark::RegisterBenchmark(("openjpeg_decode/" + v.name).c_str(), OpenJpegCodec, &v, true));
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
