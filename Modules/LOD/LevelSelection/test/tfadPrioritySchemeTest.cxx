#include "tfadPriorityScheme.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace
{
using tfad::Level;
// Bytes at L1, L2, L4, (L8, 0), (L8, 1), (L8, 2), (L16, 0), (L16, 1), (L16, 2).
const tfad::StateBytes kBytes{ 10, 20, 40, 50, 65, 80, 100, 130, 160 };

/** States as "side/precision" (0 discarded), to write expectations compactly. */
using States = std::vector<std::string>;
States
Names(const tfad::LevelSelection & selection)
{
  States names;
  for (std::size_t b = 0; b < selection.levels.size(); ++b)
  {
    const tfad::BlockState state = selection.StateOf(b);
    names.push_back(std::to_string(tfad::Side(state.level)) +
                    (tfad::HasPrecisionLayers(state.level) ? "/" + std::to_string(state.precision) : ""));
  }
  return names;
}

tfad::LevelSelection
Prioritized(const std::vector<tfad::Significance> & s, std::uint64_t budget, bool precisionLayers = true)
{
  const std::vector<tfad::BlockClass> varying(s.size(), tfad::BlockClass::Varying);
  return tfad::Prioritize(varying, s, std::vector<tfad::StateBytes>(s.size(), kBytes), budget,
                          tfad::StateChoice{ precisionLayers });
}
} // namespace

TEST(PriorityScheme, BestGainPerByteFirstSkippingStatesThatDoNotPay)
{
  // Levels only. Block 0: s(1) = s(2) = s(4) with a large drop at L8, so its first step goes
  // straight to L8 (99 / 70 bytes). Block 1 rises one level at a time: 40/10, 5/20, 4/40, 1/80.
  const std::vector<tfad::Significance> s{ { 100, 100, 100, 99, 99, 1, 99, 99, 0 },
                                           { 50, 10, 5, 9, 9, 1, 9, 9, 0 } };
  // Order: b1 1->2 (+10), b0 1->8 (+70), b1 2->4 (+20), b1 4->8 (+40), then 8->16 (+80) of b0
  // and b1 (a tie: lower block first); 20 bytes at the start.
  const auto at = [&](std::uint64_t budget) { return Names(Prioritized(s, budget, false)); };
  EXPECT_EQ(at(20), (States{ "1", "1" }));
  EXPECT_EQ(at(30), (States{ "1", "2" }));
  // b0's step to L8 does not fit and ends its rise; b1's smaller steps still do.
  EXPECT_EQ(at(99), (States{ "1", "8/2" }));
  EXPECT_EQ(at(100), (States{ "8/2", "2" }));
  EXPECT_EQ(at(120), (States{ "8/2", "4" }));
  EXPECT_EQ(at(160), (States{ "8/2", "8/2" }));
  EXPECT_EQ(at(240), (States{ "16/2", "8/2" }));
  EXPECT_EQ(at(320), (States{ "16/2", "16/2" }));
  EXPECT_EQ(at(100000), (States{ "16/2", "16/2" }));
  EXPECT_EQ(Prioritized(s, 240, false).dataBytes, 240u);
}

TEST(PriorityScheme, PrecisionStepsRankBesideLevelSteps)
{
  // The lower convex hull of (bytes, s): L1 -> (L8, 0) gains 80/40, -> (L8, 1) 5/15,
  // -> (L16, 0) 10/35 (dropping L8's fine layer for L16's coarse one), -> (L16, 1) 4/30,
  // -> (L16, 2) 1/30. L2, L4, (L8, 2) lie above the hull.
  const std::vector<tfad::Significance> s{ { 100, 90, 80, 20, 15, 14, 5, 1, 0 } };
  const auto at = [&](std::uint64_t budget) { return Names(Prioritized(s, budget)).front(); };
  EXPECT_EQ(at(49), "1");
  EXPECT_EQ(at(50), "8/0");
  EXPECT_EQ(at(64), "8/0");
  EXPECT_EQ(at(65), "8/1");
  EXPECT_EQ(at(99), "8/1");
  EXPECT_EQ(at(100), "16/0");
  EXPECT_EQ(at(130), "16/1");
  EXPECT_EQ(at(160), "16/2");
  const auto selection = Prioritized(s, 100);
  EXPECT_EQ(selection.dataBytes, 100u);
  EXPECT_EQ(selection.ReducedPrecisionCount(), 1u);
  // Without precision layers: L1 -> L8 exact (86/70) -> L16 exact (14/80).
  const auto levels = [&](std::uint64_t budget) { return Names(Prioritized(s, budget, false)).front(); };
  EXPECT_EQ(levels(79), "1");
  EXPECT_EQ(levels(80), "8/2");
  EXPECT_EQ(levels(159), "8/2");
  EXPECT_EQ(levels(160), "16/2");
}

TEST(PriorityScheme, StatesOfEqualBytesTakeTheCoarserOne)
{
  // A block whose L16 details are all zero: L16 costs what L8 does and shows the same.
  tfad::StateBytes bytes = kBytes;
  bytes[6] = bytes[3];
  bytes[7] = bytes[4];
  bytes[8] = bytes[5];
  const std::vector<tfad::Significance> s{ { 100, 90, 80, 2, 1, 0, 2, 1, 0 } };
  const auto selection = tfad::Prioritize({ tfad::BlockClass::Varying }, s, { bytes }, 1000);
  EXPECT_EQ(Names(selection), (States{ "8/2" }));
  EXPECT_EQ(selection.dataBytes, 80u);
}

TEST(PriorityScheme, VirtuallyLosslessTakesTheCheapestStateWithinTheThreshold)
{
  const std::vector<tfad::BlockClass>   classes{ tfad::BlockClass::Varying, tfad::BlockClass::Varying,
                                               tfad::BlockClass::Constant, tfad::BlockClass::NoContent };
  const std::vector<tfad::Significance> peak{ { 9, 8, 7, 0.5, 0.2, 0.1, 0.3, 0.1, 0 },
                                              { 9, 8, 7, 6, 5, 4, 3, 2, 0 },
                                              {},
                                              {} };
  const std::vector<tfad::StateBytes> bytes(4, kBytes);
  const auto                          lossless = tfad::VirtuallyLossless(classes, peak, bytes, 1.0);
  EXPECT_EQ(Names(lossless), (States{ "8/0", "16/2", "1", "0" }));
  EXPECT_EQ(lossless.dataBytes, 50u + 160u + 10u);
  const auto levels = tfad::VirtuallyLossless(classes, peak, bytes, 1.0, tfad::StateChoice{ false });
  EXPECT_EQ(Names(levels), (States{ "8/2", "16/2", "1", "0" }));
  EXPECT_EQ(levels.distribution[Level::L8], 1u);
  EXPECT_EQ(levels.distribution[Level::L16], 1u);
  EXPECT_EQ(levels.distribution[Level::L1], 1u);
  EXPECT_EQ(levels.distribution[Level::Discarded], 1u);
}

TEST(PriorityScheme, TheApronIsWhatTouchesContent)
{
  // 3 x 3 x 2 blocks; content only in block (0, 0, 0) and (2, 2, 1).
  const tfad::BlockGrid         grid({ 48, 48, 32 });
  std::vector<tfad::BlockClass> classes(18, tfad::BlockClass::NoContent);
  classes[0] = tfad::BlockClass::Varying;
  classes[17] = tfad::BlockClass::Constant;
  const std::vector<bool> apron = tfad::InterpolationApron(grid, classes);
  std::vector<std::size_t> blocks;
  for (std::size_t b = 0; b < apron.size(); ++b)
  {
    if (apron[b])
    {
      blocks.push_back(b);
    }
  }
  // Around block 0: 1, 3, 4, 9, 10, 12, 13; around block 17: 4, 5, 7, 8, 13, 14, 16.
  EXPECT_EQ(blocks, (std::vector<std::size_t>{ 1, 3, 4, 5, 7, 8, 9, 10, 12, 13, 14, 16 }));
  const std::vector<tfad::StateBytes> bytes(18, kBytes);
  const auto                          initial = tfad::InitialSelection(classes, bytes, apron);
  EXPECT_EQ(initial.distribution[Level::L1], 14u);
  EXPECT_EQ(initial.distribution[Level::Discarded], 4u); // 2, 6, 11, 15
  EXPECT_EQ(initial.levels[11], Level::Discarded);
  EXPECT_EQ(initial.dataBytes, 140u);
}

TEST(PriorityScheme, ClassesBudgetsAndReferences)
{
  const std::vector<tfad::BlockClass> classes{ tfad::BlockClass::NoContent, tfad::BlockClass::Constant,
                                              tfad::BlockClass::Varying, tfad::BlockClass::Varying };
  const std::vector<tfad::Significance> s{ {}, {}, { 9, 8, 7, 6, 6, 6, 5, 5, 0 }, {} };
  const std::vector<tfad::StateBytes>   bytes(4, kBytes);
  const auto                            initial = tfad::InitialSelection(classes, bytes);
  EXPECT_EQ(Names(initial), (States{ "0", "1", "1", "1" }));
  EXPECT_EQ(initial.dataBytes, 30u);

  // A varying block with zero significance stays at L1 whatever the budget.
  EXPECT_EQ(Names(tfad::Prioritize(classes, s, bytes, 100000)), (States{ "0", "1", "16/2", "1" }));

  const auto uni = tfad::Uniform(4, Level::L8, bytes);
  EXPECT_EQ(Names(uni), (States{ "8/2", "8/2", "8/2", "8/2" }));
  EXPECT_EQ(uni.dataBytes, 320u);

  // A budget below what must be read anyway: nothing is raised and the miss is reported.
  const auto tight = tfad::Prioritize(classes, s, bytes, 10);
  EXPECT_FALSE(tight.budgetMet);
  EXPECT_EQ(tight.levels, initial.levels);
  // Everything transparent: everything discarded, nothing read.
  const std::vector<tfad::BlockClass> none(4, tfad::BlockClass::NoContent);
  const auto                          empty = tfad::Prioritize(none, s, bytes, 1000);
  EXPECT_EQ(empty.dataBytes, 0u);
  EXPECT_EQ(empty.distribution[Level::Discarded], 4u);
}

TEST(PriorityScheme, ManyBlocksTakeTheirStepsInTheOrderOfAPlainSort)
{
  // 5000 blocks of random significance, some of equal gains (ties: lower block first), a
  // weight per block: the selection is the walk over every hull step sorted by weighted gain
  // (as a float, descending), block and place on the hull, with one ordinary std::sort.
  std::mt19937                         random(7);
  std::uniform_int_distribution<int>   value(0, 40);
  const std::size_t                    blocks = 5000;
  std::vector<tfad::Significance>      s(blocks);
  std::vector<tfad::StateBytes>        bytes(blocks, kBytes);
  std::vector<float>                   weights(blocks);
  std::vector<tfad::BlockClass>        classes(blocks, tfad::BlockClass::Varying);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    double level = 200;
    for (std::size_t n = 0; n + 1 < tfad::kReadStateCount; ++n)
    {
      s[b][n] = level;
      level = std::max(0.0, level - value(random)); // values repeat across blocks: equal gains
    }
    s[b][tfad::kReadStateCount - 1] = 0;
    weights[b] = b % 7 == 0 ? 0.0f : float(1 + b % 3);
    classes[b] = b % 11 == 0 ? tfad::BlockClass::NoContent : tfad::BlockClass::Varying;
  }
  const tfad::BlockHulls hulls = tfad::Hulls(s, bytes);
  struct Step
  {
    float       gain;
    std::size_t block, k;
  };
  std::vector<Step> steps;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    for (std::size_t n = hulls.first[b]; n < hulls.first[b + 1]; ++n)
    {
      const auto gain = static_cast<float>(hulls.gains[n] * double(weights[b]));
      if (gain > 0 && classes[b] != tfad::BlockClass::NoContent)
      {
        steps.push_back({ gain, b, n - hulls.first[b] });
      }
    }
  }
  std::sort(steps.begin(), steps.end(), [](const Step & a, const Step & b) {
    return a.gain != b.gain ? a.gain > b.gain : a.block != b.block ? a.block < b.block : a.k < b.k;
  });
  for (const std::uint64_t budget : { 60000u, 200000u, 400000u })
  {
    tfad::LevelSelection expected = tfad::InitialSelection(classes, bytes);
    std::vector<bool>    stopped(blocks, false);
    for (const Step & step : steps)
    {
      const std::size_t to = hulls.states[hulls.first[step.block] + step.k];
      const std::size_t from = tfad::StateIndex(expected.StateOf(step.block));
      if (stopped[step.block] || expected.dataBytes + bytes[step.block][to] - bytes[step.block][from] > budget)
      {
        stopped[step.block] = true;
        continue;
      }
      expected.dataBytes += bytes[step.block][to] - bytes[step.block][from];
      expected.Set(step.block, tfad::kReadStates[to]);
    }
    tfad::QueueWorkspace workspace;
    for (int pass = 0; pass < 2; ++pass) // the second with the workspace of the first
    {
      const tfad::LevelSelection got = tfad::Prioritize(classes, hulls, weights, bytes, budget, {}, &workspace);
      EXPECT_EQ(got.levels, expected.levels) << budget;
      EXPECT_EQ(got.precisions, expected.precisions) << budget;
      EXPECT_EQ(got.dataBytes, expected.dataBytes) << budget;
    }
  }
}
