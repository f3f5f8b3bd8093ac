#include "tfadPrerequisite.h"
#include "tfadImageDifference.h"
#include "tfadDisplayColor.h"
#include "tfadPacketTesting.h"
#include "tfadRayCaster.h"
#include "tfadVolumeRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using tfad::testing::LargestAlpha;
using tfad::testing::LargestDifference;
using tfad::testing::PacketWidths;

/** Stored values = HU (slope 1, intercept 0). */
tfad::StoredValueEncoding
Identity()
{
  tfad::StoredValueEncoding e;
  e.rescaleIntercept = 0;
  e.isSigned = true;
  e.bitsStored = 16;
  return e;
}

struct Scene
{
  tfad::ImageGeometry       geometry;
  std::vector<std::int16_t> voxels;
};

template <typename TValue>
Scene
MakeScene(std::array<std::size_t, 3> size, glm::dvec3 spacing, TValue && value)
{
  Scene s;
  s.geometry.size = size;
  s.geometry.spacing = spacing;
  for (std::size_t z = 0; z < size[2]; ++z)
    for (std::size_t y = 0; y < size[1]; ++y)
      for (std::size_t x = 0; x < size[0]; ++x)
        s.voxels.push_back(static_cast<std::int16_t>(value(x, y, z)));
  return s;
}

std::vector<float>
Render(const Scene & s, const tfad::TransferFunction & tf, const tfad::Camera & camera, tfad::RenderSettings settings)
{
  return tfad::VolumeRenderer(s.voxels.data(), s.geometry, tf, Identity(), settings).Render(camera).pixels;
}

tfad::TransferFunction
Step(double threshold, double alpha, double r = 1, double g = 1, double b = 1)
{
  return tfad::TransferFunction("step", { { 0, r, g, b } }, { { threshold - 0.5, 0 }, { threshold + 0.5, alpha } });
}

tfad::RenderSettings
Small(std::size_t size = 64)
{
  tfad::RenderSettings settings;
  settings.width = settings.height = size;
  return settings;
}
} // namespace

TEST(RayCaster, HomogeneousBoxTransmitsExpOfMinusTauL)
{
  // 20 voxels of 1.5 mm along z: L = 30 mm. A black TF: the image's opacity is all there is.
  const Scene s = MakeScene({ 8, 8, 20 }, { 1, 1, 1.5 }, [](auto, auto, auto) { return 100; });
  const tfad::TransferFunction tf("grey", { { 0, 0, 0, 0 } }, { { 0, 0.05 } });
  const double                 tau = -std::log(1 - 0.05), expected = std::exp(-tau * 30);
  for (bool preIntegration : { true, false })
  {
    for (double step : { 0.37, 1.0, 4.0 })
    {
      auto settings = Small(16);
      settings.step = step;
      settings.preIntegration = preIntegration;
      settings.earlyTermination = 1.0;
      const auto   camera = tfad::Camera::Orbit(s.geometry, 0, 90, 0, 1); // down the z axis
      const auto   image = Render(s, tf, camera, settings);
      const float  alpha = image[4 * (8 * 16 + 8) + 3];
      EXPECT_NEAR((1 - alpha) / expected, 1.0, 1e-3) << "step " << step << " pre-integration " << preIntegration;
    }
  }
}

TEST(RayCaster, SphereSilhouetteHasItsRadiusInPixels)
{
  // A sphere of radius 20 mm in a 64 mm cube of 0.5 mm voxels; 128 pixels over 80 mm.
  const Scene s = MakeScene({ 128, 128, 128 }, { 0.5, 0.5, 0.5 }, [](auto x, auto y, auto z) {
    const double dx = 0.5 * (double(x) - 63.5), dy = 0.5 * (double(y) - 63.5), dz = 0.5 * (double(z) - 63.5);
    return std::sqrt(dx * dx + dy * dy + dz * dz) < 20 ? 1000 : 0;
  });
  auto camera = tfad::Camera::Orbit(s.geometry, 30, 20, 0, 1);
  camera.fieldHeight = 80;
  auto settings = Small(128);
  const auto image = Render(s, Step(500, 1.0), camera, settings);
  std::size_t covered = 0;
  for (std::size_t i = 0; i < 128; ++i)
  {
    covered += image[4 * (64 * 128 + i) + 3] > 0.5f ? 1 : 0;
  }
  EXPECT_NEAR(0.5 * double(covered), 20.0 / (80.0 / 128.0), 1.0);
}

TEST(RayCaster, OpacityCorrectionMakesStepLengthsAgree)
{
  // A smooth blob: fine and coarse steps must give the same picture.
  const Scene s = MakeScene({ 48, 48, 48 }, { 1, 1, 1 }, [](auto x, auto y, auto z) {
    const double r2 = (double(x) - 24) * (double(x) - 24) + (double(y) - 24) * (double(y) - 24) +
                      (double(z) - 24) * (double(z) - 24);
    return 1000 * std::exp(-r2 / 200);
  });
  const tfad::TransferFunction tf("blob", { { 0, 0.2, 0.4, 1.0 }, { 1000, 1.0, 0.6, 0.2 } }, { { 100, 0 }, { 1000, 0.1 } });
  const auto                   camera = tfad::Camera::Orbit(s.geometry, 10, 5, 0, 1);
  auto                         fine = Small(), coarse = Small();
  fine.step = 0.25;
  coarse.step = 1.0;
  const auto a = Render(s, tf, camera, fine), b = Render(s, tf, camera, coarse);
  const auto d = tfad::CompareImages(a.data(), b.data(), 64 * 64);
  EXPECT_LT(d.maxDeltaE, 1.0);
  EXPECT_GT(a[4 * (32 * 64 + 32) + 3], 0.3f); // the blob is there
}

TEST(RayCaster, PreIntegrationIsTheTfSampleForEqualEndsAndCatchesSpikes)
{
  const tfad::TransferFunction      spike("spike", { { 0, 1, 0.5, 0 } }, { { 499, 0 }, { 500, 0.9 }, { 501, 0 } });
  const tfad::TransferFunctionTable table(spike, Identity(), 0, 1000);
  const tfad::PointClassifier        point(table);
  const tfad::PreIntegratedClassifier pre(table);
  for (float v : { 100.0f, 499.5f, 500.0f, 500.3f })
  {
    const auto a = pre(v, v, 2.0f), b = point(v, v, 2.0f);
    EXPECT_EQ(a.a, b.a);
    EXPECT_EQ(a.r, b.r);
  }
  // A ramp of 10 HU/mm from 5: samples every 2 mm read 5, 25, ..., 485, 505 and miss the spike.
  const Scene s = MakeScene({ 4, 4, 100 }, { 1, 1, 1 }, [](auto, auto, auto z) { return 5 + 10 * double(z); });
  const auto  camera = tfad::Camera::Orbit(s.geometry, 0, 90, 0, 1);
  auto        settings = Small(9); // the centre pixel's ray runs down the middle of the ramp
  settings.earlyTermination = 1.0;
  settings.emptySpaceSkipping = false;
  settings.step = 0.1;
  const std::size_t centre = 4 * (4 * 9 + 4) + 3;
  const float       reference = Render(s, spike, camera, settings)[centre];
  settings.step = 2.0;
  const float withPre = Render(s, spike, camera, settings)[centre];
  settings.preIntegration = false;
  const float without = Render(s, spike, camera, settings)[centre];
  EXPECT_GT(reference, 0.05f);
  EXPECT_LT(std::abs(withPre - reference), std::abs(without - reference));
  EXPECT_LT(std::abs(withPre - reference), 0.02f);
}

TEST(RayCaster, EarlyTerminationAndEmptySpaceSkippingStayWithinHalfADeltaE)
{
  const Scene s = MakeScene({ 70, 60, 50 }, { 0.8, 0.8, 1.2 }, [](auto x, auto y, auto z) {
    const double r = std::hypot(double(x) - 35, double(y) - 30);
    return (r < 20 ? 300 : 0) + (r < 8 && z > 10 && z < 40 ? 700 : 0);
  });
  const tfad::TransferFunction tf("two", { { 200, 0.8, 0.3, 0.2 }, { 900, 1, 1, 0.9 } },
                                  { { 100, 0 }, { 300, 0.05 }, { 600, 0.05 }, { 900, 0.8 } });
  const auto camera = tfad::Camera::Orbit(s.geometry, 35, 25, 0, 1);
  auto       plain = Small(96);
  plain.earlyTermination = 1.0;
  plain.emptySpaceSkipping = false;
  auto skipping = plain;
  skipping.emptySpaceSkipping = true;
  const auto a = Render(s, tf, camera, plain);
  const auto b = Render(s, tf, camera, skipping);
  EXPECT_LT(tfad::CompareImages(a.data(), b.data(), 96 * 96).maxDeltaE, 1e-3); // skipping is exact
  const auto c = Render(s, tf, camera, Small(96)); // the defaults: both on
  const auto d = tfad::CompareImages(a.data(), c.data(), 96 * 96);
  EXPECT_LE(d.maxDeltaE, 0.5);
  EXPECT_GT(d.maxDeltaE, 0.0); // early termination did stop some rays
}

TEST(RayCaster, EmptySpaceIsCrossedAMacroCellAtATime)
{
  // 128 voxels of nothing along each axis, one opaque voxel in a far corner. A ray along y
  // through the middle crosses four empty macro-cells (32 voxels) and sixteen empty cells:
  // two samples a macro-cell (the first lattice point in it, the last one it jumps to), one at
  // the entry and up to two at the exit, where cell by cell it would take at least two a cell.
  const Scene s = MakeScene({ 128, 128, 128 }, { 1, 1, 1 }, [](auto x, auto y, auto z) {
    return x == 127 && y == 127 && z == 127 ? 1000 : 0;
  });
  const auto camera = tfad::Camera::Orbit(s.geometry, 0, 0, 0, 2); // the middle of the front face
  for (const bool packets : { false, true })
  {
    auto settings = Small(24);
    settings.rayPackets = packets;
    const tfad::VolumeRenderer renderer(s.voxels.data(), s.geometry, Step(500, 0.5), Identity(), settings);
    const auto                 image = renderer.Render(camera).pixels;
    EXPECT_EQ(*std::max_element(image.begin(), image.end()), 0.0f);
    EXPECT_LE(renderer.Caster().Samples(), 24u * 24u * (1 + 2 * 4 + 2)) << "packets " << packets;
    EXPECT_GE(renderer.Caster().Samples(), 24u * 24u * 4) << "packets " << packets;
  }
}

TEST(RayCaster, ShadingCostsNothingWhenOff)
{
  const Scene s = MakeScene({ 32, 32, 32 }, { 1, 1, 1 }, [](auto x, auto, auto) { return x > 16 ? 1000 : 0; });
  const auto [low, high] = std::minmax_element(s.voxels.begin(), s.voxels.end());
  const tfad::TransferFunctionTable table(Step(500, 0.5), Identity(), *low, *high);
  auto                              settings = Small(16);
  const tfad::RayCaster             off(s.voxels.data(), s.geometry, table, settings);
  std::vector<float>                image(16 * 16 * 4);
  const auto                        camera = tfad::Camera::Orbit(s.geometry, 90, 0, 0, 1);
  off.Render(camera, { 0, 16, 0, 16 }, image.data(), 16 * 4);
  EXPECT_EQ(off.GradientEvaluations(), 0u);
  settings.shading = true;
  const tfad::RayCaster on(s.voxels.data(), s.geometry, table, settings);
  on.Render(camera, { 0, 16, 0, 16 }, image.data(), 16 * 4);
  EXPECT_GT(on.GradientEvaluations(), 0u);
}

TEST(RayCaster, MarkerInACornerShowsInTheExpectedQuadrant)
{
  // The marker sits at the patient's left (+x), front (-y), head (+z) corner.
  const Scene s = MakeScene({ 40, 40, 40 }, { 1, 1, 1 }, [](auto x, auto y, auto z) {
    return (x > 30 && y < 10 && z > 30) ? 1000 : 0;
  });
  struct View
  {
    double      azimuth, elevation;
    bool        right, top;
  };
  for (const View & view : { View{ 0, 0, true, true }, View{ 180, 0, false, true }, View{ 90, 0, false, true },
                             View{ 0, 90, true, false } })
  {
    const auto  image = Render(s, Step(500, 1.0), tfad::Camera::Orbit(s.geometry, view.azimuth, view.elevation, 0, 1), Small(32));
    double      x = 0, y = 0, sum = 0;
    for (std::size_t j = 0; j < 32; ++j)
      for (std::size_t i = 0; i < 32; ++i)
      {
        const double a = image[4 * (j * 32 + i) + 3];
        x += a * double(i);
        y += a * double(j);
        sum += a;
      }
    ASSERT_GT(sum, 0) << view.azimuth << "/" << view.elevation;
    EXPECT_EQ(x / sum > 16, view.right) << "azimuth " << view.azimuth << " elevation " << view.elevation;
    EXPECT_EQ(y / sum < 16, view.top) << "azimuth " << view.azimuth << " elevation " << view.elevation;
  }
}

TEST(RayCaster, RayPacketsRenderTheSameImageAsOneRayAtATime)
{
  if (tfad::RayCaster::PacketLanes() == 0)
  {
    TFAD_PREREQUISITE_MISSING("this CPU has no AVX2: packets are not used");
  }
  // Odd sizes (cells and packets cut at the edges), a one-voxel slab, noise across a TF
  // threshold, views along axes, oblique and from inside, in images whose sides are not
  // multiples of four; with and without empty-space skipping, and shaded; in packets of eight
  // (AVX2) and, where the CPU has AVX-512, sixteen rays, which give the same image as eight.
  const std::vector<unsigned> widths = PacketWidths();
  const auto noisy = [](auto x, auto y, auto z) {
    const double r = std::hypot(double(x) - 18, double(y) - 14);
    const auto   hash = (std::uint32_t(x) * 73856093u ^ std::uint32_t(y) * 19349663u ^ std::uint32_t(z) * 83492791u) % 97u;
    return (r < 11 ? 320 : 20) + (r < 4 ? 600 : 0) + int(hash) - 48;
  };
  const tfad::TransferFunction tf("noisy", { { 0, 0.2, 0.4, 0.9 }, { 400, 1, 0.8, 0.3 }, { 900, 1, 1, 1 } },
                                  { { 200, 0 }, { 300, 0.1 }, { 700, 0.9 } });
  for (const Scene & s : { MakeScene({ 37, 29, 23 }, { 0.7, 0.7, 1.3 }, noisy), MakeScene({ 37, 29, 1 }, { 1, 1, 2 }, noisy) })
  {
    tfad::Camera inside;
    inside.eye = s.geometry.PhysicalPoint(18, 3, 0);
    inside.target = s.geometry.PhysicalPoint(18, 25, 0.2);
    inside.up = { 0, 0, 1 };
    inside.projection = tfad::Camera::Projection::Perspective;
    for (const tfad::Camera & camera : { tfad::Camera::Orbit(s.geometry, 0, 0, 0, 1), tfad::Camera::Orbit(s.geometry, 90, 0, 0, 1.4),
                                         tfad::Camera::Orbit(s.geometry, 0, 90, 0, 1), tfad::Camera::Orbit(s.geometry, 33, 21, 7, 1.2),
                                         inside })
    {
      // The last case: a Slicer CT preset's lighting (specular power 10, not TFAD's 40).
      for (const auto & [skipping, shading, preset] : { std::tuple{ true, false, false }, std::tuple{ false, false, false },
                                                        std::tuple{ true, true, false }, std::tuple{ true, true, true } })
      {
        tfad::RenderSettings one = Small(61);
        one.emptySpaceSkipping = skipping;
        one.shading = shading;
        one.lighting = preset ? tfad::Lighting{ 0.1, 0.9, 0.2, 10 } : tfad::Lighting{};
        one.step = 0.37;
        one.rayPackets = false;
        const auto a = Render(s, tf, camera, one);
        std::vector<float> eight;
        for (const unsigned lanes : widths)
        {
          tfad::RenderSettings packets = one;
          packets.rayPackets = true;
          packets.packetLanes = lanes;
          const auto b = Render(s, tf, camera, packets);
          EXPECT_LT(LargestDifference(a, b), shading ? 2e-3f : 5e-4f)
            << "slab " << s.geometry.size[2] << ", skipping " << skipping << ", " << lanes << " lanes";
          EXPECT_LE(LargestDifference(eight.empty() ? b : eight, b), 1e-6f) << lanes << " lanes against 8";
          eight = eight.empty() ? b : eight;
        }
        EXPECT_GT(LargestAlpha(a), 0.3f); // every view shows something
      }
    }
  }
}

TEST(RayCaster, ProjectionsInPacketsRenderTheImagesOfOneRayAtATime)
{
  if (tfad::RayCaster::PacketLanes() == 0)
  {
    TFAD_PREREQUISITE_MISSING("this CPU has no AVX2: packets are not used");
  }
  // A bright core in a dim cylinder over noise, at odd sizes; the TF transparent between 60 and
  // 300: MIP and MinIP cross cells unsampled in packets too, with the same pixels.
  const Scene s = MakeScene({ 37, 29, 23 }, { 0.7, 0.7, 1.3 }, [](auto x, auto y, auto z) {
    const double r = std::hypot(double(x) - 18, double(y) - 14);
    return (r < 11 ? 320 : 20) + (r < 4 ? 600 : 0) + int((std::uint32_t(x) * 73856093u ^ std::uint32_t(z) * 83492791u) % 41u);
  });
  const tfad::TransferFunction tf("two-sided", { { 0, 0.2, 0.4, 0.9 }, { 900, 1, 1, 1 } },
                                  { { 0, 0.3 }, { 60, 0 }, { 300, 0 }, { 900, 0.9 } });
  for (const auto compositing : { tfad::Compositing::Maximum, tfad::Compositing::Minimum })
  {
    for (const tfad::Camera & camera : { tfad::Camera::Orbit(s.geometry, 0, 0, 0, 1), tfad::Camera::Orbit(s.geometry, 33, 21, 7, 1.2) })
    {
      tfad::RenderSettings one = Small(61);
      one.compositing = compositing;
      one.rayPackets = false;
      const auto a = Render(s, tf, camera, one);
      EXPECT_GT(LargestAlpha(a), 0.15f); // the core in the maximum, the noise in the minimum
      for (const unsigned lanes : PacketWidths())
      {
        tfad::RenderSettings packets = one;
        packets.rayPackets = true;
        packets.packetLanes = lanes;
        const auto skipped = Render(s, tf, camera, packets);
        packets.emptySpaceSkipping = false;
        EXPECT_EQ(Render(s, tf, camera, packets), skipped) << tfad::CompositingName(compositing) << ", " << lanes << " lanes";
        EXPECT_LT(LargestDifference(a, skipped), 5e-4f) << tfad::CompositingName(compositing) << ", " << lanes << " lanes";
      }
    }
  }
}

TEST(RayCaster, LightingCoefficientsAreThoseOfTheSettings)
{
  const Scene s = MakeScene({ 32, 32, 32 }, { 1, 1, 1 }, [](auto x, auto, auto) { return x > 16 ? 1000 : 0; });
  const auto  camera = tfad::Camera::Orbit(s.geometry, 60, 20, 0, 1);
  for (bool packets : { false, true })
  {
    auto settings = Small(24);
    settings.rayPackets = packets;
    const auto flat = Render(s, Step(500, 0.5), camera, settings);
    settings.shading = true;
    settings.lighting = { 1, 0, 0, 10 }; // ambient alone: the unshaded colour
    EXPECT_EQ(Render(s, Step(500, 0.5), camera, settings), flat) << "packets " << packets;
    settings.lighting = { 0.5, 0, 0, 10 }; // half of it where the gradient is not flat
    const auto half = Render(s, Step(500, 0.5), camera, settings);
    double     darkest = 1;
    for (std::size_t n = 0; n < flat.size(); n += 4)
    {
      EXPECT_EQ(half[n + 3], flat[n + 3]); // shading leaves opacity alone
      darkest = flat[n] > 0.1f ? std::min(darkest, double(half[n]) / flat[n]) : darkest;
    }
    EXPECT_NEAR(darkest, 0.5, 1e-3) << "packets " << packets; // the slab's face, lit by ambient alone
  }
}

TEST(RayCaster, DisplayColoursAreCompositedAndShadedAsDisplayValuesThenDecodedOnce)
{
  // A slab in front of a denser core: colours that differ along the ray, so that compositing in
  // display values and in linear light give different pixels.
  const Scene s = MakeScene({ 24, 24, 24 }, { 1, 1, 1 }, [](auto x, auto y, auto z) {
    return x > 10 && x < 14 && y > 10 && y < 14 ? 900 : z > 6 ? 300 : 0;
  });
  tfad::TransferFunction linear("layers", { { 200, 0.8, 0.3, 0.2 }, { 900, 0.2, 0.4, 1.0 } }, { { 100, 0 }, { 250, 0.3 }, { 900, 0.9 } });
  tfad::TransferFunction display = linear;
  display.SetDisplayColors(true);
  const auto camera = tfad::Camera::Orbit(s.geometry, 30, 20, 0, 1);
  for (const auto & [packets, shading, compositing] :
       { std::tuple{ false, false, tfad::Compositing::Emission }, std::tuple{ true, false, tfad::Compositing::Emission },
         std::tuple{ false, true, tfad::Compositing::Emission }, std::tuple{ true, true, tfad::Compositing::Emission },
         std::tuple{ false, false, tfad::Compositing::Maximum } })
  {
    auto settings = Small(24);
    settings.rayPackets = packets;
    settings.shading = shading;
    settings.compositing = compositing;
    // The same numbers march alike; only the pixel is decoded, once.
    const auto asLinear = Render(s, linear, camera, settings), asDisplay = Render(s, display, camera, settings);
    std::size_t covered = 0;
    for (std::size_t n = 0; n < asLinear.size(); n += 4)
    {
      for (std::size_t c = 0; c < 3; ++c)
      {
        ASSERT_FLOAT_EQ(asDisplay[n + c], float(tfad::SrgbDecode(asLinear[n + c]))) << "packets " << packets << " shading " << shading;
      }
      ASSERT_EQ(asDisplay[n + 3], asLinear[n + 3]);
      covered += asLinear[n + 3] > 0.1f ? 1 : 0;
    }
    EXPECT_GT(covered, 100u);
  }
}

TEST(RayCaster, MaximumAndMinimumIntensityShowTheTfAtTheExtremeValueOnTheRay)
{
  // Background 100; along the central rays down z a bright box (900) and a dark one (-500).
  const Scene s = MakeScene({ 24, 24, 24 }, { 1, 1, 1 }, [](auto x, auto y, auto z) {
    const bool central = x >= 8 && x <= 15 && y >= 8 && y <= 15;
    return central && z >= 14 && z <= 18 ? 900 : central && z >= 4 && z <= 7 ? -500 : 100;
  });
  // Red rises and blue falls with the value; opacity per mm from 0.2 to 0.8.
  const tfad::TransferFunction tf("ramp", { { -1000, 0, 0, 1 }, { 1000, 1, 0, 0 } }, { { -1000, 0.2 }, { 1000, 0.8 } });
  const auto                   expected = [](double v) {
    const double t = (v + 1000) / 2000, alpha = 0.2 + 0.6 * t;
    return std::array<double, 4>{ t * alpha, 0, (1 - t) * alpha, alpha };
  };
  const auto camera = tfad::Camera::Orbit(s.geometry, 0, 90, 0, 1); // down the z axis
  for (const auto & [compositing, extreme] : { std::pair{ tfad::Compositing::Maximum, 900.0 },
                                               std::pair{ tfad::Compositing::Minimum, -500.0 } })
  {
    auto settings = Small(24);
    settings.compositing = compositing;
    const auto image = Render(s, tf, camera, settings);
    const auto centre = expected(extreme);
    for (std::size_t c = 0; c < 4; ++c)
    {
      EXPECT_NEAR(image[4 * (12 * 24 + 12) + c], centre[c], 1e-5) << tfad::CompositingName(compositing) << " channel " << c;
    }
    // Every ray that meets the volume shows a value between the extremes, none more opaque.
    const double low = expected(std::min(extreme, 100.0))[3], high = expected(std::max(extreme, 100.0))[3];
    std::size_t  hits = 0;
    for (std::size_t n = 3; n < image.size(); n += 4)
    {
      if (image[n] > 0)
      {
        ++hits;
        EXPECT_GE(image[n], low - 1e-5);
        EXPECT_LE(image[n], high + 1e-5);
      }
    }
    EXPECT_GT(hits, 150u);
    // Shading and early termination are effects of emission: a projection ignores them. The
    // cells it skips cannot change a pixel.
    settings.shading = true;
    settings.earlyTermination = 0.5;
    EXPECT_EQ(Render(s, tf, camera, settings), image) << tfad::CompositingName(compositing);
    settings.emptySpaceSkipping = false;
    EXPECT_EQ(Render(s, tf, camera, settings), image) << tfad::CompositingName(compositing);
  }
}

TEST(RayCaster, ACameraTooFarForItsLatticeRendersNothingInsteadOfMarchingForever)
{
  // The scene validations keep cameras within 1e6 mm; a program that builds one itself can go
  // further. From 1e300 mm a ray's lattice points k * step no longer advance with k: the ray
  // is taken as missing the volume (a ctest timeout, not this expectation, catches a hang).
  const Scene      s = MakeScene({ 16, 16, 16 }, { 1, 1, 1 }, [](auto, auto, auto) { return 1000; });
  tfad::Camera     camera = tfad::Camera::Orbit(s.geometry, 0, 0, 0, 1);
  const glm::dvec3 direction = camera.ViewDirection();
  camera.eye = camera.target - 1e300 * direction;
  for (bool packets : { false, true })
  {
    tfad::RenderSettings settings = Small(8);
    settings.rayPackets = packets;
    for (const float value : Render(s, Step(500, 1.0), camera, settings))
    {
      EXPECT_EQ(value, 0.0f);
    }
  }
  // At 1e5 mm (within the validated range) the same volume is there.
  camera.eye = camera.target - 1e5 * direction;
  EXPECT_GT(Render(s, Step(500, 1.0), camera, Small(8))[4 * (4 * 8 + 4) + 3], 0.99f);
}
