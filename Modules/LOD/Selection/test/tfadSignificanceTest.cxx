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
  // s(λ) scales with the detail above λ: C_acc = 15, 14, 12, 8 for L1, L2, L4, L8.
  EXPECT_NEAR(straddling[1], straddling[0] * 14 / 15, 1e-9);
  EXPECT_NEAR(straddling[2], straddling[0] * 12 / 15, 1e-9);
  EXPECT_NEAR(straddling[3], straddling[0] * 8 / 15, 1e-9);
  EXPECT_EQ(straddling[4], 0.0);
}

TEST(FastSignificance, NoDetailAtAllMeansNoDistortion)
{
  auto m = Uniform(90, 210);
  m.rms = { 0, 0, 0, 0, 0 }; // C_acc(1) = 0
  EXPECT_EQ(tfad::FastSignificance(m, EdgeContent()), (tfad::Significance{ 0, 0, 0, 0, 0 }));
}

TEST(HighQualitySignificance, SumsTheDeltaEOfTheVoxelsThatChange)
{
  const auto        content = EdgeContent();
  tfad::BlockLevels levels;
  for (auto & level : levels)
  {
    level.fill(150);
  }
  levels[0][5] = 300;   // L1 differs in one voxel
  levels[1][4095] = 300; // L2 differs in a voxel outside the valid part
  const auto s = tfad::HighQualitySignificance(levels, { 16, 16, 15 }, content);
  EXPECT_NEAR(s[0], content.DeltaE(300, 150), 1e-12);
  EXPECT_EQ(s[1], 0.0);
  EXPECT_EQ(s[4], 0.0);
  const auto r = tfad::ReconstructionErrorSignificance(levels, { 16, 16, 16 });
  EXPECT_NEAR(r[0], std::sqrt(150.0 * 150.0 / 4096), 1e-12);
  EXPECT_NEAR(r[1], r[0], 1e-12);
}
