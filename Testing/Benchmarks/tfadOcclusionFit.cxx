// Fits the occlusion constants against renders: Fast's c_alpha and c_n (eq. 7), and HQ's
// exponent of the decoded light. For every data set (a lossless sidecar and its TF) and every
// ratio, the scheme selects with each value of a grid, the selection is decoded and rendered,
// and its ΔE_RMS against the full render is divided by the ΔE_RMS of the same scheme without
// occlusion. A fit is the value with the least mean of that quotient; it prints the grids, the
// fits and their figures per data set (docs/Lod.md).
//
//   tfadOcclusionFit A.tfad:A-tf.json [B.tfad:B-tf.json ...]
#include "tfadImageDifference.h"
#include "tfadLodSelector.h"
#include "tfadMeasurementView.h"
#include "tfadScene.h"
#include "tfadSelectionDecoding.h"
#include "tfadSidecarArgument.h"
#include "tfadVolumeRenderer.h"

#include <iomanip>
#include <iostream>
#include <memory>

namespace
{
constexpr std::array<double, 2> kRatios{ 15, 30 };
constexpr std::array<double, 7> kCAlpha{ 0.1, 0.25, 0.5, 0.75, 1.0, 1.3, 1.6 };
constexpr std::array<double, 7> kCN{ 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 4.0 };
constexpr std::array<double, 6> kLightExponents{ 0.25, 0.375, 0.5, 0.625, 0.75, 1.0 };

/** One data set with its reference render, rendered the way the experiment renders it. */
class DataSet
{
public:
  DataSet(const std::string & sidecar, const std::string & tf)
    : m_Name(sidecar)
    , m_Reader(sidecar)
    , m_TransferFunction(tfad::TransferFunction::Load(tf))
    , m_Selector(m_Reader)
  {
    const tfad::bench::MeasurementView view = tfad::bench::ExperimentView(m_Reader.Header().geometry);
    m_Camera = view.camera;
    m_Settings = view.settings;
    m_Reference = Render(m_Selector.Select(Request(tfad::LodScheme::Full, 1, false, {})).selection);
  }

  const std::string & Name() const { return m_Name; }

  /** ΔE_RMS of `scheme` at `ratio` with the given constants (occlusion off: `occlusion` false). */
  double DeltaE(tfad::LodScheme scheme, double ratio, bool occlusion, const tfad::OcclusionParameters & parameters)
  {
    const tfad::RgbaImage image = Render(m_Selector.Select(Request(scheme, ratio, occlusion, parameters)).selection);
    return tfad::CompareImages(m_Reference.pixels.data(), image.pixels.data(), image.width * image.height).rmsDeltaE;
  }

private:
  tfad::SelectionRequest Request(tfad::LodScheme scheme, double ratio, bool occlusion,
                                 const tfad::OcclusionParameters & parameters) const
  {
    tfad::LodSettings lod;
    lod.scheme = scheme;
    lod.ratio = ratio;
    lod.occlusion = occlusion ? tfad::OcclusionMode::On : tfad::OcclusionMode::Off;
    lod.occlusionParameters = parameters;
    return tfad::MakeSelectionRequest(lod, m_TransferFunction, m_Camera.ViewDirection(), m_Settings.step);
  }

  tfad::RgbaImage Render(const tfad::LevelSelection & selection) const
  {
    const auto &              geometry = m_Reader.Header().geometry;
    std::vector<std::int16_t> voxels(geometry.VoxelCount());
    tfad::DecodeSelection(m_Reader, selection, voxels.data());
    return tfad::VolumeRenderer(voxels.data(), geometry, m_TransferFunction, m_Reader.Header().encoding, m_Settings)
      .Render(m_Camera);
  }

  std::string            m_Name;
  tfad::SidecarReader    m_Reader;
  tfad::TransferFunction m_TransferFunction;
  tfad::LodSelector      m_Selector;
  tfad::Camera           m_Camera;
  tfad::RenderSettings   m_Settings;
  tfad::RgbaImage        m_Reference;
};
/** One fit: the mean quotient over the data sets and ratios for every (row, column) of a grid. */
template <std::size_t Rows, std::size_t Columns, typename TParameters>
void
FitGrid(const std::vector<std::unique_ptr<DataSet>> & sets, tfad::LodScheme scheme, const std::string & rowName,
        const std::array<double, Rows> & rows, const std::string & columnName, const std::array<double, Columns> & columns,
        const TParameters & parameters)
{
  // quotient[set][ratio][row][column]: ΔE with occlusion over ΔE without.
  std::vector<std::array<double, kRatios.size()>> without(sets.size());
  std::vector<std::array<std::array<std::array<double, Columns>, Rows>, kRatios.size()>> quotient(sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s)
    for (std::size_t r = 0; r < kRatios.size(); ++r)
    {
      without[s][r] = sets[s]->DeltaE(scheme, kRatios[r], false, {});
      for (std::size_t i = 0; i < Rows; ++i)
        for (std::size_t j = 0; j < Columns; ++j)
        {
          quotient[s][r][i][j] = sets[s]->DeltaE(scheme, kRatios[r], true, parameters(rows[i], columns[j])) / without[s][r];
        }
    }
  std::cout << std::fixed << std::setprecision(3) << tfad::LodSchemeName(scheme)
            << ": mean ΔE_RMS with occlusion / without, over " << sets.size() << " data sets at 15:1 and 30:1 ("
            << (rowName.empty() ? "" : "rows " + rowName + ", ") << "columns " << columnName << ")\n        ";
  for (double c : columns)
  {
    std::cout << std::setw(8) << c;
  }
  std::cout << '\n';
  std::size_t bestI = 0, bestJ = 0;
  double      best = 1e300;
  for (std::size_t i = 0; i < Rows; ++i)
  {
    std::cout << std::setw(8) << (rowName.empty() ? std::string() : std::to_string(rows[i]).substr(0, 5));
    for (std::size_t j = 0; j < Columns; ++j)
    {
      double mean = 0;
      for (std::size_t s = 0; s < sets.size(); ++s)
        for (std::size_t r = 0; r < kRatios.size(); ++r)
          mean += quotient[s][r][i][j] / double(sets.size() * kRatios.size());
      std::cout << std::setw(8) << mean;
      if (mean < best)
      {
        best = mean;
        bestI = i;
        bestJ = j;
      }
    }
    std::cout << '\n';
  }
  std::cout << "fit: " << (rowName.empty() ? "" : rowName + " " + std::to_string(rows[bestI]).substr(0, 5) + ", ")
            << columnName << " " << columns[bestJ] << " (mean quotient " << best << ")\n";
  for (std::size_t s = 0; s < sets.size(); ++s)
    for (std::size_t r = 0; r < kRatios.size(); ++r)
    {
      std::cout << "  " << sets[s]->Name() << " at " << kRatios[r] << ":1: ΔE_RMS " << without[s][r] << " without, "
                << without[s][r] * quotient[s][r][bestI][bestJ] << " with the fit ("
                << 100 * (1 - quotient[s][r][bestI][bestJ]) << "% lower)\n";
    }
}
} // namespace

int
main(int argc, char ** argv)
{
  return tfad::bench::RunOverDataSets(argc, argv, "tfadOcclusionFit", [](const std::vector<tfad::bench::DataSetArgument> & dataSets) {
    std::vector<std::unique_ptr<DataSet>> sets;
    for (const auto & [sidecar, tf] : dataSets)
    {
      sets.push_back(std::make_unique<DataSet>(sidecar, tf));
    }
    FitGrid(sets, tfad::LodScheme::Fast, "c_alpha", kCAlpha, "c_n", kCN, [](double alpha, double n) {
      tfad::OcclusionParameters p;
      p.cAlpha = alpha;
      p.cN = n;
      return p;
    });
    FitGrid(sets, tfad::LodScheme::HighQuality, "", std::array<double, 1>{ 0.0 }, "light exponent", kLightExponents,
            [](double, double exponent) {
              tfad::OcclusionParameters p;
              p.lightExponent = exponent;
              return p;
            });
  });
}
