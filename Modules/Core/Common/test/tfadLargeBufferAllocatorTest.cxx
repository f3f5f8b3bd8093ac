#include "tfadLargeBufferAllocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

TEST(LargeBufferAllocator, LargeBuffersAreAlignedToHugePagesAndValueInitialisedLikeAnyVector)
{
  using Buffer = std::vector<std::int16_t, tfad::LargeBufferAllocator<std::int16_t>>;
  for (const std::size_t count : { std::size_t(0), std::size_t(1), std::size_t(1000), std::size_t(3) << 20 })
  {
    Buffer buffer(count, 7);
    EXPECT_TRUE(std::all_of(buffer.begin(), buffer.end(), [](std::int16_t v) { return v == 7; })) << count;
    if (count * sizeof(std::int16_t) >= tfad::LargeBufferAllocator<std::int16_t>::kHugePage)
    {
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(buffer.data()) % tfad::LargeBufferAllocator<std::int16_t>::kHugePage, 0u);
    }
    buffer.resize(count + 5, -3); // reallocates across the small/large boundary
    EXPECT_EQ(buffer.back(), -3);
    Buffer moved = std::move(buffer);
    EXPECT_EQ(moved.size(), count + 5);
  }
}

namespace
{
/** Counts its constructions and destructions. */
struct Counted
{
  static inline int alive = 0;
  int               value = 5; // a default member initialiser: default-initialisation runs it
  Counted() { ++alive; }
  ~Counted() { --alive; }
};
} // namespace

TEST(LargeBufferAllocator, ALargeArrayConstructsDestroysAndMovesItsElements)
{
  const std::size_t count = (std::size_t(3) << 20) / sizeof(Counted); // beyond a huge page
  {
    tfad::LargeArray<Counted> first(count), second(2);
    EXPECT_EQ(Counted::alive, int(count) + 2);
    EXPECT_EQ(first[count - 1].value, 5);
    first[0].value = 9;
    std::swap(first, second);
    EXPECT_EQ(second[0].value, 9);
    EXPECT_EQ(Counted::alive, int(count) + 2);
    tfad::LargeArray<Counted> third(std::move(second));
    EXPECT_EQ(third[0].value, 9);
  }
  EXPECT_EQ(Counted::alive, 0);
}
