#include "tfadVirtuallyLosslessSearch.h"

#include "tfadCoreInTissueSidecar.h"
#include "tfadSelectionDecoding.h"
#include "tfadVolumeRenderer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

namespace
{
/** The core-in-tissue volume, 48 x 48 x 32. */
const tfad::SidecarReader &
Sidecar()
{
  static const tfad::SidecarReader reader(tfad::test::CoreInTissueSidecar("VirtuallyLosslessSearch", "core.tfad"));
  return reader;
}

struct View
{
  tfad::SelectionRequest request;
  tfad::Camera           camera;
  tfad::RenderSettings   settings;
};

View
MakeView(double zoom = 1.2)
{
  View v;
  v.request.transferFunction =
    tfad::TransferFunction("tissue and bone", { { 0, 0.9, 0.5, 0.4 }, { 300, 1, 0.4, 0.3 }, { 600, 1, 1, 1 } },
                           { { -100, 0 }, { 30, 0.02 }, { 200, 0.05 }, { 500, 0.6 } });
  v.camera = tfad::Camera::Orbit(Sidecar().Header().geometry, 30, 15, 0, zoom);
  v.request.viewDirection = v.camera.ViewDirection();
  v.settings.width = v.settings.height = 64;
  return v;
}

tfad::RgbaImage
RenderSelection(const tfad::LevelSelection & selection, const View & v)
{
  tfad::MultiresolutionVolume volume;
  tfad::UpdateMultiresolutionVolume(Sidecar(), selection, volume);
  return tfad::VolumeRenderer(volume, Sidecar().Header().geometry, v.request.transferFunction,
                              Sidecar().Header().encoding, v.settings)
    .Render(v.camera);
}

tfad::ImageDifference
AgainstFull(const tfad::LevelSelection & selection, const View & v)
{
  tfad::LodSelector      selector(Sidecar());
  tfad::SelectionRequest full = v.request;
  full.scheme = tfad::LodScheme::Full;
  const tfad::RgbaImage reference = RenderSelection(selector.Select(full).selection, v);
  const tfad::RgbaImage image = RenderSelection(selection, v);
  return tfad::CompareImages(reference.pixels.data(), image.pixels.data(), image.width * image.height);
}
} // namespace

TEST(VirtuallyLosslessSearch, ItsSelectionRendersWithinTheLimitsAndReadsLess)
{
  const View                          v = MakeView();
  tfad::LodSelector                   selector(Sidecar());
  tfad::VirtuallyLosslessLimits       limits;
  limits.rmsDeltaE = 0.5;
  limits.maxDeltaE = 15;
  const tfad::VirtuallyLosslessResult found =
    tfad::SearchVirtuallyLossless(Sidecar(), selector, v.request, v.camera, v.settings, { 0, 0, 0 }, limits);
  const double lossless = tfad::RatioAgainstTwelveBits(48 * 48 * 32, Sidecar().MetadataBytes() + Sidecar().DataBytes());
  EXPECT_GT(found.outcome.achievedRatio, 1.5 * lossless);
  tfad::SelectionRequest hq = v.request;
  hq.scheme = tfad::LodScheme::HighQuality;
  hq.ratio = found.ratio;
  EXPECT_GE(found.outcome.bytes, selector.Select(hq).bytes); // HQ at the ratio found; repairs only read more
  // Rendered again from scratch, the selection shows what the search measured.
  const tfad::ImageDifference d = AgainstFull(found.outcome.selection, v);
  EXPECT_LE(d.rmsDeltaE, limits.rmsDeltaE);
  EXPECT_LE(d.maxDeltaE, limits.maxDeltaE);
  EXPECT_NEAR(d.rmsDeltaE, found.probe.rmsDeltaE, 1e-9);
  EXPECT_NEAR(d.maxDeltaE, found.probe.maxDeltaE, 1e-6);
  EXPECT_GT(d.rmsDeltaE, 0); // it did trade some error for bytes
}

TEST(VirtuallyLosslessSearch, LimitsNothingMeetsKeepTheFullVolume)
{
  const View                    v = MakeView();
  tfad::LodSelector             selector(Sidecar());
  tfad::VirtuallyLosslessLimits limits;
  limits.rmsDeltaE = 1e-12;
  limits.maxDeltaE = 1e-12;
  std::vector<double> progress;
  const auto          found = tfad::SearchVirtuallyLossless(Sidecar(), selector, v.request, v.camera, v.settings, { 0, 0, 0 },
                                                   limits, [&](double fraction) { progress.push_back(fraction); });
  EXPECT_EQ(found.outcome.selection.distribution[tfad::Level::L16], Sidecar().Grid().BlockCount());
  EXPECT_EQ(found.probe.maxDeltaE, 0);
  // The full render, the first doubling, then every bisection; no probe is near enough to repair.
  EXPECT_EQ(found.probes, 1u + 1u + limits.bisections);
  // Progress after each probe and at the end, never going back; the last word is 1.
  EXPECT_EQ(progress.size(), found.probes + 1);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end())) << ::testing::PrintToString(progress);
  EXPECT_EQ(progress.back(), 1.0);
  // The stages are those of every selection: the first measured HQ's significance.
  EXPECT_GT(found.outcome.significanceMs, 0.0);
}

TEST(VirtuallyLosslessSearch, RepairsReadExactlyWhatTheWorstPixelsRaysReach)
{
  // A peak limit of (almost) zero with a loose RMS limit: every pixel that differs is repaired,
  // and since a ray's samples come from the blocks BlocksAlongRay lists, the repaired render
  // equals the full one (to float rounding: the renderer builds its tables from what is resident), while
  // the blocks outside the zoomed view stay reduced.
  const View                    v = MakeView(6);
  tfad::LodSelector             selector(Sidecar());
  tfad::VirtuallyLosslessLimits limits;
  limits.rmsDeltaE = 5;
  limits.maxDeltaE = 1e-3;
  limits.repairs = 1;
  const auto found = tfad::SearchVirtuallyLossless(Sidecar(), selector, v.request, v.camera, v.settings, { 0, 0, 0 }, limits);
  EXPECT_LE(AgainstFull(found.outcome.selection, v).maxDeltaE, 1e-3);
  EXPECT_GT(found.outcome.achievedRatio,
            tfad::RatioAgainstTwelveBits(48 * 48 * 32, Sidecar().MetadataBytes() + Sidecar().DataBytes()));
}

TEST(VirtuallyLosslessSearch, RejectsLimitsThatAreNotPositive)
{
  const View                    v = MakeView();
  tfad::LodSelector             selector(Sidecar());
  tfad::VirtuallyLosslessLimits limits;
  limits.maxDeltaE = 0;
  try
  {
    tfad::SearchVirtuallyLossless(Sidecar(), selector, v.request, v.camera, v.settings, { 0, 0, 0 }, limits);
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument & e)
  {
    EXPECT_STREQ(e.what(), "virtually lossless: the limits must be positive");
  }
}

TEST(VirtuallyLosslessSearch, BlocksAlongARayAreThoseItsSamplesReach)
{
  tfad::ImageGeometry geometry;
  geometry.size = { 48, 32, 32 }; // blocks 3 x 2 x 2, block (x, y, z) = (z * 2 + y) * 3 + x
  const tfad::BlockGrid grid(geometry.size);
  const auto along = [&](glm::dvec3 origin, glm::dvec3 direction) {
    return tfad::BlocksAlongRay(geometry, grid, { origin, glm::normalize(direction) });
  };
  EXPECT_EQ(along({ -10, 5, 5 }, { 1, 0, 0 }), (std::vector<std::size_t>{ 0, 1, 2 }));
  // Between voxel rows 15 and 16 the samples interpolate both blocks of y.
  EXPECT_EQ(along({ -10, 15.5, 5 }, { 1, 0, 0 }), (std::vector<std::size_t>{ 0, 1, 2, 3, 4, 5 }));
  EXPECT_EQ(along({ 40, 5, -3 }, { 0, 0, 1 }), (std::vector<std::size_t>{ 2, 8 }));
  EXPECT_TRUE(along({ -10, 40, 5 }, { 1, 0, 0 }).empty()); // passes beside the volume
}

TEST(VirtuallyLosslessSearch, AVolumeTheTfHidesNeedsNoBlockAndTheSearchEnds)
{
  View v = MakeView();
  v.request.transferFunction = tfad::TransferFunction("nothing", { { 0, 1, 1, 1 } }, { { -1000, 0 }, { 3000, 0 } });
  tfad::LodSelector selector(Sidecar());
  const auto        found = tfad::SearchVirtuallyLossless(Sidecar(), selector, v.request, v.camera, v.settings);
  EXPECT_EQ(found.outcome.selection.distribution[tfad::Level::Discarded], Sidecar().Grid().BlockCount());
  EXPECT_EQ(found.probe.maxDeltaE, 0);
  // Every doubling passes up to the search's ceiling of 4096:1, then it stops: no bisection.
  const double lossless = tfad::RatioAgainstTwelveBits(48 * 48 * 32, Sidecar().MetadataBytes() + Sidecar().DataBytes());
  EXPECT_EQ(found.probes, 1u + unsigned(std::floor(std::log2(4096 / lossless))));
}
