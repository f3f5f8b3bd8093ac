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
