// How much lower ΔE_RMS could occlusion make with exact weights? For every data set (a lossless
// sidecar and its TF) at 15:1 and 30:1, HQ's queue runs without occlusion, with eq. 7's weights
// (Fast's), with the selector's own (HQ's decoded light), and with weights from the full volume
// marched along the camera's pixel rays at the render step: the light entering each block, the
// light of its samples (also raised to 0.25, 0.5, 0.75), the light of every sample whose reach
// includes its voxels, and the entering light at its brightest among its neighbours; and it
// estimates what leaving out every hidden block would give. Each selection is rendered the way
// the experiment renders it (256², azimuth 30, elevation 15, zoom 1.3) and compared with the
// full render (docs/Lod.md, "Occlusion").
//
//   tfadOcclusionCeiling A.tfad:A-tf.json [B.tfad:B-tf.json ...]
#include "tfadImageDifference.h"
#include "tfadLodSelector.h"
#include "tfadLodSelectorProbe.h"
#include "tfadMeasurementView.h"
#include "tfadScene.h"
#include "tfadSelectionDecoding.h"
#include "tfadSidecarArgument.h"
#include "tfadVolumeRenderer.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
constexpr std::array<double, 2> kRatios{ 15, 30 };

class DataSet
{
public:
  DataSet(const std::string & sidecar, const std::string & tf)
    : m_Reader(sidecar)
    , m_TransferFunction(tfad::TransferFunction::Load(tf))
    , m_Selector(m_Reader)
  {
    const tfad::bench::MeasurementView view = tfad::bench::ExperimentView(m_Reader.Header().geometry);
    m_Camera = view.camera;
    m_Settings = view.settings;
    const auto & geometry = m_Reader.Header().geometry;
    m_Full.resize(geometry.VoxelCount());
    tfad::DecodeSelection(m_Reader, Select(tfad::LodScheme::Full, 1, false).selection, m_Full.data());
    m_Reference = Render(m_Full);
    // HQ's significance and classes without occlusion, and what every state of a block reads.
    Select(tfad::LodScheme::HighQuality, kRatios[0], false);
    m_Classes = tfad::LodSelectorProbe::ClassesOf(m_Selector);
    m_Bytes = Bytes();
    m_Hulls = tfad::Hulls(tfad::LodSelectorProbe::SignificanceOf(m_Selector), m_Bytes);
    m_Apron = tfad::InterpolationApron(m_Reader.Grid(), m_Classes);
    int low = 32767, high = -32768;
    for (const auto & m : m_Reader.Metadata())
    {
      low = std::min<int>(low, m.minimum);
      high = std::max<int>(high, m.maximum);
    }
    m_Content = std::make_unique<tfad::TransferFunctionContent>(m_TransferFunction, m_Reader.Header().encoding, low, high);
  }

  /** ΔE_RMS of the selector's HQ at `ratio`, with or without its occlusion. */
  double SelectorDeltaE(double ratio, bool occlusion)
  {
    std::vector<std::int16_t> voxels(m_Full.size());
    tfad::DecodeSelection(m_Reader, Select(tfad::LodScheme::HighQuality, ratio, occlusion).selection, voxels.data());
    return DeltaE(Render(voxels));
  }

  /** HQ's selection at `ratio` with the given weight per block (empty: none). */
  tfad::LevelSelection WeightedSelection(double ratio, const std::vector<float> & weights) const
  {
    const double budget = tfad::TwelveBitBytes(m_Full.size()) / ratio - double(m_Reader.MetadataBytes());
    return tfad::Prioritize(m_Classes, m_Hulls, weights, m_Bytes, std::uint64_t(std::max(0.0, budget)), m_Apron);
  }

  /** \brief What leaving out the blocks no pixel sees could give at most: HQ without occlusion
   *  at the ratio where the blocks seen get all of `ratio`'s data bytes.
   *
   * `seen` is a block's light from ExactLight; below 10^-3 it is hidden. Returns the share of
   * HQ's data bytes at `ratio` that hidden blocks take (beyond their L1), that ratio, and HQ's
   * ΔE_RMS there. */
  std::array<double, 3> HiddenBound(double ratio, const std::vector<float> & seen)
  {
    const auto & bytes = m_Bytes;
    const tfad::LevelSelection selection = WeightedSelection(ratio, {});
    double hidden = 0;
    for (std::size_t b = 0; b < seen.size(); ++b)
    {
      const auto state = tfad::StateIndex(selection.StateOf(b));
      if (seen[b] < 1e-3 && selection.levels[b] != tfad::Level::Discarded && selection.levels[b] != tfad::Level::L1)
      {
        hidden += double(bytes[b][state]) - double(bytes[b][tfad::StateIndex({ tfad::Level::L1, tfad::kExactPrecision })]);
      }
    }
    const double share = hidden / double(selection.dataBytes);
    const double equivalent = tfad::TwelveBitBytes(m_Full.size()) /
                              (double(m_Reader.MetadataBytes()) + double(selection.dataBytes) / (1 - share));
    return { share, equivalent, WeightedDeltaE(equivalent, {}) };
  }

  /** ΔE_RMS of HQ at `ratio` with the given weight per block (empty: none). */
  double WeightedDeltaE(double ratio, const std::vector<float> & weights)
  {
    tfad::LevelSelection selection = WeightedSelection(ratio, weights);
    selection.standIns.assign(m_Classes.size(), 0);
    for (std::size_t b = 0; b < m_Classes.size(); ++b)
    {
      const auto & m = m_Reader.Metadata()[b];
      selection.standIns[b] = std::int16_t(m_Content->StandIn(m.minimum, m.maximum));
    }
    std::vector<std::int16_t> voxels(m_Full.size());
    tfad::DecodeSelection(m_Reader, selection, voxels.data());
    return DeltaE(Render(voxels));
  }

  /** Per block, from the camera's pixel rays through the full volume (nearest voxel, the
   *  render's step): [0] the light entering it averaged over the rays by path length, as eq. 7's;
   *  [1] the mean light of its samples; [2] the light of every sample whose reach (two voxels,
   *  the interpolation and the gradient) includes its voxels, over its own samples; [3] [0] at
   *  its brightest in its 26-neighbourhood. 0 for a block no ray reaches. */
  std::vector<std::vector<float>> ExactLight() const
  {
    const auto &           geometry = m_Reader.Header().geometry;
    const tfad::BlockGrid & grid = m_Reader.Grid();
    const auto &           counts = grid.BlockCounts();
    const double           step = m_Settings.step;
    std::vector<double>    alphaPerStep(std::size_t(m_Content->High() - m_Content->Low() + 1));
    for (std::size_t n = 0; n < alphaPerStep.size(); ++n)
    {
      alphaPerStep[n] = 1 - std::pow(1 - std::min(m_Content->AlphaAt(m_Content->Low() + int(n)), 0.99999), step);
    }
    const std::size_t   blocks = grid.BlockCount();
    std::vector<double> entry(blocks, 0.0), light(blocks, 0.0), reach(blocks, 0.0), samples(blocks, 0.0);
    const auto blockOf = [&](long x, long y, long z) {
      return (std::size_t(z) / tfad::kBlockSide * counts[1] + std::size_t(y) / tfad::kBlockSide) * counts[0] +
             std::size_t(x) / tfad::kBlockSide;
    };
    const tfad::PixelRays rays(m_Camera, m_Settings.width, m_Settings.height);
    for (std::size_t j = 0; j < m_Settings.height; ++j)
      for (std::size_t i = 0; i < m_Settings.width; ++i)
      {
        const tfad::Ray  ray = rays(double(i), double(j));
        const glm::dvec3 a = geometry.ContinuousIndex(ray.origin);
        const glm::dvec3 b = geometry.ContinuousIndex(ray.origin + ray.direction) - a;
        double           enter = 0, leave = 1e300;
        for (int axis = 0; axis < 3; ++axis)
        {
          const double lo = -0.5, hi = double(geometry.size[std::size_t(axis)]) - 0.5;
          if (std::abs(b[axis]) < 1e-12)
          {
            leave = (a[axis] < lo || a[axis] >= hi) ? -1 : leave;
            continue;
          }
          const double t0 = (lo - a[axis]) / b[axis], t1 = (hi - a[axis]) / b[axis];
          enter = std::max(enter, std::min(t0, t1));
          leave = std::min(leave, std::max(t0, t1));
        }
        double      transmittance = 1, entering = 1;
        std::size_t current = blocks;
        for (double t = std::ceil(enter / step) * step; t < leave; t += step)
        {
          const glm::dvec3 p = a + t * b;
          std::array<long, 3> v{}, lo{}, hi{};
          for (int axis = 0; axis < 3; ++axis)
          {
            const auto c = std::size_t(axis);
            const long last = long(geometry.size[c]) - 1;
            v[c] = std::clamp<long>(std::lround(p[axis]), 0, last);
            lo[c] = std::clamp<long>(long(std::floor(p[axis])) - 1, 0, last);
            hi[c] = std::clamp<long>(long(std::floor(p[axis])) + 2, 0, last);
          }
          const std::size_t block = blockOf(v[0], v[1], v[2]);
          if (block != current)
          {
            current = block;
            entering = transmittance;
          }
          entry[block] += entering;
          light[block] += transmittance;
          samples[block] += 1;
          // The blocks of the reach's corners: a 4-voxel box meets at most two blocks per axis.
          std::array<std::size_t, 8> met{};
          std::size_t                metCount = 0;
          for (int corner = 0; corner < 8; ++corner)
          {
            const std::size_t m = blockOf(corner & 1 ? hi[0] : lo[0], corner & 2 ? hi[1] : lo[1], corner & 4 ? hi[2] : lo[2]);
            if (std::find(met.begin(), met.begin() + long(metCount), m) == met.begin() + long(metCount))
            {
              met[metCount++] = m;
            }
          }
          for (std::size_t k = 0; k < metCount; ++k)
          {
            reach[met[k]] += transmittance;
          }
          const int stored = m_Full[(std::size_t(v[2]) * geometry.size[1] + std::size_t(v[1])) * geometry.size[0] + std::size_t(v[0])];
          transmittance *= 1 - alphaPerStep[std::size_t(std::clamp(stored, m_Content->Low(), m_Content->High()) - m_Content->Low())];
        }
      }
    std::vector<std::vector<float>> weights(4);
    for (auto & w : weights)
    {
      w.assign(blocks, 0.0f);
    }
    for (std::size_t b = 0; b < blocks; ++b)
    {
      if (samples[b] > 0)
      {
        weights[0][b] = float(entry[b] / samples[b]);
        weights[1][b] = float(light[b] / samples[b]);
        weights[2][b] = float(std::min(1.0, reach[b] / samples[b]));
      }
    }
    weights[3] = Brightest(weights[0]);
    return weights;
  }

  /** Eq. 7's weights as the selector makes them. */
  std::vector<float> Eq7Light() const
  {
    const auto opacity = tfad::EstimateBlockOpacity(m_Reader.Metadata(), *m_Content, m_Settings.step);
    return tfad::OcclusionWeights(m_Reader.Grid(), m_Reader.Header().geometry, opacity, m_Camera.ViewDirection(), {},
                                  m_Settings.step);
  }

  /** Each block's weight at its brightest in its 26-neighbourhood. */
  std::vector<float> Brightest(const std::vector<float> & w) const
  {
    const auto &       counts = m_Reader.Grid().BlockCounts();
    std::vector<float> result(w.size());
    for (std::size_t z = 0; z < counts[2]; ++z)
      for (std::size_t y = 0; y < counts[1]; ++y)
        for (std::size_t x = 0; x < counts[0]; ++x)
        {
          float brightest = 0;
          for (std::size_t nz = z ? z - 1 : 0; nz <= std::min(z + 1, counts[2] - 1); ++nz)
            for (std::size_t ny = y ? y - 1 : 0; ny <= std::min(y + 1, counts[1] - 1); ++ny)
              for (std::size_t nx = x ? x - 1 : 0; nx <= std::min(x + 1, counts[0] - 1); ++nx)
                brightest = std::max(brightest, w[(nz * counts[1] + ny) * counts[0] + nx]);
          result[(z * counts[1] + y) * counts[0] + x] = brightest;
        }
    return result;
  }

private:
  tfad::SelectionOutcome Select(tfad::LodScheme scheme, double ratio, bool occlusion)
  {
    tfad::LodSettings lod;
    lod.scheme = scheme;
    lod.ratio = ratio;
    lod.occlusion = occlusion ? tfad::OcclusionMode::On : tfad::OcclusionMode::Off;
    return m_Selector.Select(tfad::MakeSelectionRequest(lod, m_TransferFunction, m_Camera.ViewDirection(), m_Settings.step));
  }

  std::vector<tfad::StateBytes> Bytes() const
  {
    std::vector<tfad::StateBytes> bytes(m_Reader.Grid().BlockCount());
    for (std::size_t b = 0; b < bytes.size(); ++b)
      for (std::size_t n = 0; n < tfad::kReadStateCount; ++n)
        bytes[b][n] = std::uint32_t(m_Reader.PrefixLength(b, tfad::kReadStates[n].level, tfad::kReadStates[n].precision));
    return bytes;
  }

  tfad::RgbaImage Render(const std::vector<std::int16_t> & voxels) const
  {
    return tfad::VolumeRenderer(voxels.data(), m_Reader.Header().geometry, m_TransferFunction, m_Reader.Header().encoding,
                                m_Settings)
      .Render(m_Camera);
  }

  double DeltaE(const tfad::RgbaImage & image) const
  {
    return tfad::CompareImages(m_Reference.pixels.data(), image.pixels.data(), image.width * image.height).rmsDeltaE;
  }

  tfad::SidecarReader                            m_Reader;
  tfad::TransferFunction                         m_TransferFunction;
  tfad::LodSelector                              m_Selector;
  tfad::Camera                                   m_Camera;
  tfad::RenderSettings                           m_Settings;
  std::vector<std::int16_t>                      m_Full;
  tfad::RgbaImage                                m_Reference;
  std::vector<tfad::BlockClass>                  m_Classes;
  std::vector<tfad::StateBytes>                  m_Bytes; ///< what every state of every block reads
  tfad::BlockHulls                               m_Hulls;
  std::vector<bool>                              m_Apron;
  std::unique_ptr<tfad::TransferFunctionContent> m_Content;
};
} // namespace

int
main(int argc, char ** argv)
{
  return tfad::bench::RunOverDataSets(argc, argv, "tfadOcclusionCeiling", [](const std::vector<tfad::bench::DataSetArgument> & dataSets) {
    std::cout << std::fixed << std::setprecision(3)
              << "ΔE_RMS of HQ (% lower than without occlusion): without | eq. 7 | the selector's (decoded light) | "
                 "exact light: entering | of the samples | of the samples reaching it | entering, brightest of 26 | "
                 "of the samples ^0.25 | ^0.5 | ^0.75 | hidden blocks left out\n";
    for (const auto & [sidecar, tf] : dataSets)
    {
      DataSet set(sidecar, tf);
      auto    weights = set.ExactLight();
      for (double exponent : { 0.25, 0.5, 0.75 })
      {
        std::vector<float> w(weights[1].size());
        for (std::size_t b = 0; b < w.size(); ++b)
        {
          w[b] = float(std::pow(weights[1][b], exponent));
        }
        weights.push_back(std::move(w));
      }
      const auto eq7 = set.Eq7Light();
      for (double ratio : kRatios)
      {
        // The queue here is the selector's: the same ΔE without occlusion.
        const double without = set.WeightedDeltaE(ratio, {});
        if (without != set.SelectorDeltaE(ratio, false))
        {
          throw std::logic_error("the probe's queue differs from the selector's");
        }
        const auto lower = [&](double e) { return " (" + std::to_string(int(std::lround(100 * (1 - e / without)))) + "%)"; };
        const double withEq7 = set.WeightedDeltaE(ratio, eq7), selector = set.SelectorDeltaE(ratio, true);
        std::cout << sidecar << " at " << ratio << ":1: " << without << " | " << withEq7 << lower(withEq7)
                  << " | " << selector << lower(selector);
        for (const auto & w : weights)
        {
          const double e = set.WeightedDeltaE(ratio, w);
          std::cout << " | " << e << lower(e);
        }
        const auto bound = set.HiddenBound(ratio, weights[2]);
        std::cout << " | " << bound[2] << lower(bound[2]) << ": they take " << 100 * bound[0]
                  << "% of the data bytes, HQ at " << bound[1] << ":1\n";
      }
    }
  });
}
