#include "tfadSignificance.h"

#include <gtest/gtest.h>

namespace
{
/** Stored = HU. Transparent below 100, a ramp to 200, then constant colour and opacity from 300. */
tfad::TransferFunctionContent
EdgeContent()
{
  tfad::StoredValueEncoding identity;
  identity.rescaleIntercept = 0;
  const tfad::TransferFunction tf("edge", { { 0, 1, 0.5, 0.2 } }, { { 100, 0 }, { 200, 0.5 }, { 300, 0.5 } });
  return tfad::TransferFunctionContent(tf, identity, -1024, 3071);
}

tfad::BlockMetadata
Uniform(int low, int high)
{
  std::vector<std::int16_t> values(4096);
  for (std::size_t n = 0; n < values.size(); ++n)
  {
    values[n] = static_cast<std::int16_t>(low + int(n % std::size_t(high - low + 1)));
  }
  tfad::BlockMetadata m = tfad::DescribeValues(values.data(), values.size());
  m.rms = { 0, 1, 2, 4, 8 };
  return m;
}
} // namespace

TEST(TransferFunctionContent, ClassifiesValueRanges)
{
  const auto content = EdgeContent();
  EXPECT_EQ(content.Classify(-1000, 99), tfad::BlockClass::NoContent);
  EXPECT_EQ(content.Classify(400, 900), tfad::BlockClass::Constant);
  EXPECT_EQ(content.Classify(150, 160), tfad::BlockClass::Varying);
  EXPECT_EQ(content.Classify(90, 101), tfad::BlockClass::Varying);
  EXPECT_EQ(content.Classify(77, 77), tfad::BlockClass::NoContent);
  EXPECT_EQ(content.Classify(250, 250), tfad::BlockClass::Constant);
  EXPECT_EQ(content.DeltaE(500, 800), 0.0);
  EXPECT_GT(content.DeltaE(150, 300), 1.0);
}

TEST(TransferFunctionContent, ContentNearInterpolatesTheTableLinearly)
{
  const auto        content = EdgeContent();
  const tfad::Luv & a = content.ContentAt(150), & b = content.ContentAt(151);
  const tfad::Luv   near = content.ContentNear(150.25);
  EXPECT_DOUBLE_EQ(near.L, a.L + 0.25 * (b.L - a.L));
  EXPECT_DOUBLE_EQ(near.u, a.u + 0.25 * (b.u - a.u));
  EXPECT_DOUBLE_EQ(near.v, a.v + 0.25 * (b.v - a.v));
  EXPECT_GT(b.L, a.L); // the ramp: the two entries differ
  // Negative values round down, not towards zero (a ramp of opacity from -600 to -500).
  tfad::StoredValueEncoding identity;
  identity.rescaleIntercept = 0;
  const tfad::TransferFunctionContent falling(tfad::TransferFunction("falling", { { 0, 1, 1, 1 } }, { { -600, 0.5 }, { -500, 0 } }),
                                              identity, -1024, 3071);
  const tfad::Luv & below = falling.ContentAt(-551), & above = falling.ContentAt(-550);
  EXPECT_GT(below.L, above.L);
  EXPECT_DOUBLE_EQ(falling.ContentNear(-550.75).L, below.L + 0.25 * (above.L - below.L));
  // Beyond the table, its ends.
  EXPECT_EQ(content.ContentNear(-5000).L, content.ContentAt(-1024).L);
  EXPECT_EQ(content.ContentNear(9000).v, content.ContentAt(3071).v);
}

TEST(TransferFunctionContent, AddWeightedDeltaENearSumsTheScalarDeltaEOfContentNear)
{
  // A ramp to the table's last entry, so that reading past High() would show.
  tfad::StoredValueEncoding identity;
  identity.rescaleIntercept = 0;
  const tfad::TransferFunctionContent content(tfad::TransferFunction("rising", { { 0, 1, 0.5, 0.2 } }, { { 100, 0 }, { 300, 0.8 } }),
                                              identity, -1024, 300);
  const std::vector<double> exact{ -5000, 150.25, 299.5, 9000 };
  constexpr std::size_t     kWidth = 11; // odd: the vector loop's tail too
  std::vector<double>       read, weight;
  for (std::size_t i = 0; i < exact.size(); ++i)
  {
    for (std::size_t j = 0; j < kWidth; ++j)
    {
      const std::vector<double> values{ -5000, -1024, -1023.5, 99.75, 150.25, 299.5, 300, 9000, -0.25, 250.125, 101 };
      read.push_back(values[j] + 0.5 * double(i));
      weight.push_back(j == 3 ? 0.0 : 1.0 + double(i) + 0.25 * double(j));
    }
  }
  std::vector<double> sums(kWidth, 1.5), expected(kWidth, 1.5);
  content.AddWeightedDeltaENear(exact.data(), exact.size(), kWidth, read.data(), weight.data(), sums.data());
  for (std::size_t i = 0; i < exact.size(); ++i)
  {
    for (std::size_t j = 0; j < kWidth; ++j)
    {
      expected[j] += weight[i * kWidth + j] * tfad::DeltaE(content.ContentNear(exact[i]), content.ContentNear(read[i * kWidth + j]));
    }
  }
  for (std::size_t j = 0; j < kWidth; ++j)
  {
    EXPECT_EQ(sums[j], expected[j]) << j;
  }
  EXPECT_EQ(sums[3], 1.5);         // weight 0: nothing added
  EXPECT_GT(sums[0], 1.5 + 100.0); // the ramp's top against transparency, weighted
}

TEST(TransferFunctionContent, StandInIsTheEndNearerToOpacity)
{
  const tfad::TransferFunctionContent content = EdgeContent(); // opaque from 101 on
  EXPECT_EQ(content.StandIn(-200, 50), 50);  // fat below the edge: its top
  EXPECT_EQ(content.StandIn(-1024, -900), -900);
  // Opacity on both sides: the nearer end.
  tfad::StoredValueEncoding identity;
  identity.rescaleIntercept = 0;
  const tfad::TransferFunction  window("window", { { 0, 1, 1, 1 } }, { { -600, 0.5 }, { -500, 0 }, { 100, 0 }, { 200, 0.5 } });
  const tfad::TransferFunctionContent both(window, identity, -1024, 3071);
  EXPECT_EQ(both.StandIn(-450, 0), -450);
  EXPECT_EQ(both.StandIn(-300, 90), 90);
  // A TF without opacity: any value is as good; the minimum.
  const tfad::TransferFunction  none("none", { { 0, 1, 1, 1 } }, { { 0, 0 } });
  EXPECT_EQ(tfad::TransferFunctionContent(none, identity, -1024, 3071).StandIn(10, 20), 10);
}

TEST(FastSignificance, TheBlockAcrossATfEdgeRanksAboveAFlatOne)
{
  const auto content = EdgeContent();
  const auto straddling = tfad::FastSignificance(Uniform(90, 210), content);
  const auto flat = tfad::FastSignificance(Uniform(400, 520), content);
  EXPECT_GT(straddling[0], 100.0);
  EXPECT_EQ(flat[0], 0.0);
  // s scales with the detail a state leaves out, C_acc = 15, 14, 12, 8 for L1, L2, L4, L8, and
  // the state's calibration against HQ.
  const auto   k = [](std::size_t state) { return tfad::kFastStateCalibration[state] / tfad::kFastStateCalibration[0]; };
  const std::size_t l8 = tfad::StateIndex({ tfad::Level::L8, 2 });
  EXPECT_NEAR(straddling[1], straddling[0] * k(1) * 14 / 15, 1e-9);
  EXPECT_NEAR(straddling[2], straddling[0] * k(2) * 12 / 15, 1e-9);
  EXPECT_NEAR(straddling[l8], straddling[0] * k(l8) * 8 / 15, 1e-9);
  EXPECT_EQ(straddling[tfad::kFullState], 0.0);
}

TEST(FastSignificance, APrecisionCountsWhatItsLayersLeaveOut)
{
  auto m = Uniform(90, 210);
  // L8 leaves 3 and 1 out at precision 0 and 1, L16 leaves 5 and 2: C_acc(L8, 0) = 8 + 3,
  // (L8, 1) = 8 + 1, (L16, 0) = 3 + 5, (L16, 1) = 1 + 2; C_acc(L1) = 15.
  m.layerErrorRms = { { { 3, 1 }, { 5, 2 } } };
  const auto s = tfad::FastSignificance(m, EdgeContent());
  // Each state also takes its calibration against HQ (relative to L1's).
  const auto at = [&](tfad::Level level, std::size_t precision) {
    const std::size_t state = tfad::StateIndex({ level, std::uint8_t(precision) });
    return s[state] * tfad::kFastStateCalibration[0] / tfad::kFastStateCalibration[state];
  };
  EXPECT_NEAR(at(tfad::Level::L8, 0), s[0] * 11 / 15, 1e-9);
  EXPECT_NEAR(at(tfad::Level::L8, 1), s[0] * 9 / 15, 1e-9);
  EXPECT_NEAR(at(tfad::Level::L8, 2), s[0] * 8 / 15, 1e-9);
  EXPECT_NEAR(at(tfad::Level::L16, 0), s[0] * 8 / 15, 1e-9);
  EXPECT_NEAR(at(tfad::Level::L16, 1), s[0] * 3 / 15, 1e-9);
  EXPECT_EQ(at(tfad::Level::L16, 2), 0.0);
}

TEST(FastSignificance, NoDetailAtAllMeansNoDistortion)
{
  auto m = Uniform(90, 210);
  m.rms = { 0, 0, 0, 0, 0 }; // C_acc(1) = 0
  EXPECT_EQ(tfad::FastSignificance(m, EdgeContent()), tfad::Significance{});
}

TEST(HighQualitySignificance, SumsTheDeltaEOfTheVoxelsThatChange)
{
  const auto        content = EdgeContent();
  tfad::BlockStates states;
  for (auto & state : states)
  {
    state.fill(150);
  }
  states[0][5] = 300;    // L1 differs in one voxel
  states[0][6] = 200;    // and in another, by less
  states[1][4095] = 300; // L2 differs in a voxel outside the valid part
  tfad::Significance peak;
  const auto         s = tfad::HighQualitySignificance(states, { 16, 16, 15 }, content, {}, &peak);
  EXPECT_NEAR(s[0], content.DeltaE(300, 150) + content.DeltaE(200, 150), 1e-12);
  EXPECT_NEAR(peak[0], content.DeltaE(300, 150), 1e-12);
  EXPECT_EQ(s[1], 0.0);
  EXPECT_EQ(peak[1], 0.0);
  EXPECT_EQ(s[tfad::kFullState], 0.0);
  const auto r = tfad::ReconstructionErrorSignificance(states, { 16, 16, 16 });
  EXPECT_NEAR(r[0], std::sqrt((150.0 * 150.0 + 50.0 * 50.0) / 4096), 1e-12);
  EXPECT_NEAR(r[1], std::sqrt(150.0 * 150.0 / 4096), 1e-12);
}

TEST(HighQualitySignificance, FacesAreTheOutermostLayers)
{
  std::vector<std::int16_t> block(tfad::kBlockVoxels);
  for (std::size_t n = 0; n < block.size(); ++n)
  {
    block[n] = static_cast<std::int16_t>(n);
  }
  tfad::BlockFaces faces;
  tfad::FacesOf(block.data(), faces);
  const auto             at = [](std::size_t x, std::size_t y, std::size_t z) { return std::int16_t((z * 16 + y) * 16 + x); };
  EXPECT_EQ(faces[0][3 * 16 + 2], at(0, 2, 3));   // -x: (y, z)
  EXPECT_EQ(faces[1][3 * 16 + 2], at(15, 2, 3));  // +x
  EXPECT_EQ(faces[2][3 * 16 + 2], at(2, 0, 3));   // -y: (x, z)
  EXPECT_EQ(faces[3][3 * 16 + 2], at(2, 15, 3));  // +y
  EXPECT_EQ(faces[4][3 * 16 + 2], at(2, 3, 0));   // -z: (x, y)
  EXPECT_EQ(faces[5][15 * 16 + 15], at(15, 15, 15));
}

TEST(HighQualitySignificance, ATransparentBlockCountsWhereItsNeighbourInterpolatesIntoIt)
{
  // Stored = HU, opaque from 101 on. The block is transparent (50 exact, 0 at L1) and its +x
  // neighbour's face is 200: the render interpolates 125 (exact) or 100 (L1) at their
  // midpoint, so L1 costs ΔE(100, 125) for each of the 16 x 16 face pairs, and nothing inside.
  const auto        content = EdgeContent();
  tfad::BlockStates states;
  for (auto & state : states)
  {
    state.fill(50);
  }
  states[0].fill(0);
  tfad::BlockFace neighbour;
  neighbour.fill(200);
  tfad::NeighbourFaces neighbours{};
  neighbours[1] = &neighbour;
  tfad::Significance peak;
  const auto         s = tfad::HighQualitySignificance(states, { 16, 16, 16 }, content, neighbours, &peak);
  EXPECT_NEAR(s[0], 256 * content.DeltaE(100, 125), 1e-6 * s[0]);
  EXPECT_NEAR(peak[0], content.DeltaE(100, 125), 1e-6 * peak[0]);
  EXPECT_GT(peak[0], 1.0);
  EXPECT_EQ(s[1], 0.0);
  // Without the neighbour, L1 of a transparent block costs nothing; a partial block counts
  // only the face pairs inside the volume.
  EXPECT_EQ(tfad::HighQualitySignificance(states, { 16, 16, 16 }, content)[0], 0.0);
  EXPECT_NEAR(tfad::HighQualitySignificance(states, { 16, 10, 3 }, content, neighbours)[0],
              30 * content.DeltaE(100, 125), 1e-6 * 30 * peak[0]);
}

TEST(HighQualitySignificance, IsTheSumOfEveryVoxelAndFacePairBitForBit)
{
  // The reference is the plain loop: every pair, ΔE of two table lookups, in voxel order. The
  // vectorised sums and the states skipped where the TF does not change must give the same doubles.
  // Values around the edge content's ramp (100-200), some states wholly in its transparent part
  // or its plateau, partial blocks, and a neighbour on some faces.
  const auto         content = EdgeContent();
  std::uint32_t      seed = 12345;
  const auto         next = [&seed](int low, int high) {
    seed = seed * 1664525u + 1013904223u;
    return low + int((seed >> 8) % std::uint32_t(high - low + 1));
  };
  for (const std::array<std::size_t, 3> & valid : { std::array<std::size_t, 3>{ 16, 16, 16 }, { 13, 16, 5 } })
    for (const auto & [low, high] : { std::pair{ 60, 260 }, std::pair{ 0, 90 }, std::pair{ 320, 900 } })
    {
      tfad::BlockStates states;
      for (std::size_t n = 0; n < tfad::kReadStateCount; ++n)
        for (auto & v : states[n])
          v = std::int16_t(n == 4 ? next(400, 500) : next(low, high)); // state 4 in the plateau
      std::array<tfad::BlockFace, 6> beside;
      tfad::NeighbourFaces           neighbours{};
      for (std::size_t f = 0; f < 6; f += 2) // -x, -y and -z
      {
        for (auto & v : beside[f])
          v = std::int16_t(next(50, 350));
        neighbours[f] = &beside[f];
      }
      tfad::Significance expected{}, expectedPeak{};
      const auto         add = [&](std::size_t n, int a, int b) {
        const double d = tfad::DeltaE(content.ContentAt(a), content.ContentAt(b));
        expected[n] += d;
        expectedPeak[n] = std::max(expectedPeak[n], d);
      };
      const auto & exact = states[tfad::kFullState];
      tfad::StateFaces faces;
      tfad::StateFacesOf(states, faces);
      tfad::BlockFaces exactFaces;
      tfad::FacesOf(exact.data(), exactFaces);
      for (std::size_t n = 0; n < tfad::kFullState; ++n)
      {
        for (std::size_t z = 0; z < valid[2]; ++z)
          for (std::size_t y = 0; y < valid[1]; ++y)
            for (std::size_t x = 0; x < valid[0]; ++x)
            {
              const std::size_t v = (z * 16 + y) * 16 + x;
              add(n, states[n][v], exact[v]);
            }
        for (std::size_t f = 0; f < 6; f += 2)
        {
          const std::size_t axis = f / 2;
          const std::size_t along = valid[axis == 0 ? 1 : 0], across = valid[axis == 2 ? 1 : 2];
          for (std::size_t j = 0; j < across; ++j)
            for (std::size_t i = 0; i < along; ++i)
            {
              const int u = beside[f][j * 16 + i];
              add(n, (faces[f][n][j * 16 + i] + u) / 2, (exactFaces[f][j * 16 + i] + u) / 2);
            }
        }
      }
      tfad::Significance peak;
      const auto         s = tfad::HighQualitySignificance(states, valid, content, neighbours, &peak);
      for (std::size_t n = 0; n < tfad::kReadStateCount; ++n)
      {
        EXPECT_EQ(s[n], expected[n]) << low << ".." << high << ", state " << n << ", " << valid[0] << " voxels wide";
        EXPECT_EQ(peak[n], expectedPeak[n]) << low << ".." << high << ", state " << n;
      }
      EXPECT_GT(expected[0], low < 300 ? 100.0 : -1.0) << low << ".." << high; // the plateau may add nothing
    }
}
