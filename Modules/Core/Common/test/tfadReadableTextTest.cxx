#include "tfadReadableText.h"

#include <gtest/gtest.h>

TEST(ReadableText, CountsTakeTheirNounInTheNumberTheyNeed)
{
  EXPECT_EQ(tfad::CountText(1, "thread"), "1 thread");
  EXPECT_EQ(tfad::CountText(2, "thread"), "2 threads");
  EXPECT_EQ(tfad::CountText(0, "round"), "0 rounds");
  EXPECT_EQ(tfad::CountText(3, "series", "series"), "3 series");
}

TEST(ReadableText, DurationsHaveAboutThreeDigitsAndAUnit)
{
  EXPECT_EQ(tfad::DurationText(0.0081), "8.1 ms");
  EXPECT_EQ(tfad::DurationText(0.443321), "443 ms");
  EXPECT_EQ(tfad::DurationText(0.570946), "571 ms");
  EXPECT_EQ(tfad::DurationText(0.9996), "1.00 s");
  EXPECT_EQ(tfad::DurationText(3.431), "3.43 s");
  EXPECT_EQ(tfad::DurationText(42.17), "42.2 s");
  EXPECT_EQ(tfad::DurationText(159.475), "2 min 39 s");
}
