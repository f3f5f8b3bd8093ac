// Fits Fast's per-state calibration (kFastStateCalibration, tfadSignificance.h) against HQ: for
// every data set (a lossless sidecar and its TF) both significances of every block with varying
// TF content, and per read state the mean of log(s_Fast / s_HQ) over the blocks where both are
// positive. The fit is exp(-mean) over the data sets, each weighing the same; it prints the
// table per data set with the standard deviation over its blocks (how well Fast tells them
// apart, which no constant changes), Fast's bias as it is (with the constants in the code) and
// the fit (docs/Lod.md). With --exact-metadata, Fast runs on the exact meta-data with the state
// errors no file holds yet (DescribeBlocksExactly), and the fit is kFastStateErrorCalibration's.
//
//   tfadFastFit [--exact-metadata] A.tfad:A-tf.json [B.tfad:B-tf.json ...]
#include "tfadExactMetadata.h"
#include "tfadLodSelector.h"
#include "tfadLodSelectorProbe.h"
#include "tfadSidecarArgument.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

namespace
{
/** log(s_Fast / s_HQ) per state (L16 exact excluded) over the blocks of one data set with varying content. */
struct LogRatio
{
  std::array<double, tfad::kFullState> mean{};
  std::array<double, tfad::kFullState> spread{}; ///< standard deviation over the blocks: how well Fast tells them apart
};

/** `calibration`, if given, is divided out of Fast's figures (its uncalibrated law); null takes
 *  them as they are. */
LogRatio
LogRatioOf(const std::vector<tfad::Significance> & fast, const std::vector<tfad::Significance> & hq,
           const std::vector<tfad::BlockClass> & classes, const tfad::Significance * calibration)
{
  std::array<double, tfad::kFullState> sum{}, squares{}, count{};
  for (std::size_t b = 0; b < classes.size(); ++b)
  {
    if (classes[b] != tfad::BlockClass::Varying)
    {
      continue;
    }
    for (std::size_t n = 0; n < tfad::kFullState; ++n)
    {
      const double f = fast[b][n] / (calibration ? (*calibration)[n] : 1.0);
      if (f > 0 && hq[b][n] > 0)
      {
        const double d = std::log(f / hq[b][n]);
        sum[n] += d;
        squares[n] += d * d;
        ++count[n];
      }
    }
  }
  LogRatio ratio;
  for (std::size_t n = 0; n < tfad::kFullState; ++n)
  {
    if (count[n] > 0)
    {
      ratio.mean[n] = sum[n] / count[n];
      ratio.spread[n] = std::sqrt(std::max(0.0, squares[n] / count[n] - ratio.mean[n] * ratio.mean[n]));
    }
  }
  return ratio;
}

std::string
StateName(std::size_t n)
{
  const tfad::BlockState s = tfad::kReadStates[n];
  return tfad::LevelName(s.level) + (tfad::HasPrecisionLayers(s.level) ? "p" + std::to_string(s.precision) : "");
}
} // namespace

int
main(int argc, char ** argv)
{
  const bool exact = argc > 1 && std::string(argv[1]) == "--exact-metadata";
  if (exact)
  {
    argv[1] = argv[0];
  }
  const tfad::Significance & calibration = exact ? tfad::kFastStateErrorCalibration : tfad::kFastStateCalibration;
  return tfad::bench::RunOverDataSets(argc - (exact ? 1 : 0), argv + (exact ? 1 : 0), "tfadFastFit", [&](const std::vector<tfad::bench::DataSetArgument> & dataSets) {
    std::array<double, tfad::kFullState> raw{}, now{};
    std::cout << std::fixed << std::setprecision(3) << "mean log(s_Fast / s_HQ) over the blocks with varying content, Fast uncalibrated\n"
              << std::setw(28) << "";
    for (std::size_t n = 0; n < tfad::kFullState; ++n)
    {
      std::cout << std::setw(8) << StateName(n);
    }
    std::cout << '\n';
    for (const auto & [sidecar, tf] : dataSets)
    {
      const tfad::SidecarReader reader(sidecar);
      tfad::LodSelector         selector = exact ? tfad::LodSelector(reader, tfad::bench::ExactMetadataOf(reader)) : tfad::LodSelector(reader);
      tfad::SelectionRequest    request;
      request.transferFunction = tfad::TransferFunction::Load(tf);
      request.scheme = tfad::LodScheme::HighQuality;
      selector.Select(request);
      const std::vector<tfad::Significance> hq = tfad::LodSelectorProbe::SignificanceOf(selector);
      request.scheme = tfad::LodScheme::Fast;
      selector.Select(request);
      const LogRatio bias = LogRatioOf(tfad::LodSelectorProbe::SignificanceOf(selector), hq, tfad::LodSelectorProbe::ClassesOf(selector), &calibration);
      const LogRatio calibrated = LogRatioOf(tfad::LodSelectorProbe::SignificanceOf(selector), hq, tfad::LodSelectorProbe::ClassesOf(selector), nullptr);
      std::cout << std::setw(28) << sidecar.substr(0, 27);
      for (std::size_t n = 0; n < tfad::kFullState; ++n)
      {
        std::cout << std::setw(8) << bias.mean[n];
        raw[n] += bias.mean[n] / double(dataSets.size());
        now[n] += calibrated.mean[n] / double(dataSets.size());
      }
      std::cout << '\n' << std::setw(28) << "  standard deviation";
      for (double spread : bias.spread)
      {
        std::cout << std::setw(8) << spread;
      }
      std::cout << '\n';
    }
    std::cout << std::setw(28) << "mean, uncalibrated";
    for (double b : raw)
    {
      std::cout << std::setw(8) << b;
    }
    std::cout << '\n' << std::setw(28) << "mean, with the constants";
    for (double b : now)
    {
      std::cout << std::setw(8) << b;
    }
    std::cout << "\nfit (" << (exact ? "kFastStateErrorCalibration" : "kFastStateCalibration") << ", L16 exact 1):";
    for (double b : raw)
    {
      std::cout << ' ' << std::exp(-b);
    }
    std::cout << '\n';
  });
}
