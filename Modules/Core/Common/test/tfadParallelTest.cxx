#include "tfadParallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <vector>

TEST(ParallelFor, VisitsEveryItemOnce)
{
  for (unsigned threads : { 1u, 2u, 7u })
  {
    std::vector<std::atomic<int>> visits(1000);
    tfad::ParallelFor(0, visits.size(), threads, [&](std::size_t i) { ++visits[i]; });
    for (std::size_t i = 0; i < visits.size(); ++i)
    {
      ASSERT_EQ(visits[i].load(), 1) << "item " << i << " with " << threads << " threads";
    }
  }
}

TEST(ParallelFor, EmptyRangeRunsNothing)
{
  int calls = 0;
  tfad::ParallelFor(5, 5, 4, [&](std::size_t) { ++calls; });
  tfad::ParallelFor(6, 5, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, RethrowsTheBodysException)
{
  EXPECT_THROW(tfad::ParallelFor(0, 100, 3,
                                 [](std::size_t i) {
                                   if (i == 42)
                                   {
                                     throw std::runtime_error("item 42");
                                   }
                                 }),
               std::runtime_error);
}
