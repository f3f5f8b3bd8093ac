#include "tfadBlockMetadata.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
/** Values that fill bins of width 10 from 0 with the given counts. */
std::vector<std::int16_t>
WithBinCounts(const std::vector<int> & counts)
{
  std::vector<std::int16_t> values;
  for (std::size_t bin = 0; bin < counts.size(); ++bin)
  {
    for (int n = 0; n < counts[bin]; ++n)
    {
      values.push_back(static_cast<std::int16_t>(bin * 10 + (n % 10)));
    }
  }
  return values;
}
} // namespace

TEST(SimplifiedHistogram, ConstantValuesAreOneSegment)
{
  const std::vector<std::int16_t> values(4096, -2000);
  const auto                      segments = tfad::SimplifiedHistogram(values.data(), values.size());
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments[0].low, -2000);
  EXPECT_EQ(segments[0].high, -2000);
  EXPECT_EQ(segments[0].count, 4096u);
  EXPECT_DOUBLE_EQ(segments[0].Height(), 4096.0);
}

TEST(SimplifiedHistogram, TwelveOrFewerBinsStayAsTheyAre)
{
  const auto values = WithBinCounts({ 10, 20, 30, 10, 10, 10, 10, 10, 10, 10, 10, 10 });
  const auto segments = tfad::SimplifiedHistogram(values.data(), values.size());
  ASSERT_EQ(segments.size(), 12u);
  EXPECT_EQ(segments[1].low, 10);
  EXPECT_EQ(segments[1].high, 19);
  EXPECT_DOUBLE_EQ(segments[2].Height(), 3.0);
  EXPECT_EQ(segments[11].high, 119);
}

TEST(SimplifiedHistogram, MergesTheFlattestNeighboursLeftmostFirst)
{
  // Heights 1 1 5 5 6 9 9.5 3 3.3 2 7 8 4 1 (14 bins, the last 2 wide): the two least differences are
  // 1-1 (bins 0,1) and 5-5 (bins 2,3); then 12 segments remain.
  const auto values = WithBinCounts({ 10, 10, 50, 50, 60, 90, 95, 30, 33, 20, 70, 80, 40, 2 });
  const auto segments = tfad::SimplifiedHistogram(values.data(), values.size());
  ASSERT_EQ(segments.size(), 12u);
  EXPECT_EQ(segments[0].low, 0);
  EXPECT_EQ(segments[0].high, 19);
  EXPECT_EQ(segments[0].count, 20u);
  EXPECT_EQ(segments[1].low, 20);
  EXPECT_EQ(segments[1].high, 39);
  EXPECT_EQ(segments[1].count, 100u);
  EXPECT_EQ(segments[2].low, 40);
  EXPECT_EQ(segments.back().high, 131); // the last bin is as wide as its values: 130..131
  // Merging keeps the total count and covers the range without gaps.
  std::uint32_t total = 0;
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    total += segments[k].count;
    if (k > 0)
    {
      EXPECT_EQ(segments[k].low, segments[k - 1].high + 1);
    }
  }
  EXPECT_EQ(total, values.size());
}

TEST(SimplifiedHistogram, WideRangesReduceToTwelveQuickly)
{
  std::vector<std::int16_t> values(4096);
  for (std::size_t n = 0; n < values.size(); ++n)
  {
    values[n] = static_cast<std::int16_t>(int(n * 16) - 32768);
  }
  const auto segments = tfad::SimplifiedHistogram(values.data(), values.size());
  EXPECT_EQ(segments.size(), 12u);
  EXPECT_EQ(segments.front().low, -32768);
  EXPECT_EQ(segments.back().high, 32752);
}

TEST(EqualWidthHistogram, EveryValueFallsInTheBinItsRangeSays)
{
  // Every int16 value once, then ranges whose widths do not divide them: each bin's count is
  // the number of values between its bounds.
  for (const auto & [lowest, highest] : { std::pair<int, int>{ -32768, 32767 }, { -1024, 3071 }, { 7, 7 + 4094 }, { -3, 9 } })
  {
    std::vector<std::int16_t> values;
    for (int v = lowest; v <= highest; ++v)
    {
      values.push_back(static_cast<std::int16_t>(v));
    }
    const auto bins = tfad::EqualWidthHistogram(values.data(), values.size());
    std::uint64_t total = 0;
    for (const auto & bin : bins)
    {
      EXPECT_EQ(bin.count, std::uint32_t(bin.high - bin.low + 1)) << lowest << ".." << highest << " bin at " << bin.low;
      total += bin.count;
    }
    EXPECT_EQ(total, values.size());
  }
}

TEST(BlockMetadata, DescribesWithEitherHistogram)
{
  const std::vector<std::int16_t> values{ -5, 0, 5, 10, 40, 40 };
  const tfad::BlockMetadata equal = tfad::DescribeValues(values.data(), values.size(), tfad::HistogramKind::EqualWidth);
  const auto                bins = tfad::EqualWidthHistogram(values.data(), values.size());
  ASSERT_EQ(equal.segmentCount, bins.size());
  for (std::size_t k = 0; k < bins.size(); ++k)
  {
    EXPECT_EQ(equal.segments[k].low, bins[k].low);
    EXPECT_EQ(equal.segments[k].count, bins[k].count);
  }
  EXPECT_FLOAT_EQ(equal.average, 15.0f);
  EXPECT_EQ(tfad::DescribeValues(values.data(), values.size()).segmentCount,
            tfad::SimplifiedHistogram(values.data(), values.size()).size());
}

TEST(BlockMetadata, DescribesMinimumMaximumAndAverage)
{
  const std::vector<std::int16_t> values{ -5, 0, 5, 10, 40 };
  const tfad::BlockMetadata       m = tfad::DescribeValues(values.data(), values.size());
  EXPECT_EQ(m.minimum, -5);
  EXPECT_EQ(m.maximum, 40);
  EXPECT_FLOAT_EQ(m.average, 10.0f);
  EXPECT_FALSE(m.IsConstant());
  EXPECT_EQ(m.segmentCount, 5u);
}

TEST(EqualWidthHistogram, TwelveBinsOfEqualWidthCoverTheRangeWithExactCounts)
{
  std::vector<std::int16_t> values;
  for (int v = -100; v <= 139; ++v) // 240 values: bins of 20
  {
    for (int n = 0; n < (v < 0 ? 1 : 3); ++n)
    {
      values.push_back(static_cast<std::int16_t>(v));
    }
  }
  const auto bins = tfad::EqualWidthHistogram(values.data(), values.size());
  ASSERT_EQ(bins.size(), 12u);
  EXPECT_EQ(bins[0].low, -100);
  EXPECT_EQ(bins[0].high, -81);
  EXPECT_EQ(bins[11].high, 139);
  EXPECT_EQ(bins[0].count, 20u);
  EXPECT_EQ(bins[5].count, 60u);
  // Narrow ranges: a bin per value; 13 values: bins of 2, the last one narrower.
  const std::vector<std::int16_t> narrow{ 5, 5, 7 };
  EXPECT_EQ(tfad::EqualWidthHistogram(narrow.data(), narrow.size()).size(), 3u);
  EXPECT_EQ(tfad::EqualWidthBinsOf(0, 12).count, 7u);
  EXPECT_EQ(tfad::EqualWidthBinsOf(0, 12).width, 2);
  EXPECT_EQ(tfad::EqualWidthBinsOf(-32768, 32767).count, 12u);
}
