#include "tfadCommands.h"
#include "tfadImageDifference.h"
#include "tfadRgbaImage.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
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
  unsigned            threads = 0;
};

/** The paper's figure 4 colour map: below ΔE 6 black to blue, above it green, yellow, red (at 30). */
std::array<unsigned char, 3>
DeltaEColor(double e)
{
  const auto byte = [](double v) { return static_cast<unsigned char>(std::lround(255 * std::clamp(v, 0.0, 1.0))); };
  if (e <= 6)
  {
    return { 0, 0, byte(e / 6 * 0.8) };
  }
  const double t = std::min(1.0, (e - 6) / 24); // 6 -> green, 18 -> yellow, 30 -> red
  return t < 0.5 ? std::array<unsigned char, 3>{ byte(2 * t), 255, 0 } : std::array<unsigned char, 3>{ 255, byte(2 - 2 * t), 0 };
}

void
RunDiff(const DiffArguments & args)
{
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
  std::cout << std::fixed << std::setprecision(4) << "dE_RMS " << d.rmsDeltaE << "\ndE6    " << 100 * d.fractionAbove6
            << " %\nmax dE " << d.maxDeltaE << "\nPSNR   " << std::setprecision(2) << d.psnr << " dB\n";
  if (!args.map.empty())
  {
    std::vector<unsigned char> rgb(a.width * a.height * 3);
    for (std::size_t n = 0; n < d.deltaE.size(); ++n)
    {
      const auto c = DeltaEColor(d.deltaE[n]);
      std::copy(c.begin(), c.end(), rgb.begin() + std::ptrdiff_t(3 * n));
    }
    WritePngRgb8(rgb, a.width, a.height, args.map);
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
  command->add_option("-o,--output", args->map, "ΔE map as PNG (below 6: black to blue; above: green to red)");
  command->add_option("--background", args->background, "Background r,g,b the images are composited over")
    ->delimiter(',')
    ->expected(3);
  AddThreadsOption(*command, args->threads); // accepted everywhere; comparing runs on one
  command->callback([args] { RunDiff(*args); });
}

} // namespace tfad::cli
