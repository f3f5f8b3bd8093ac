#include "tfadParallel.h"
#include "tfadThreadCountScope.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

using tfad::test::ThreadCountScope;

TEST(ParallelFor, VisitsEveryItemOnce)
{
  // Short loops go item by item, long ones in chunks (here of 223 items with 7 threads, the
  // last one cut short).
  for (unsigned threads : { 1u, 2u, 7u })
    for (std::size_t items : { 1000u, 100003u })
    {
      const ThreadCountScope        scope(threads);
      std::vector<std::atomic<int>> visits(items + 5);
      tfad::ParallelFor(5, visits.size(), [&](std::size_t i) { ++visits[i]; });
      for (std::size_t i = 0; i < visits.size(); ++i)
      {
        ASSERT_EQ(visits[i].load(), i < 5 ? 0 : 1) << "item " << i << " of " << items << " with " << threads << " threads";
      }
    }
}

TEST(ParallelFor, EmptyRangeRunsNothing)
{
  int calls = 0;
  tfad::ParallelFor(5, 5, [&](std::size_t) { ++calls; });
  tfad::ParallelFor(6, 5, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, RethrowsTheBodysException)
{
  const ThreadCountScope scope(3);
  EXPECT_THROW(tfad::ParallelFor(0, 100,
                                 [](std::size_t i) {
                                   if (i == 42)
                                   {
                                     throw std::runtime_error("item 42");
                                   }
                                 }),
               std::runtime_error);
  // The pool stays usable after a failed loop.
  std::atomic<int> sum{ 0 };
  tfad::ParallelFor(0, 10, [&](std::size_t i) { sum += int(i); });
  EXPECT_EQ(sum.load(), 45);
}

TEST(ParallelFor, ThePoolsThreadsAreReusedAcrossLoops)
{
  // A pool of 3 is the caller and two workers: however many loops run, no more than three
  // distinct threads ever run items (a pool started per call would show up to 1 + 2 per loop).
  const ThreadCountScope      scope(3);
  std::mutex                  mutex;
  std::set<std::thread::id>   runners;
  for (int loop = 0; loop < 5; ++loop)
  {
    tfad::ParallelFor(0, 24, [&](std::size_t) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::lock_guard<std::mutex> lock(mutex);
      runners.insert(std::this_thread::get_id());
    });
  }
  EXPECT_LE(runners.size(), 3u);
  EXPECT_GE(runners.size(), 2u); // the workers took part
}

TEST(ParallelFor, ALoopInsideALoopRunsInline)
{
  const ThreadCountScope        scope(2);
  std::vector<std::atomic<int>> visits(20 * 30);
  tfad::ParallelFor(0, 20, [&](std::size_t i) {
    tfad::ParallelFor(0, 30, [&](std::size_t j) { ++visits[i * 30 + j]; });
  });
  for (const auto & v : visits)
  {
    ASSERT_EQ(v.load(), 1);
  }
}

TEST(ThreadCount, OutOfRangeCountsAreRefused)
{
  EXPECT_THROW(tfad::SetThreadCount(0), std::invalid_argument);
  EXPECT_THROW(tfad::SetThreadCount(1025), std::invalid_argument);
  EXPECT_GE(tfad::ThreadCount(), 1u);
}
