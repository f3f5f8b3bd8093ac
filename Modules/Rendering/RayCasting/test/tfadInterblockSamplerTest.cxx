#include "tfadPrerequisite.h"
#include "tfadInterblockSampler.h"
#include "tfadPacketTesting.h"
#include "tfadVolumeRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace
{
using tfad::testing::LargestAlpha;
using tfad::testing::LargestDifference;
using tfad::testing::PacketWidths;

using tfad::Level;
using Field = std::function<double(double, double, double)>;

/** A multiresolution volume of the given size whose block b holds `field` at its own samples
 *  (voxel 16 B + r i per axis) at levels[b]; discarded blocks stand for `standIn`. */
tfad::MultiresolutionVolume
Make(const std::array<std::size_t, 3> & size, const std::vector<Level> & levels, const Field & field,
     std::int16_t standIn = 0)
{
  const tfad::BlockGrid                     grid(size);
  std::vector<tfad::MultiresolutionVolume::Entry> index(grid.BlockCount());
  tfad::MultiresolutionVolume::SamplePool   pool;
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    index[b] = { pool.size(), levels[b], standIn };
    if (levels[b] == Level::Discarded)
    {
      continue;
    }
    const std::size_t         n = tfad::Side(levels[b]), r = 16 / n;
    const auto                c = grid.BlockCoordinates(b);
    std::vector<std::int16_t> samples;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < n; ++i)
        {
          samples.push_back(static_cast<std::int16_t>(std::lround(
            field(double(c[0] * 16 + r * i), double(c[1] * 16 + r * j), double(c[2] * 16 + r * k)))));
        }
    pool.resize(pool.size() + tfad::MultiresolutionVolume::HeldSamples(levels[b]));
    tfad::MultiresolutionVolume::Store(levels[b], samples.data(), pool.data() + index[b].offset);
  }
  tfad::MultiresolutionVolume volume(grid);
  volume.Assign(std::move(index), std::move(pool));
  return volume;
}

/** `count` levels drawn at random, L16 half the time (so that L16 blocks meet each other, with
 *  complete aprons, and every other level, with incomplete ones). */
std::vector<Level>
MixedLevels(std::size_t count, unsigned seed)
{
  std::mt19937                       random(seed);
  std::uniform_int_distribution<int> pick(0, 11);
  std::vector<Level>                 levels(count);
  for (Level & level : levels)
  {
    const int n = pick(random);
    level = n < 6 ? Level::L16 : std::array<Level, 6>{ Level::L8, Level::L4, Level::L2, Level::L1, Level::Discarded, Level::L16 }[n - 6];
  }
  return levels;
}

/** The geometry of a test volume. */
tfad::ImageGeometry
GeometryOf(const std::array<std::size_t, 3> & size, const glm::dvec3 & spacing)
{
  tfad::ImageGeometry geometry;
  geometry.size = size;
  geometry.spacing = spacing;
  return geometry;
}

/** Stored values that are the TF's values (no rescale intercept). */
tfad::StoredValueEncoding
Unscaled()
{
  tfad::StoredValueEncoding encoding;
  encoding.rescaleIntercept = 0;
  return encoding;
}

/** The sampler takes float coordinates, as the ray caster gives them. */
float
At(const tfad::InterblockSampler & sample, double x, double y, double z)
{
  return sample(float(x), float(y), float(z));
}

double
Ramp(double x, double y, double z)
{
  return 100 + 7 * x - 3 * y + 5 * z;
}

/** The largest step between neighbouring samples `h` apart along the segment a -> b. */
double
LargestJump(const tfad::InterblockSampler & sample, const std::array<double, 3> & a, const std::array<double, 3> & b,
            double h)
{
  const double length = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
  const auto   steps = static_cast<std::size_t>(length / h);
  double       largest = 0, previous = At(sample, a[0], a[1], a[2]);
  for (std::size_t s = 1; s <= steps; ++s)
  {
    const double t = double(s) / double(steps);
    const double v = At(sample, a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]));
    EXPECT_TRUE(std::isfinite(v));
    largest = std::max(largest, std::abs(v - previous));
    previous = v;
  }
  return largest;
}
} // namespace

TEST(InterblockSampler, AllBlocksAtL16IsPlainTrilinearInterpolation)
{
  const std::array<std::size_t, 3> size{ 37, 20, 18 };
  const auto                       hash = [](double x, double y, double z) {
    const auto u = [](double v) { return static_cast<std::uint32_t>(v); }; // wraps, as a hash should
    return double((u(x) * 73856093u ^ u(y) * 19349663u ^ u(z) * 83492791u) & 1023u);
  };
  const auto volume = Make(size, std::vector<Level>(3 * 2 * 2, Level::L16), hash);
  const tfad::InterblockSampler sample(volume, size);
  std::mt19937                  random(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 2000; ++n)
  {
    const double x = u(random) * 36, y = u(random) * 19, z = u(random) * 17;
    // Trilinear interpolation of the voxels (x, y, z) lies between.
    const double fx = x - std::floor(x), fy = y - std::floor(y), fz = z - std::floor(z);
    const double x0 = std::floor(x), y0 = std::floor(y), z0 = std::floor(z);
    double       expected = 0;
    for (int c = 0; c < 8; ++c)
    {
      const double w = ((c & 1) ? fx : 1 - fx) * ((c & 2) ? fy : 1 - fy) * ((c & 4) ? fz : 1 - fz);
      expected += w * hash(std::min(x0 + (c & 1), 36.0), std::min(y0 + ((c >> 1) & 1), 19.0), std::min(z0 + ((c >> 2) & 1), 17.0));
    }
    ASSERT_NEAR(At(sample, x, y, z), expected, 1e-3 * (1 + std::abs(expected))) << x << "," << y << "," << z;
  }
}

TEST(InterblockSampler, AnyMixOfLevelsIsTrilinearInterpolationOfTheBlocksValuesAtWholeVoxels)
{
  // With one-voxel ramps the blend is the trilinear interpolation of what each block holds at
  // the voxels of its territory (its samples' interpolation clamped into its box, its one
  // value, its stand-in); L16 blocks with complete aprons read it from one block.
  const std::array<std::size_t, 3> size{ 64, 48, 41 };
  const auto  field = [](double x, double y, double z) { return 500 + 400 * std::sin(0.3 * x + 0.2 * y) * std::cos(0.17 * z) + 3 * x; };
  const auto  levels = MixedLevels(4 * 3 * 3, 11);
  const auto  volume = Make(size, levels, field, -300);
  std::size_t complete = 0, incomplete = 0;
  for (std::size_t b = 0; b < levels.size(); ++b)
  {
    ++(volume.HasCompleteApron(b) ? complete : incomplete);
  }
  ASSERT_GE(complete, 3u);
  const tfad::BlockGrid grid(size);
  const auto            held = [&](std::size_t x, std::size_t y, std::size_t z) {
    const std::size_t block = ((z / 16) * grid.BlockCounts()[1] + y / 16) * grid.BlockCounts()[0] + x / 16;
    const Level       level = levels[block];
    if (level == Level::Discarded)
    {
      return -300.0;
    }
    const std::size_t n = tfad::Side(level), r = 16 / n;
    const std::size_t origin[3] = { x / 16 * 16, y / 16 * 16, z / 16 * 16 };
    double            u[3];
    const std::size_t at[3] = { x, y, z };
    for (int a = 0; a < 3; ++a)
    {
      u[a] = std::min(double(at[a] - origin[a]) / double(r), double(n - 1));
    }
    const auto sample = [&](std::size_t i, std::size_t j, std::size_t k) {
      return double(std::lround(field(double(origin[0] + r * i), double(origin[1] + r * j), double(origin[2] + r * k))));
    };
    const std::size_t i0 = std::min(std::size_t(u[0]), n > 1 ? n - 2 : 0), j0 = std::min(std::size_t(u[1]), n > 1 ? n - 2 : 0),
                      k0 = std::min(std::size_t(u[2]), n > 1 ? n - 2 : 0);
    const std::size_t d = n > 1 ? 1 : 0;
    double            value = 0;
    for (int c = 0; c < 8; ++c)
    {
      const double w = ((c & 1) ? u[0] - double(i0) : 1 - (u[0] - double(i0))) * ((c & 2) ? u[1] - double(j0) : 1 - (u[1] - double(j0))) *
                       ((c & 4) ? u[2] - double(k0) : 1 - (u[2] - double(k0)));
      value += w * sample(i0 + (c & 1) * d, j0 + ((c >> 1) & 1) * d, k0 + ((c >> 2) & 1) * d);
    }
    return value;
  };
  const tfad::InterblockSampler          sample(volume, size);
  std::mt19937                           random(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int>     block(0, 3);
  for (int n = 0; n < 20000; ++n)
  {
    // Half the points in a block's last voxel along one to three axes, where the blocks meet.
    double p[3];
    for (int a = 0; a < 3; ++a)
    {
      const double last = double(size[std::size_t(a)] - 1);
      p[a] = n % 2 ? u(random) * last : std::min(16.0 * block(random) + 15 + u(random), last);
    }
    const double f[3] = { p[0] - std::floor(p[0]), p[1] - std::floor(p[1]), p[2] - std::floor(p[2]) };
    double       expected = 0;
    for (int c = 0; c < 8; ++c)
    {
      const double w = ((c & 1) ? f[0] : 1 - f[0]) * ((c & 2) ? f[1] : 1 - f[1]) * ((c & 4) ? f[2] : 1 - f[2]);
      const auto   corner = [&](int a, int bit) {
        return std::min(std::size_t(std::floor(p[a])) + std::size_t((c >> bit) & 1), size[std::size_t(a)] - 1);
      };
      expected += w * held(corner(0, 0), corner(1, 1), corner(2, 2));
    }
    ASSERT_NEAR(At(sample, p[0], p[1], p[2]), expected, 2e-3 * (1 + std::abs(expected))) << p[0] << "," << p[1] << "," << p[2];
  }
}

TEST(InterblockSampler, InsideABlocksBoxItIsThatBlocksTrilinearThenItHoldsUpToTheOneVoxelRamp)
{
  // Two blocks along x at L4 and L2 of a linear field: inside the L4 box (x <= 12; y and z
  // within both boxes, [0, 8]) the field is reproduced; beyond the last L4 sample the value
  // holds up to the block's last voxel (15), then ramps in one voxel to the L2 block's first
  // sample (16), as the trilinear interpolation of the expanded blocks does.
  const std::array<std::size_t, 3> size{ 32, 16, 16 };
  const auto                       volume = Make(size, { Level::L4, Level::L2 }, Ramp);
  const tfad::InterblockSampler    sample(volume, size);
  for (double x = 0; x <= 12; x += 0.37)
  {
    EXPECT_NEAR(At(sample, x, 5.5, 6.25), Ramp(x, 5.5, 6.25), 0.51) << x; // samples are rounded to integers
  }
  const float last = At(sample, 12, 5.5, 6.25), first = At(sample, 16, 5.5, 6.25);
  for (double x = 12; x <= 15; x += 0.25)
  {
    ASSERT_FLOAT_EQ(At(sample, x, 5.5, 6.25), last) << x;
  }
  EXPECT_FLOAT_EQ(At(sample, 15.25, 5.5, 6.25), last + 0.25f * (first - last));
  EXPECT_NEAR(first, Ramp(16, 5.5, 6.25), 0.51);
  // Past the last L2 sample (voxel 24) the value holds: clamped into the box.
  EXPECT_FLOAT_EQ(At(sample, 28, 0, 0), At(sample, 24, 0, 0));
}

TEST(InterblockSampler, AFineNeighboursValuesDoNotReachIntoACoarseBlock)
{
  // An L2 block of soft tissue (100) before an L16 block of bone (2000), and the same with
  // the bone below on y and z too: up to its last voxel the L2 block is its own value, so a
  // TF that shows only bone shows nothing of it (a ramp over the whole gap between the
  // boxes, 8 voxels, made bone-like values 7 voxels deep into it).
  const std::array<std::size_t, 3> size{ 32, 32, 32 };
  const auto field = [](double x, double y, double z) { return x < 16 && y < 16 && z < 16 ? 100.0 : 2000.0; };
  std::vector<Level> levels(8, Level::L16);
  levels[0] = Level::L2;
  const auto                    volume = Make(size, levels, field);
  const tfad::InterblockSampler sample(volume, size);
  for (double x = 0; x <= 15; x += 0.5)
    for (double y = 0; y <= 15; y += 1.5)
      for (double z = 0; z <= 15; z += 2.5)
      {
        ASSERT_FLOAT_EQ(At(sample, x, y, z), 100.0f) << x << "," << y << "," << z;
      }
  EXPECT_FLOAT_EQ(At(sample, 15.5, 3, 3), 1050.0f);
  EXPECT_FLOAT_EQ(At(sample, 15.5, 15.5, 15.5), 0.125f * 100 + 0.875f * 2000);
}

TEST(InterblockSampler, TheJumpAcrossABorderVanishesForEveryPairOfLevels)
{
  const std::array<std::size_t, 3> size{ 32, 16, 16 };
  const auto field = [](double x, double y, double z) { return 1000 + 400 * std::sin(0.3 * x + 0.2 * y) * std::cos(0.25 * z); };
  const std::vector<std::pair<Level, Level>> pairs{
    { Level::L16, Level::L1 }, { Level::L1, Level::L16 }, { Level::L8, Level::L2 }, { Level::L2, Level::L8 },
    { Level::L16, Level::Discarded }, { Level::Discarded, Level::L4 }, { Level::L1, Level::L1 }
  };
  for (const auto & [a, b] : pairs)
  {
    const auto                    volume = Make(size, { a, b }, field, 500);
    const tfad::InterblockSampler sample(volume, size);
    // A slanted segment through the border region; halving the step halves the largest jump.
    const std::array<double, 3> from{ 6, 2.5, 3 }, to{ 27, 13, 11.5 };
    const double coarse = LargestJump(sample, from, to, 1e-2), fine = LargestJump(sample, from, to, 1e-3);
    EXPECT_LT(fine, 0.2 * coarse + 1e-6) << tfad::LevelName(a) << "|" << tfad::LevelName(b);
    EXPECT_LT(fine, 1.0) << tfad::LevelName(a) << "|" << tfad::LevelName(b);
  }
}

TEST(InterblockSampler, ACornerOfEightDifferentLevelsIsContinuous)
{
  const std::array<std::size_t, 3> size{ 32, 32, 32 };
  const std::vector<Level>         levels{ Level::L16, Level::L1, Level::L8, Level::L2,
                                   Level::Discarded, Level::L4, Level::L16, Level::L8 };
  const auto field = [](double x, double y, double z) { return 800 + 10 * x + 6 * y - 4 * z + 50 * std::sin(0.4 * x * y / 16); };
  const auto                    volume = Make(size, levels, field, 300);
  const tfad::InterblockSampler sample(volume, size);
  // Segments through the common corner at (16, 16, 16) and along its edges.
  const std::vector<std::pair<std::array<double, 3>, std::array<double, 3>>> segments{
    { { 8, 8, 8 }, { 24, 24, 24 } }, { { 24, 8, 8 }, { 8, 24, 24 } }, { { 16, 10, 16 }, { 16, 22, 16 } },
    { { 12, 15.99, 20 }, { 20, 16.01, 12 } }, { { 15.5, 15.5, 0 }, { 15.5, 15.5, 31 } }
  };
  for (const auto & [from, to] : segments)
  {
    const double coarse = LargestJump(sample, from, to, 1e-2), fine = LargestJump(sample, from, to, 1e-3);
    EXPECT_LT(fine, 0.2 * coarse + 1e-6);
    EXPECT_LT(fine, 2.0);
  }
}

TEST(InterblockSampler, ADiscardedBlockHoldsItsStandInBeyondTheGapOfItsNeighbour)
{
  // L16 bone-like values beside a discarded block of air: the blend ends one voxel into it.
  const std::array<std::size_t, 3> size{ 32, 16, 16 };
  const auto volume = Make(size, { Level::L16, Level::Discarded }, [](double, double, double) { return 2000.0; }, -1000);
  const tfad::InterblockSampler sample(volume, size);
  EXPECT_FLOAT_EQ(At(sample, 15, 8, 8), 2000.0f);
  EXPECT_FLOAT_EQ(At(sample, 15.5, 8, 8), 500.0f);
  for (double x = 16; x < 32; x += 0.25)
  {
    ASSERT_FLOAT_EQ(At(sample, x, 8.3, 2.7), -1000.0f) << x;
  }
}

TEST(InterblockSampler, AnL1BlockIsConstantOverTheWholeBlockAsItsExpandedReconstruction)
{
  // An L1 block of 500 before an L16 block of 2000: 500 up to its last voxel, then the
  // one-voxel ramp, as the expanded volume has it (not a 16-voxel ramp from its one sample).
  const std::array<std::size_t, 3> size{ 32, 16, 16 };
  const auto volume = Make(size, { Level::L1, Level::L16 }, [](double x, double, double) { return x < 16 ? 500.0 : 2000.0; });
  const tfad::InterblockSampler sample(volume, size);
  for (double x = 0; x <= 15; x += 0.25)
  {
    ASSERT_FLOAT_EQ(At(sample, x, 8.3, 2.7), 500.0f) << x;
  }
  EXPECT_FLOAT_EQ(At(sample, 15.5, 8.3, 2.7), 1250.0f);
  EXPECT_FLOAT_EQ(At(sample, 16, 8.3, 2.7), 2000.0f);
  EXPECT_EQ(sample.Spacing(0), 1u);
}

TEST(AdaptiveSampling, CoarseBlocksTakeFewerSamplesAndTheOpticalDepthStaysExact)
{
  // A constant value at L4 everywhere: constant extinction, so any segmentation of the ray
  // gives the same opacity, exactly 1 - exp(-tau L). One ray at a time and in packets.
  const std::array<std::size_t, 3> size{ 64, 64, 64 };
  const auto volume = Make(size, std::vector<Level>(64, Level::L4), [](double, double, double) { return 200.0; });
  const tfad::ImageGeometry geometry = GeometryOf(size, { 1, 1, 1 });
  const tfad::TransferFunction tf("grey", { { 0, 1, 1, 1 } }, { { 0, 0.02 }, { 1000, 0.02 } });
  tfad::StoredValueEncoding identity = Unscaled();
  identity.bitsStored = 16;
  identity.isSigned = true;
  const tfad::Camera camera = tfad::Camera::Orbit(geometry, 0, 0, 0, 1.5); // axis-parallel rays
  const double tau = -std::log(1 - 0.02);
  const std::size_t centre = 4 * (12 * 24 + 12);
  for (const bool packets : { false, true })
  {
    tfad::RenderSettings settings;
    settings.width = settings.height = 24;
    settings.step = 0.5;
    settings.earlyTermination = 1;
    settings.emptySpaceSkipping = false;
    settings.rayPackets = packets;
    std::vector<std::vector<float>> images;
    std::vector<std::uint64_t>      samples;
    for (const bool adaptive : { false, true })
    {
      settings.adaptiveSampling = adaptive;
      const tfad::VolumeRenderer renderer(volume, geometry, tf, identity, settings);
      images.push_back(renderer.Render(camera).pixels);
      samples.push_back(renderer.Caster().Samples());
      // Adaptive, every sample is counted in its block's spacing, 4 voxels; fixed, none is.
      const tfad::RayCaster::SpacingCounts expected{ 0, 0, adaptive ? samples.back() : 0, 0, 0 };
      EXPECT_EQ(renderer.Caster().SamplesBySpacing(), expected) << (adaptive ? "adaptive" : "fixed") << ", packets " << packets;
    }
    // 64 voxels of depth: 128 samples a ray fixed, at L4 every 4th lattice point plus those past faces.
    EXPECT_LT(double(samples[1]), 0.35 * double(samples[0])) << "packets " << packets;
    EXPECT_NEAR(images[0][centre + 3], 1 - std::exp(-tau * 64), 1e-5) << "packets " << packets;
    for (std::size_t n = 0; n < images[0].size(); ++n)
    {
      ASSERT_NEAR(images[1][n], images[0][n], 2e-5) << n << ", packets " << packets;
    }
  }
}

TEST(InterblockRendering, HardCasesStayFinite)
{
  // L16 beside L1 beside discarded, anisotropic voxels, opacity 1 per mm; cameras inside the
  // volume, along an axis and grazing a block face.
  const std::array<std::size_t, 3> size{ 48, 32, 16 };
  std::vector<Level>               levels{ Level::L16, Level::L1, Level::Discarded, Level::L8, Level::L2, Level::L16 };
  const auto volume = Make(size, levels, [](double x, double y, double z) { return 40 * x + 20 * y + 10 * z; }, 0);
  const tfad::ImageGeometry geometry = GeometryOf(size, { 0.3, 0.3, 7.0 });
  const tfad::TransferFunction tf("opaque", { { 0, 1, 0.5, 0.2 } }, { { 0, 0 }, { 500, 1 } });
  const tfad::StoredValueEncoding identity = Unscaled();
  tfad::RenderSettings settings;
  settings.width = settings.height = 32;
  settings.step = 0.05;
  for (const bool adaptive : { true, false })
  {
    settings.adaptiveSampling = adaptive;
    const tfad::VolumeRenderer renderer(volume, geometry, tf, identity, settings);
    tfad::Camera inside;
    inside.eye = geometry.PhysicalPoint(20, 10, 8);
    inside.target = geometry.PhysicalPoint(40, 30, 8);
    inside.up = { 0, 0, 1 };
    inside.projection = tfad::Camera::Projection::Perspective;
    tfad::Camera grazing = tfad::Camera::Orbit(geometry, 0, 0, 0, 1);
    grazing.eye = geometry.PhysicalPoint(15.5, -100, 7.5); // rays along y in the plane of block faces
    grazing.target = geometry.PhysicalPoint(15.5, 10, 7.5);
    for (const tfad::Camera & camera : { inside, grazing, tfad::Camera::Orbit(geometry, 90, 0, 0, 1),
                                         tfad::Camera::Orbit(geometry, 33, 71, 12, 2) })
    {
      const tfad::RgbaImage image = renderer.Render(camera);
      float                 densest = 0;
      for (std::size_t n = 0; n < image.pixels.size(); ++n)
      {
        ASSERT_TRUE(std::isfinite(image.pixels[n]) && image.pixels[n] >= 0 && image.pixels[n] <= 1.0001f) << n;
        densest = n % 4 == 3 ? std::max(densest, image.pixels[n]) : densest;
      }
      EXPECT_GT(densest, 0.9f); // every view meets the opaque values
    }
  }
}

TEST(InterblockRendering, ABlockBeforeAnotherSeesOnlyItsFirstFaceInTheEmptySpaceMap)
{
  // Along x: two L1 blocks of nothing, an L16 block that is nothing on its first voxel plane
  // (x = 32) and opaque behind it, an L1 block of nothing. The L1 block before the L16 one
  // blends into it over its last voxel, where only that first plane reaches: its cells are
  // empty, so a ray from that side crosses the first 32 voxels in one macro-cell's jump. Its
  // last cell would not be empty with the whole L16 block's range (at least 16 more samples a
  // ray at this step); from the other side the ray crosses the last block and stops in the
  // opaque part, whatever the map says of the first blocks.
  const std::array<std::size_t, 3> size{ 64, 32, 32 };
  std::vector<Level>               levels(4 * 2 * 2, Level::L1);
  for (std::size_t b = 2; b < levels.size(); b += 4)
  {
    levels[b] = Level::L16;
  }
  const auto volume = Make(size, levels, [](double x, double, double) { return x > 32 && x < 48 ? 1000 : 0; }, 0);
  const tfad::ImageGeometry geometry = GeometryOf(size, { 1, 1, 1 });
  const tfad::TransferFunction tf("step", { { 0, 1, 0.5, 0.2 } }, { { 0, 0 }, { 450, 0 }, { 550, 1 } });
  const tfad::StoredValueEncoding identity = Unscaled();
  tfad::RenderSettings settings;
  settings.width = settings.height = 16;
  settings.step = 0.5;
  for (const bool packets : { false, true })
  {
    settings.rayPackets = packets;
    for (const double azimuth : { 90.0, 270.0 })
    {
      const tfad::VolumeRenderer renderer(volume, geometry, tf, identity, settings);
      const auto                 image = renderer.Render(tfad::Camera::Orbit(geometry, azimuth, 0, 0, 2)).pixels;
      EXPECT_GT(image[4 * (8 * 16 + 8) + 3], 0.9f); // the ray meets the opaque block
      // Measured 4.6 samples a ray from the first blocks' side (19.9 with the L16 block's whole
      // range in the last cell before it), 6.1 from the other.
      EXPECT_LE(renderer.Caster().Samples(), 16u * 16u * 8u) << "azimuth " << azimuth << " packets " << packets;
    }
  }
}

namespace
{
struct Frame
{
  std::vector<float> pixels;
  std::uint64_t      samples = 0;
};

/** The image and the samples it took, without and with empty-space skipping. */
std::pair<Frame, Frame>
WithoutAndWithSkipping(const tfad::MultiresolutionVolume & volume, const tfad::ImageGeometry & geometry,
                       const tfad::TransferFunction & tf, tfad::RenderSettings settings, const tfad::Camera & camera)
{
  Frame frames[2];
  for (const bool skipping : { false, true })
  {
    settings.emptySpaceSkipping = skipping;
    const tfad::VolumeRenderer renderer(volume, geometry, tf, Unscaled(), settings);
    frames[skipping].pixels = renderer.Render(camera).pixels;
    frames[skipping].samples = renderer.Caster().Samples();
  }
  return { frames[0], frames[1] };
}
} // namespace

TEST(InterblockRendering, AnOctantWithoutTissueIsEmptySpaceInABlockWithTissue)
{
  // One L16 block opaque in its first octant only (x, y, z < 8). Rays down z through the other
  // octants cross empty cells: the block's range holds the opaque value, its octants' do not.
  const std::array<std::size_t, 3> size{ 16, 16, 64 };
  const auto volume = Make(size, std::vector<Level>(4, Level::L16),
                           [](double x, double y, double z) { return x < 8 && y < 8 && z < 8 ? 1000 : 0; });
  const tfad::ImageGeometry geometry = GeometryOf(size, { 1, 1, 1 });
  const tfad::TransferFunction tf("step", { { 0, 1, 0.5, 0.2 } }, { { 0, 0 }, { 450, 0 }, { 550, 1 } });
  tfad::RenderSettings settings;
  settings.width = settings.height = 16;
  settings.step = 0.5;
  const tfad::Camera camera = tfad::Camera::Orbit(geometry, 0, -90, 0, 1); // up the z axis, from below
  for (const bool packets : { false, true })
  {
    settings.rayPackets = packets;
    const auto [without, with] = WithoutAndWithSkipping(volume, geometry, tf, settings, camera);
    EXPECT_EQ(with.pixels, without.pixels) << "packets " << packets;
    // 128 lattice points a ray without skipping; the rays that miss the octant (three quarters)
    // now cross 64 voxels of empty cells and macro-cells in a few jumps.
    EXPECT_LT(double(with.samples), 0.35 * double(without.samples)) << "packets " << packets;
  }
}

TEST(InterblockRendering, ProjectionsSkipOnlyCellsThatCannotChangeThePixel)
{
  // Mixed levels over noise, a bright ball and a dark slab; transparent between them. A maximum
  // (minimum) projection crosses cells whose values cannot pass the extreme found so far, or
  // pass it only through transparent values, unsampled: the same pixels, fewer samples; one ray
  // at a time, and in packets, where the cells are crossed when no running lane's cell can
  // change its pixel (the images of one ray at a time within float positions' rounding).
  const std::array<std::size_t, 3> size{ 64, 48, 40 };
  const auto volume = Make(size, MixedLevels(4 * 3 * 3, 5), [](double x, double y, double z) {
    const double ball = (x - 40) * (x - 40) + (y - 20) * (y - 20) + (z - 20) * (z - 20) < 64 ? 900 : 0;
    const double slab = z > 30 && z < 34 ? -400 : 0;
    return 100 + ball + slab + 40 * std::sin(1.7 * x + 2.3 * y + 0.9 * z);
  });
  const tfad::ImageGeometry geometry = GeometryOf(size, { 0.7, 0.7, 1.5 });
  const tfad::TransferFunction tf("two-sided", { { -1000, 0, 0, 1 }, { 1000, 1, 0, 0 } },
                                  { { -1000, 0.8 }, { -200, 0.2 }, { -199, 0 }, { 299, 0 }, { 300, 0.2 }, { 1000, 0.8 } });
  tfad::RenderSettings settings;
  settings.width = settings.height = 32;
  settings.step = 0.4;
  for (const auto compositing : { tfad::Compositing::Maximum, tfad::Compositing::Minimum })
  {
    settings.compositing = compositing;
    for (const double azimuth : { 0.0, 90.0, 37.0 })
    {
      const tfad::Camera camera = tfad::Camera::Orbit(geometry, azimuth, 20, 0, 1);
      std::vector<float> oneRay;
      for (const unsigned lanes : { 0u, 8u, 16u })
      {
        settings.rayPackets = lanes > 0;
        settings.packetLanes = lanes;
        const auto [without, with] = WithoutAndWithSkipping(volume, geometry, tf, settings, camera);
        const std::string what = std::string(tfad::CompositingName(compositing)) + " azimuth " + std::to_string(azimuth) +
                                 ", " + std::to_string(lanes) + " lanes";
        EXPECT_EQ(with.pixels, without.pixels) << what;
        // Packets of 4 x 2 and 4 x 4 rays over 32 x 32 pixels: a packet crosses a cell when
        // all its lanes may, less often than one ray.
        EXPECT_LT(double(with.samples), (lanes == 0 ? 0.6 : lanes == 8 ? 0.65 : 0.7) * double(without.samples)) << what;
        EXPECT_LT(LargestDifference(oneRay.empty() ? with.pixels : oneRay, with.pixels), 5e-4f) << what;
        oneRay = oneRay.empty() ? with.pixels : oneRay;
        std::size_t shown = 0;
        for (std::size_t n = 3; n < without.pixels.size(); n += 4)
        {
          shown += without.pixels[n] > 0 ? 1 : 0;
        }
        EXPECT_GT(shown, 20u) << what; // the ball in the maximum, the slab in the minimum
      }
    }
  }
}

TEST(InterblockRendering, HalvingTheStepConvergesMonotonically)
{
  // Mixed levels, discarded blocks included, a TF with a sharp edge; each halving of the step,
  // from about a voxel down, brings the image closer to a converged render (1/64 of the
  // coarsest step), both ways of sampling.
  const std::array<std::size_t, 3> size{ 48, 48, 32 };
  std::vector<Level>               levels(3 * 3 * 2);
  for (std::size_t b = 0; b < levels.size(); ++b)
  {
    levels[b] = std::array<Level, 6>{ Level::L16, Level::L4, Level::L1, Level::L8, Level::Discarded, Level::L2 }[b % 6];
  }
  const auto volume = Make(size, levels, [](double x, double y, double z) {
    return 600 + 400 * std::sin(0.21 * x) * std::cos(0.17 * y) + 8 * z;
  }, 100);
  const tfad::ImageGeometry geometry = GeometryOf(size, { 0.8, 0.8, 1.5 });
  const tfad::TransferFunction tf("edge", { { 0, 0.2, 0.4, 0.9 }, { 800, 1, 0.8, 0.3 } },
                                  { { 0, 0 }, { 650, 0 }, { 700, 0.4 }, { 1100, 0.6 } });
  const tfad::StoredValueEncoding identity = Unscaled();
  const tfad::Camera camera = tfad::Camera::Orbit(geometry, 35, 20, 0, 1.2);
  for (const bool adaptive : { true, false })
  {
    tfad::RenderSettings settings;
    settings.width = settings.height = 48;
    settings.adaptiveSampling = adaptive;
    settings.earlyTermination = 1;
    const auto render = [&](double step) {
      settings.step = step;
      return tfad::VolumeRenderer(volume, geometry, tf, identity, settings).Render(camera);
    };
    const tfad::RgbaImage converged = render(1.0 / 64);
    double                previous = std::numeric_limits<double>::infinity();
    for (const double step : { 1.0, 0.5, 0.25, 0.125 })
    {
      const tfad::RgbaImage image = render(step);
      double                squares = 0;
      for (std::size_t n = 0; n < image.pixels.size(); ++n)
      {
        ASSERT_TRUE(std::isfinite(image.pixels[n]));
        squares += (image.pixels[n] - converged.pixels[n]) * (image.pixels[n] - converged.pixels[n]);
      }
      const double rms = std::sqrt(squares / double(image.pixels.size()));
      EXPECT_LT(rms, 0.8 * previous) << "step " << step << (adaptive ? " adaptive" : " fixed");
      previous = rms;
    }
    EXPECT_LT(previous, 0.01) << (adaptive ? "adaptive" : "fixed");
    EXPECT_GT(previous, 0.0);
  }
}

TEST(InterblockRendering, RayPacketsRenderTheSameImageAsOneRayAtATime)
{
  if (tfad::RayCaster::PacketLanes() == 0)
  {
    TFAD_PREREQUISITE_MISSING("this CPU has no AVX2: packets are not used");
  }
  // Every level beside every other, discarded blocks, an L1 block last in the pool (its one
  // sample is the pool's last), random mixes where L16 blocks with complete aprons border
  // coarse ones (a neighbour's apron read into a blend shows here at 97^2, not at 59^2), and a
  // volume of discarded blocks only (an empty pool); in packets of eight and, where the CPU has
  // AVX-512, sixteen rays, which give the same image as eight.
  const std::array<std::size_t, 3> size{ 45, 38, 29 };
  const auto field = [](double x, double y, double z) { return 600 + 450 * std::sin(0.23 * x) * std::cos(0.19 * y + 0.1 * z); };
  std::vector<Level> mixed(3 * 3 * 2);
  for (std::size_t b = 0; b < mixed.size(); ++b)
  {
    mixed[b] = std::array<Level, 6>{ Level::L16, Level::L2, Level::Discarded, Level::L8, Level::L4, Level::L1 }[b % 6];
  }
  const tfad::TransferFunction tf("edge", { { 0, 0.2, 0.4, 0.9 }, { 800, 1, 0.8, 0.3 } },
                                  { { 0, 0 }, { 450, 0 }, { 600, 0.3 }, { 1100, 0.7 } });
  const tfad::StoredValueEncoding identity = Unscaled();
  const tfad::ImageGeometry geometry = GeometryOf(size, { 0.7, 0.7, 1.1 });
  for (const auto & levels : { mixed, MixedLevels(mixed.size(), 2), MixedLevels(mixed.size(), 3), MixedLevels(mixed.size(), 4), std::vector<Level>(mixed.size(), Level::Discarded) })
  {
    const auto volume = Make(size, levels, field, 700);
    for (const auto & [camera, shaded] : { std::pair{ tfad::Camera::Orbit(geometry, 0, 0, 0, 1), false },
                                           std::pair{ tfad::Camera::Orbit(geometry, 90, 0, 0, 1.3), false },
                                           std::pair{ tfad::Camera::Orbit(geometry, 37, 24, 5, 1.1), true } })
    {
      std::uint64_t fixedSamples = 0;
      for (const bool adaptive : { false, true })
      {
        tfad::RenderSettings one;
        one.shading = shaded;
        one.width = one.height = 97;
        one.step = 0.41;
        one.rayPackets = false;
        one.adaptiveSampling = adaptive;
        const tfad::VolumeRenderer byRay(volume, geometry, tf, identity, one);
        const auto                 a = byRay.Render(camera).pixels;
        const std::string what = std::string(levels[0] == Level::Discarded ? "all discarded" : "mixed") +
                                 (adaptive ? ", adaptive" : ", fixed") + (shaded ? ", shaded" : "");
        EXPECT_GT(LargestAlpha(a), 0.3f) << what; // the stand-in 700 is opaque: every view shows something
        std::vector<float> eight;
        for (const unsigned lanes : PacketWidths())
        {
          tfad::RenderSettings packets = one;
          packets.rayPackets = true;
          packets.packetLanes = lanes;
          const tfad::VolumeRenderer byPacket(volume, geometry, tf, identity, packets);
          const auto                 b = byPacket.Render(camera).pixels;
          // Shaded, the specular's 40th power of the gradient's angle magnifies float rounding.
          EXPECT_LT(LargestDifference(a, b), shaded ? 2e-3f : 5e-4f) << what << ", " << lanes << " lanes";
          EXPECT_LE(LargestDifference(eight.empty() ? b : eight, b), 1e-6f) << what << ", " << lanes << " lanes against 8";
          eight = eight.empty() ? b : eight;
          // Adaptive, coarse blocks take fewer samples, the packets' lanes the same lattice
          // points as one ray (to a point where a float position and a double one fall on either
          // side of a face).
          if (adaptive && levels[0] != Level::Discarded)
          {
            EXPECT_LT(byPacket.Caster().Samples(), fixedSamples) << what;
            EXPECT_NEAR(double(byPacket.Caster().Samples()), double(byRay.Caster().Samples()),
                        1e-3 * double(byRay.Caster().Samples()))
              << what << ", " << lanes << " lanes";
          }
        }
        fixedSamples = byRay.Caster().Samples();
      }
    }
  }
}

