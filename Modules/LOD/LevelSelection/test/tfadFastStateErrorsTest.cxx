// Fast's significance from the state errors (BlockMetadata::stateErrors, docs/Lod.md "Fast's
// meta-data"): the errors are those of the states a reader decodes, and they tell apart blocks
// whose histograms are the same.
#include "tfadByteSource.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"
#include "tfadSignificance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace
{
/** Stored = HU; transparent below `edge`, opaque and white from `edge` + 1 on. */
tfad::TransferFunctionContent
StepContent(int edge)
{
  tfad::StoredValueEncoding identity;
  identity.rescaleIntercept = 0;
  const tfad::TransferFunction tf("step", { { 0, 1, 1, 1 } }, { { double(edge), 0 }, { double(edge) + 1, 0.5 } });
  return tfad::TransferFunctionContent(tf, identity, -1024, 3071);
}

/** A volume of nx x 16 x 16 voxels, value(x, y, z), its exact meta-data and a reader of it. */
struct Described
{
  std::vector<tfad::BlockMetadata>     metadata;
  std::unique_ptr<tfad::SidecarReader> reader;
};

Described
Describe(std::size_t nx, const std::function<int(std::size_t, std::size_t, std::size_t)> & value)
{
  std::vector<std::int16_t> voxels;
  for (std::size_t z = 0; z < 16; ++z)
    for (std::size_t y = 0; y < 16; ++y)
      for (std::size_t x = 0; x < nx; ++x)
        voxels.push_back(static_cast<std::int16_t>(value(x, y, z)));
  tfad::VolumeDescription volume;
  volume.geometry.size = { nx, 16, 16 };
  const tfad::CompressionOptions options;
  std::vector<std::uint8_t>      bytes;
  tfad::CompressVolumeToMemory(voxels.data(), volume, options, bytes);
  return { tfad::DescribeBlocksExactly(voxels.data(), volume, options),
           std::make_unique<tfad::SidecarReader>(tfad::MakeMemorySource(std::move(bytes), "memory")) };
}

/** HQ's significance of a block without neighbours, from the states the reader decodes. */
tfad::Significance
HighQualityOf(const Described & d, std::size_t block, const tfad::TransferFunctionContent & content)
{
  tfad::BlockStates states;
  d.reader->DecodeBlockStates(block, states);
  return tfad::HighQualitySignificance(states, d.reader->Grid().ValidExtent(block), content);
}

constexpr std::size_t kL2 = 1, kL8 = tfad::StateIndex({ tfad::Level::L8, tfad::kExactPrecision });
} // namespace

TEST(StateErrors, AreThoseOfTheStatesAReaderDecodes)
{
  // A noisy ramp with a bright ball; the second block is partial (4 voxels along x).
  const Described d = Describe(20, [](std::size_t x, std::size_t y, std::size_t z) {
    const double r2 = std::pow(double(x) - 7, 2) + std::pow(double(y) - 8, 2) + std::pow(double(z) - 6, 2);
    return int(10 * x + 5 * z + (x * 37 + y * 11 + z * 5) % 23) + (r2 < 20 ? 900 : 0);
  });
  for (std::size_t b = 0; b < 2; ++b)
  {
    const tfad::BlockMetadata & m = d.metadata[b];
    ASSERT_TRUE(m.hasStateErrors);
    tfad::BlockStates states;
    d.reader->DecodeBlockStates(b, states);
    const auto  valid = d.reader->Grid().ValidExtent(b);
    const int   width = m.segments[0].high - m.segments[0].low + 1;
    const auto  groupOf = [&](int value) { return tfad::BlockMetadata::ErrorGroupOf(std::size_t((value - m.minimum) / width)); };
    // Per state and group: count, sum and sum of squares of the errors.
    std::array<std::array<std::array<double, 3>, tfad::BlockMetadata::kErrorGroups>, tfad::kFullState> sums{};
    std::array<double, tfad::BlockMetadata::kSegments> centroid{};
    for (std::size_t z = 0; z < valid[2]; ++z)
      for (std::size_t y = 0; y < valid[1]; ++y)
        for (std::size_t x = 0; x < valid[0]; ++x)
        {
          const std::size_t n = (z * 16 + y) * 16 + x;
          const int         exact = states[tfad::kFullState][n];
          centroid[std::size_t((exact - m.minimum) / width)] += exact;
          for (std::size_t s = 1; s < tfad::kFullState; ++s)
          {
            auto &       group = sums[s][groupOf(exact)];
            const double e = double(states[s][n]) - exact;
            group[0] += 1;
            group[1] += e;
            group[2] += e * e;
          }
        }
    for (std::size_t k = 0; k < m.segmentCount; ++k)
    {
      if (m.segments[k].count > 0)
      {
        EXPECT_NEAR(m.centroids[k], centroid[k] / m.segments[k].count, 1e-3) << "block " << b << " bin " << k;
      }
    }
    for (std::size_t s = 1; s < tfad::kFullState; ++s)
      for (std::size_t g = 0; g < tfad::BlockMetadata::kErrorGroups; ++g)
      {
        const auto & own = sums[s][g];
        if (own[0] == 0)
        {
          continue;
        }
        // The mean a state is given: its own at the levels, L8's for (L8, p), 0 for (L16, p).
        const tfad::Level level = tfad::kReadStates[s].level;
        const double      given = level == tfad::Level::L16 ? 0.0 : (level == tfad::Level::L8 ? sums[kL8][g][1] : own[1]) / own[0];
        const double      spread = std::sqrt(own[2] / own[0] - 2 * given * own[1] / own[0] + given * given);
        EXPECT_NEAR(m.stateErrors[s - 1].mean[g], given, 1e-3) << "block " << b << " state " << s << " group " << g;
        EXPECT_NEAR(m.stateErrors[s - 1].spread[g], spread, 1e-3) << "block " << b << " state " << s << " group " << g;
      }
  }
}

TEST(FastSignificance, TellsAThinStructureFromACompactOneOfTheSameHistogram)
{
  // 64 bright voxels in each block: four thin lines along x in the first, a 4^3 cube in the
  // second. The histograms are the same; blurring spreads the lines far more.
  const Described d = Describe(32, [](std::size_t x, std::size_t y, std::size_t z) {
    const bool lines = x < 16 && (y == 3 || y == 11) && (z == 3 || z == 11);
    const bool cube = x >= 22 && x < 26 && y >= 6 && y < 10 && z >= 6 && z < 10;
    return lines || cube ? 1000 : 0;
  });
  ASSERT_EQ(d.metadata[0].segments[d.metadata[0].segmentCount - 1].count, 64u);
  ASSERT_EQ(d.metadata[1].segments[d.metadata[1].segmentCount - 1].count, 64u);
  const auto content = StepContent(500);
  const auto fastLines = tfad::FastSignificance(d.metadata[0], content), fastCube = tfad::FastSignificance(d.metadata[1], content);
  const auto hqLines = HighQualityOf(d, 0, content), hqCube = HighQualityOf(d, 1, content);
  // HQ: 4868 against 989 at L8 exact; Fast 5000 against 2500 (the cube's few large errors
  // spread over its group as one spread).
  EXPECT_GT(hqLines[kL8], 4 * hqCube[kL8]);
  EXPECT_GT(fastLines[kL8], 1.9 * fastCube[kL8]);
  EXPECT_NEAR(fastLines[kL8] / hqLines[kL8], 1.0, 0.1);
}

TEST(FastSignificance, TellsNoiseFromASmoothRamp)
{
  // A ramp along x in both blocks, with noise of +-20 in the first.
  const Described d = Describe(32, [](std::size_t x, std::size_t y, std::size_t z) {
    const int noise = x < 16 ? int((x * 7919 + y * 104729 + z * 1299709) % 41) - 20 : 0;
    return int(40 * (x % 16)) + noise;
  });
  tfad::StoredValueEncoding identity;
  identity.rescaleIntercept = 0;
  const tfad::TransferFunction        ramp("ramp", { { 0, 1, 1, 1 } }, { { 0, 0 }, { 700, 0.5 } });
  const tfad::TransferFunctionContent content(ramp, identity, -1024, 3071);
  const auto fastNoisy = tfad::FastSignificance(d.metadata[0], content), fastSmooth = tfad::FastSignificance(d.metadata[1], content);
  const auto hqNoisy = HighQualityOf(d, 0, content), hqSmooth = HighQualityOf(d, 1, content);
  const std::size_t l16p1 = tfad::StateIndex({ tfad::Level::L16, 1 });
  // HQ: 4857 against 577 at L8 exact, 1219 against 52 at (L16, 1); Fast 6014 against 997, and
  // 1178 against 56.
  EXPECT_GT(hqNoisy[kL8], 8 * hqSmooth[kL8]);
  EXPECT_GT(fastNoisy[kL8], 5 * fastSmooth[kL8]);
  EXPECT_GT(fastNoisy[l16p1], 15 * fastSmooth[l16p1]);
  EXPECT_NEAR(fastNoisy[l16p1] / hqNoisy[l16p1], 1.0, 0.1);
}

TEST(FastSignificance, SeesAFewVoxelsBeyondATfEdgeInsideABin)
{
  // Most of the block near 0, a bin of 300 voxels near 1060 of which 20 lie above the TF's edge
  // at 1140: the bin's centroid lies far below the edge, yet L1 (the average) loses those 20.
  const Described d = Describe(16, [](std::size_t x, std::size_t y, std::size_t z) {
    const std::size_t n = (z * 16 + y) * 16 + x;
    return n < 20 ? 1150 : n < 300 ? 1060 : int(n % 17);
  });
  const auto content = StepContent(1140);
  const auto fast = tfad::FastSignificance(d.metadata[0], content);
  const auto hq = HighQualityOf(d, 0, content);
  // HQ 1521, Fast 1460: a quarter of each segment's voxels is spread evenly over it
  // (kUniformShare); with the density of most entropy alone Fast saw 5.
  EXPECT_GT(fast[0], 0.4 * hq[0]);
  EXPECT_LT(fast[0], 2.5 * hq[0]);
}
