#include "tfadCommands.h"
#include "tfadReadableText.h"
#include "tfadPhantomSeriesWriter.h"
#include "tfadProgressBar.h"
#include "tfadSliceStack.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

namespace tfad::cli
{
namespace
{
struct PhantomArguments
{
  std::string              name;
  std::string              output;
  std::vector<std::size_t> size;
  std::uint64_t            seed = 1;
  double                   tilt = 0;
  long                     gap = -1;
  bool                     signedPadding = false;
  unsigned                 threads = 0;
};

void
RunPhantom(const PhantomArguments & args)
{
  RequireNewOrEmptyFolder(args.output);
  const Phantom        phantom = Phantom::Create(args.name, args.seed);
  PhantomSeriesOptions options;
  if (!args.size.empty())
  {
    options.size = { args.size[0], args.size[1], args.size[2] };
  }
  options.seed = args.seed;
  options.tiltDegrees = args.tilt;
  if (args.gap >= 0)
  {
    options.gapSlice = static_cast<std::size_t>(args.gap);
  }
  options.signedPadding = args.signedPadding;
  UseThreads(args.threads);
  ProgressBar progress("writing " + args.name + " phantom");
  options.progress = progress.Callback();

  const auto             start = std::chrono::steady_clock::now();
  const WrittenPhantomSeries written = WritePhantomSeries(phantom, options, args.output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "wrote " << written.slicesWritten << " slices of " << written.size[0] << "x" << written.size[1] << " ("
            << args.name << " phantom, seed " << args.seed << ") to " << args.output << " in " << DurationText(seconds) << "\n"
            << "series UID " << written.attributes.seriesInstanceUID << '\n';
}
} // namespace

void
RegisterPhantomCommand(CLI::App & app)
{
  auto   args = std::make_shared<PhantomArguments>();
  auto * command = app.add_subcommand("phantom", "Write a synthetic CT phantom as a DICOM series");
  command->add_option("name", args->name, "abdomen, chest or heart")->required()->check(CLI::IsMember(Phantom::Names()));
  command->add_option("-o,--output", args->output, "Output folder (new or empty)")->required();
  command->add_option("--size", args->size, "Voxels X Y Z (default: the paper's size for the phantom)")
    ->expected(3)
    ->check(CLI::Range(std::size_t{ 1 }, std::size_t{ 4096 }));
  command->add_option("--seed", args->seed, "Seed of the noise and random anatomy");
  command->add_option("--tilt", args->tilt, "Gantry tilt in degrees (slices tilt about x; positions step along z)")
    ->check(CLI::Range(-kMaximumTiltDegrees, kMaximumTiltDegrees));
  command->add_option("--gap", args->gap, "Leave out slice K (0-based), making a gap (default: none)")
    ->check(CLI::NonNegativeNumber)
    ->default_str("");
  command->add_flag("--signed-padding", args->signedPadding,
                    "Signed 16-bit storage with PixelPaddingValue -2000 outside a circular field of view");
  AddThreadsOption(*command, args->threads);
  command->callback([args] { RunPhantom(*args); });
}

} // namespace tfad::cli
