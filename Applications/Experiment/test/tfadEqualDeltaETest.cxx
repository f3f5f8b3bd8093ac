#include "tfadEqualDeltaE.h"

#include <gtest/gtest.h>

TEST(EqualDeltaE, InterpolatesTheRatioLinearlyBetweenRuns)
{
  // Given out of order: the curve is taken in order of ratio.
  const std::vector<tfad::CurvePoint> curve{ { 30, 3.0 }, { 10, 1.0 }, { 20, 2.0 } };
  EXPECT_DOUBLE_EQ(*tfad::RatioAtDeltaE(curve, 1.5), 15.0);
  EXPECT_DOUBLE_EQ(*tfad::RatioAtDeltaE(curve, 2.0), 20.0);
  EXPECT_DOUBLE_EQ(*tfad::RatioAtDeltaE(curve, 2.75), 27.5);
  EXPECT_FALSE(tfad::RatioAtDeltaE(curve, 0.5)); // below the curve
  EXPECT_FALSE(tfad::RatioAtDeltaE(curve, 3.5)); // beyond its highest ratio
  EXPECT_DOUBLE_EQ(*tfad::DeltaEAtRatio(curve, 25), 2.5);
  EXPECT_DOUBLE_EQ(*tfad::DeltaEAtRatio(curve, 10), 1.0);
  EXPECT_FALSE(tfad::DeltaEAtRatio(curve, 40));
}

TEST(EqualDeltaE, OfSeveralCrossingsTheHighestRatioCounts)
{
  // Not monotonic: dE 1 is reached at 10, again between 20 and 40.
  const std::vector<tfad::CurvePoint> curve{ { 10, 1.0 }, { 20, 0.5 }, { 40, 2.5 } };
  EXPECT_DOUBLE_EQ(*tfad::RatioAtDeltaE(curve, 1.0), 25.0);
}

TEST(EqualDeltaE, TheFactorsOfTwoHandMadeSchemes)
{
  // A scheme twice as efficient as another everywhere: 2x at every level.
  const std::vector<tfad::CurvePoint> good{ { 8, 0.5 }, { 16, 1.0 }, { 32, 2.0 }, { 64, 4.0 } };
  const std::vector<tfad::CurvePoint> poor{ { 4, 0.5 }, { 8, 1.0 }, { 16, 2.0 }, { 32, 4.0 } };
  for (double level : { 0.5, 0.75, 1.0, 3.0, 4.0 })
  {
    EXPECT_DOUBLE_EQ(*tfad::RatioAtDeltaE(good, level) / *tfad::RatioAtDeltaE(poor, level), 2.0) << level;
  }
  // A single point is a curve only at its own dE.
  EXPECT_DOUBLE_EQ(*tfad::RatioAtDeltaE({ { 12.5, 3.0 } }, 3.0), 12.5);
  EXPECT_FALSE(tfad::RatioAtDeltaE({ { 12.5, 3.0 } }, 2.9));
  EXPECT_FALSE(tfad::RatioAtDeltaE({}, 1.0));
}
