#include "tfadRangeCache.h"

#include <gtest/gtest.h>

#include <numeric>

namespace
{
std::vector<std::uint8_t>
Bytes(std::uint64_t offset, std::uint64_t length)
{
  std::vector<std::uint8_t> bytes(length);
  std::iota(bytes.begin(), bytes.end(), std::uint8_t(offset));
  return bytes;
}

void
Insert(tfad::RangeCache & cache, std::uint64_t offset, std::uint64_t length)
{
  const auto bytes = Bytes(offset, length);
  cache.Insert(offset, bytes.data(), length);
}

std::vector<std::pair<std::uint64_t, std::uint64_t>>
Pairs(const std::vector<tfad::ByteRange> & ranges)
{
  std::vector<std::pair<std::uint64_t, std::uint64_t>> pairs;
  for (const auto & r : ranges)
  {
    pairs.emplace_back(r.offset, r.length);
  }
  return pairs;
}
} // namespace

TEST(RangeCache, MissingIsWhatNoSpanHolds)
{
  tfad::RangeCache cache;
  EXPECT_EQ(Pairs(cache.Missing({ { 10, 5 } })), (std::vector<std::pair<std::uint64_t, std::uint64_t>>{ { 10, 5 } }));
  Insert(cache, 10, 10); // [10, 20)
  Insert(cache, 30, 5);  // [30, 35)
  EXPECT_EQ(cache.Bytes(), 15u);
  EXPECT_TRUE(cache.Missing({ { 12, 8 }, { 30, 5 } }).empty());
  using P = std::vector<std::pair<std::uint64_t, std::uint64_t>>;
  EXPECT_EQ(Pairs(cache.Missing({ { 0, 40 } })), (P{ { 0, 10 }, { 20, 10 }, { 35, 5 } }));
  EXPECT_EQ(Pairs(cache.Missing({ { 5, 10 }, { 18, 4 }, { 33, 4 } })), (P{ { 5, 5 }, { 20, 2 }, { 35, 2 } }));
  // Adjacent missing parts merge; so do parts at most `gap` apart (the gap is fetched again).
  EXPECT_EQ(Pairs(cache.Missing({ { 0, 5 }, { 5, 3 } })), (P{ { 0, 8 } }));
  EXPECT_EQ(Pairs(cache.Missing({ { 0, 40 } }, 10)), (P{ { 0, 40 } }));
  EXPECT_EQ(Pairs(cache.Missing({ { 0, 40 } }, 9)), (P{ { 0, 10 }, { 20, 20 } }));
}

TEST(RangeCache, InsertKeepsWhatIsHeldAndCopyNeedsEveryByte)
{
  tfad::RangeCache cache;
  Insert(cache, 10, 10);
  Insert(cache, 5, 30); // overlaps: only [5, 10) and [20, 35) are added
  EXPECT_EQ(cache.Bytes(), 30u);
  EXPECT_EQ(cache.SpanCount(), 3u);
  std::vector<std::uint8_t> out(30);
  ASSERT_TRUE(cache.Copy(5, 30, out.data())); // across three spans
  EXPECT_EQ(out, Bytes(5, 30));
  std::vector<std::uint8_t> untouched(8, 0xEE);
  EXPECT_FALSE(cache.Copy(30, 8, untouched.data())); // [35, 38) is not held
  EXPECT_EQ(untouched, std::vector<std::uint8_t>(8, 0xEE));
  EXPECT_TRUE(cache.Copy(100, 0, nullptr));
}
