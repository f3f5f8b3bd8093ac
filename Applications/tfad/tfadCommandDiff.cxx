#include "tfadCommands.h"
#include "tfadImageDifference.h"
#include "tfadImageFiles.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

namespace tfad::cli
{
namespace
{
struct DiffArguments
{
  std::string         a, b, map;
  std::vector<double> background;
  bool                force = false;
  unsigned            threads = 0;
};

void
RunDiff(const DiffArguments & args)
{
  if (!args.map.empty())
  {
    RequireFileOutput(args.map, args.force);
  }
  for (const std::string & image : { args.a, args.b })
  {
    if (std::filesystem::path(image).extension() != ".exr")
    {
      // A PNG holds 8-bit sRGB composited over a background: ΔE is measured on the linear float render.
      throw UsageError(image + ": tfad diff compares OpenEXR renders (.exr, as tfad render -o X.exr writes them), "
                               "not 8-bit images");
    }
  }
  const RgbaImage a = ReadExr(args.a), b = ReadExr(args.b);
  if (a.width != b.width || a.height != b.height)
  {
    throw std::runtime_error(args.b + ": " + std::to_string(b.width) + "x" + std::to_string(b.height) + " differs from " +
                             args.a + ": " + std::to_string(a.width) + "x" + std::to_string(a.height));
  }
  const std::array<double, 3> background =
    args.background.empty() ? std::array<double, 3>{ 0, 0, 0 }
                            : std::array<double, 3>{ args.background[0], args.background[1], args.background[2] };
  const ImageDifference d = CompareImages(a.pixels.data(), b.pixels.data(), a.width * a.height, background);
  std::cout << std::fixed << std::setprecision(4) << "ΔE_RMS " << d.rmsDeltaE << "\nΔE6    " << 100 * d.fractionAbove6
            << " %\nmax ΔE " << d.maxDeltaE << "\nPSNR   " << std::setprecision(2) << d.psnr << " dB\n";
  if (!args.map.empty())
  {
    WritePngRgb8(DeltaEMapRgb8(d.deltaE), a.width, a.height, args.map);
  }
}
} // namespace

void
RegisterDiffCommand(CLI::App & app)
{
  auto   args = std::make_shared<DiffArguments>();
  auto * command = app.add_subcommand("diff", "Compare two renders: ΔE_RMS, ΔE6, max ΔE, PSNR, and a ΔE map");
  command->add_option("a", args->a, "Reference OpenEXR image")->required();
  command->add_option("b", args->b, "OpenEXR image to compare")->required();
  command->add_option("-o,--output", args->map, "ΔE map as PNG (below 6: black to blue; above: green to red; default: none)");
  command->add_option("--background", args->background, "Background r,g,b the images are composited over (default: black)")
    ->delimiter(',')
    ->expected(3);
  AddForceOption(*command, args->force);
  AddThreadsOption(*command, args->threads); // accepted everywhere; comparing runs on one
  command->callback([args] { RunDiff(*args); });
}

} // namespace tfad::cli
