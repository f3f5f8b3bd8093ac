#include "tfadPriorityScheme.h"

#include <gtest/gtest.h>

namespace
{
const tfad::LevelBytes kBytes{ 10, 20, 40, 80, 160 }; // prefix bytes at L1, L2, L4, L8, L16

/** Levels as their sides (0 discarded), to write expectations compactly. */
using Levels = std::vector<std::size_t>;
Levels
Sides(const std::vector<tfad::Level> & levels)
{
  Levels sides;
  for (const tfad::Level level : levels)
  {
    sides.push_back(tfad::Side(level));
  }
  return sides;
}

Levels
HighQualityLevels(const std::vector<tfad::Significance> & s, std::uint64_t budget)
{
  const std::vector<tfad::BlockClass> varying(s.size(), tfad::BlockClass::Varying);
  return Sides(tfad::PrioritizeHighQuality(varying, s, std::vector<tfad::LevelBytes>(s.size(), kBytes), budget).levels);
}

Levels
FastLevels(const std::vector<tfad::Significance> & s, std::uint64_t budget)
{
  const std::vector<tfad::BlockClass> varying(s.size(), tfad::BlockClass::Varying);
  return Sides(tfad::PrioritizeFast(varying, s, std::vector<tfad::LevelBytes>(s.size(), kBytes), budget).levels);
}
} // namespace

TEST(HighQualityScheme, AppliesBestTransitionsInOrderAndSkipsLevels)
{
  // Block 0: s(1) = s(2) = s(4) with a large drop at L8, so its best move skips to L8.
  // Block 1: its best moves go up one level at a time.
  const std::vector<tfad::Significance> s{ { 100, 100, 100, 1, 0 }, { 50, 10, 5, 1, 0 } };
  // Expected order: b1 1->2 (+10 bytes), b0 1->8 (+70), b1 2->4 (+20), b1 4->8 (+40),
  // b0 8->16 (+80, ties with b1 and goes first by block), b1 8->16 (+80); 20 bytes at the start.
  EXPECT_EQ(HighQualityLevels(s, 20), (Levels{ 1, 1 }));
  EXPECT_EQ(HighQualityLevels(s, 30), (Levels{ 1, 2 }));
  EXPECT_EQ(HighQualityLevels(s, 99), (Levels{ 1, 2 })); // the next move does not fit: stop
  EXPECT_EQ(HighQualityLevels(s, 100), (Levels{ 8, 2 }));
  EXPECT_EQ(HighQualityLevels(s, 120), (Levels{ 8, 4 }));
  EXPECT_EQ(HighQualityLevels(s, 160), (Levels{ 8, 8 }));
  EXPECT_EQ(HighQualityLevels(s, 240), (Levels{ 16, 8 }));
  EXPECT_EQ(HighQualityLevels(s, 320), (Levels{ 16, 16 }));
  EXPECT_EQ(HighQualityLevels(s, 100000), (Levels{ 16, 16 }));
}

TEST(FastScheme, SingleSortedPassWithoutL2)
{
  // 1->4 (0.952) first, then 1->8 and 1->16 are skipped (the block is at L4), 8->16 is
  // skipped too, 4->16 (0.0099) applies, 4->8 comes after it and is skipped.
  const std::vector<tfad::Significance> s{ { 100, 50, 40, 39, 0 } };
  EXPECT_EQ(FastLevels(s, 29), (Levels{ 1 }));
  EXPECT_EQ(FastLevels(s, 40), (Levels{ 4 }));
  EXPECT_EQ(FastLevels(s, 159), (Levels{ 4 }));
  EXPECT_EQ(FastLevels(s, 160), (Levels{ 16 }));
}

TEST(FastScheme, ATransitionIsNeverQueuedBeforeItsPredecessor)
{
  // 4->8 by itself (0.199) would come before 1->4 (0.0159) and be skipped; the rule puts it
  // just below 1->4. 1->8 (0.176) comes first anyway, so the block goes 1 -> 8 -> 16.
  const std::vector<tfad::Significance> s{ { 100, 90, 99, 10, 0 } };
  EXPECT_EQ(FastLevels(s, 80), (Levels{ 8 }));
  EXPECT_EQ(FastLevels(s, 159), (Levels{ 8 }));
  EXPECT_EQ(FastLevels(s, 160), (Levels{ 16 }));
  // Without 1->8 being attractive the rule lets 1->4 then 4->8 happen in that order.
  const std::vector<tfad::Significance> t{ { 100, 95, 90, 1, 0 } };
  // 1->4 = 10/63 = 0.159; 4->8 = 89/448 = 0.199 -> just below 0.159; 1->8 = 99/511 = 0.194 first.
  EXPECT_EQ(FastLevels(t, 80), (Levels{ 8 }));
  const std::vector<tfad::Significance> u{ { 100, 60, 50, 1, 0 } };
  // 1->4 = 50/63 = 0.794 first; 4->8 = 49/448 = 0.109 after it (1->8 = 0.194 is skipped then).
  EXPECT_EQ(FastLevels(u, 40), (Levels{ 4 }));
  EXPECT_EQ(FastLevels(u, 80), (Levels{ 8 }));
}

TEST(Schemes, ClassesBudgetsAndReferences)
{
  const std::vector<tfad::BlockClass> classes{ tfad::BlockClass::NoContent, tfad::BlockClass::Constant,
                                              tfad::BlockClass::Varying, tfad::BlockClass::Varying };
  const std::vector<tfad::Significance> s{ { 0, 0, 0, 0, 0 }, { 0, 0, 0, 0, 0 }, { 9, 8, 7, 6, 0 }, { 0, 0, 0, 0, 0 } };
  const std::vector<tfad::LevelBytes>   bytes(4, kBytes);
  const auto initial = tfad::InitialSelection(classes, bytes);
  EXPECT_EQ(Sides(initial.levels), (Levels{ 0, 1, 1, 1 }));
  EXPECT_EQ(initial.dataBytes, 30u);

  const auto lossless = tfad::VirtuallyLossless(classes, s, bytes);
  EXPECT_EQ(Sides(lossless.levels), (Levels{ 0, 1, 16, 1 })); // a varying block with zero significance stays at L1
  EXPECT_EQ(lossless.dataBytes, 180u);
  EXPECT_EQ(lossless.distribution[tfad::Level::L16], 1u);
  EXPECT_EQ(lossless.distribution[tfad::Level::L1], 2u);
  EXPECT_EQ(lossless.distribution[tfad::Level::Discarded], 1u);
  EXPECT_EQ(lossless.distribution[tfad::Level::L8] + lossless.distribution[tfad::Level::L4] +
              lossless.distribution[tfad::Level::L2],
            0u);

  const auto uni = tfad::Uniform(4, tfad::Level::L8, bytes);
  EXPECT_EQ(Sides(uni.levels), (Levels{ 8, 8, 8, 8 }));
  EXPECT_EQ(uni.dataBytes, 320u);

  // A budget below what must be read anyway: nothing is raised and the miss is reported.
  const auto tight = tfad::PrioritizeHighQuality(classes, s, bytes, 10);
  EXPECT_FALSE(tight.budgetMet);
  EXPECT_EQ(tight.levels, initial.levels);
  // Everything transparent: everything discarded, nothing read.
  const std::vector<tfad::BlockClass> none(4, tfad::BlockClass::NoContent);
  const auto empty = tfad::PrioritizeFast(none, s, bytes, 1000);
  EXPECT_EQ(empty.dataBytes, 0u);
  EXPECT_EQ(empty.distribution[tfad::Level::Discarded], 4u);
}
