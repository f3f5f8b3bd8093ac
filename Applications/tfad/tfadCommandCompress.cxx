#include "tfadSidecarLocation.h"
#include "tfadCommands.h"
#include "tfadReadableText.h"
#include "tfadLevel.h"
#include "tfadProgressBar.h"
#include "tfadSidecarWriter.h"
#include "tfadVolumeInput.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace tfad::cli
{
namespace
{
/** The writer's default layer shifts as the option lists them: L8's three, then L16's. */
std::vector<unsigned>
DefaultLayerShifts()
{
  std::vector<unsigned> shifts;
  for (const auto & part : kDefaultLayerShifts)
  {
    shifts.insert(shifts.end(), part.begin(), part.end());
  }
  return shifts;
}

struct CompressArguments
{
  std::string                input;
  std::string                output;
  SeriesOptions              series;
  std::vector<std::uint16_t> quantize;
  std::vector<unsigned>      layerShifts = DefaultLayerShifts();
  bool                       force = false;
  unsigned                   threads = 0;
};

/** Next to the series: DIR -> DIR.tfad beside the folder; FILE.ext -> FILE.tfad. */
std::string
DefaultOutput(const std::string & input)
{
  namespace fs = std::filesystem;
  fs::path path = fs::path(input).lexically_normal();
  if (path.filename().empty())
  {
    path = path.parent_path();
  }
  if (fs::is_directory(path))
  {
    return path.string() + ".tfad";
  }
  std::string name = path.string();
  for (const char * extension : { ".nii.gz", ".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".dcm" })
  {
    const std::string e = extension;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
    {
      return name.substr(0, name.size() - e.size()) + ".tfad";
    }
  }
  return name + ".tfad";
}

void
RunCompress(const CompressArguments & args)
{
  const std::string output = args.output.empty() ? DefaultOutput(args.input) : args.output;
  RequireFileOutput(output, args.force);
  UseThreads(args.threads);
  const auto     start = std::chrono::steady_clock::now();
  InputVolume    input;
  {
    ProgressBar progress("reading " + RedactedLocation(args.input));
    input = ReadInputVolume(args.input, args.series, progress.Callback());
  }
  for (const std::string & warning : input.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  const VolumeDescription volume = DescribeInput(input);
  CompressionOptions      options;
  if (!args.quantize.empty())
  {
    std::copy(args.quantize.begin(), args.quantize.end(), options.quantization.begin());
  }
  for (std::size_t n = 0; n < args.layerShifts.size(); ++n)
  {
    options.layerShifts[n / kPrecisionCount][n % kPrecisionCount] = static_cast<std::uint8_t>(args.layerShifts[n]);
  }
  if (const std::string problem = CheckLayerShifts(options.layerShifts); !problem.empty())
  {
    throw std::invalid_argument("--layer-shifts: " + problem);
  }
  CompressionResult result;
  {
    ProgressBar progress("compressing");
    options.progress = progress.Callback();
    result = CompressVolume(input.image->GetBufferPointer(), volume, options, output);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::uint64_t count = volume.geometry.VoxelCount();
  const double        voxels = double(count);
  std::cout << std::fixed << std::setprecision(3) << "wrote " << output << " in " << DurationText(seconds) << " ("
            << (options.quantization != std::array<std::uint16_t, 4>{ 1, 1, 1, 1 } ? "lossy, WQ"
                : input.resampled ? "lossless against the resampled grid, not the slices as stored"
                                  : "lossless")
            << ")\n"
            << "  voxels:         " << volume.geometry.size[0] << " x " << volume.geometry.size[1] << " x "
            << volume.geometry.size[2] << " (" << result.blockCount << " blocks, "
            << std::setprecision(1) << 100.0 * double(result.constantBlocks) / double(result.blockCount)
            << "% constant)\n"
            << std::setprecision(3) << "  ratio:          " << RatioAgainstTwelveBits(count, result.CodedBytes())
            << ":1 against 12 bits per voxel (data alone " << RatioAgainstTwelveBits(count, result.dataBytes) << ":1)\n"
            << "  bits per voxel: " << 8.0 * double(result.dataBytes) / voxels << " data + "
            << 8.0 * double(result.metadataBytes) / voxels << " meta-data = "
            << 8.0 * double(result.CodedBytes()) / voxels << '\n'
            << "  bytes:          " << result.dataBytes << " data, " << result.metadataBytes
            << " header, tables, index and meta-data, " << result.attributeBytes
            << " DICOM attributes (not counted)\n";
}
} // namespace

void
RegisterCompressCommand(CLI::App & app)
{
  auto   args = std::make_shared<CompressArguments>();
  auto * command = app.add_subcommand("compress", "Store a series losslessly (or WQ-lossy) as a .tfad sidecar");
  command->add_option("input", args->input, "DICOM folder or file, or an image file (.nrrd, .mha, .nii.gz)")->required();
  command->add_option("-o,--output", args->output, "Sidecar to write (default: beside the series, <input>.tfad)");
  command->add_option("--series", args->series.series, "SeriesInstanceUID to read (default: the most slices)");
  command->add_flag("--strict", args->series.strict, "Refuse non-uniform slice spacing instead of resampling");
  AddForceOption(*command, args->force);
  command->add_option("--quantize", args->quantize,
                      "WQ quantisation steps for the L2, L4, L8, L16 coefficients, e.g. 1,1,2,4 (lossy; default: none, lossless)")
    ->delimiter(',')
    ->expected(4)
    ->check(CLI::Range(1, 65535));
  command
    ->add_option("--layer-shifts", args->layerShifts,
                 "Precision layers: the low bits of the L8 and then the L16 coefficients left out by the coarse, "
                 "fine and exact layer; 0,0,0,0,0,0 for none")
    ->delimiter(',')
    ->expected(6)
    ->check(CLI::Range(0, 15))
    ->capture_default_str();
  AddThreadsOption(*command, args->threads);
  command->callback([args] { RunCompress(*args); });
}

} // namespace tfad::cli
