#include "tfadParallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tfad
{
void
ParallelFor(std::size_t begin, std::size_t end, unsigned threads, const std::function<void(std::size_t)> & body)
{
  if (end <= begin)
  {
    return;
  }
  const std::size_t count = end - begin;
  const unsigned    workers = static_cast<unsigned>(std::min<std::size_t>(std::max(threads, 1u), count));
  if (workers == 1)
  {
    for (std::size_t i = begin; i < end; ++i)
    {
      body(i);
    }
    return;
  }

  std::atomic<std::size_t> next{ begin };
  std::atomic<bool>        failed{ false };
  std::exception_ptr       firstError;
  std::mutex               errorMutex;
  auto                     work = [&]() {
    for (std::size_t i = next++; i < end && !failed; i = next++)
    {
      try
      {
        body(i);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(errorMutex);
        if (!firstError)
        {
          firstError = std::current_exception();
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (unsigned t = 1; t < workers; ++t)
  {
    pool.emplace_back(work);
  }
  work();
  for (auto & thread : pool)
  {
    thread.join();
  }
  if (firstError)
  {
    std::rethrow_exception(firstError);
  }
}

unsigned
HardwareThreads()
{
  return std::max(1u, std::thread::hardware_concurrency());
}

} // namespace tfad
