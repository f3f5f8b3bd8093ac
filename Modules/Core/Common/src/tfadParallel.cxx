#include "tfadParallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace tfad
{
namespace
{
constexpr unsigned kMaxThreads = 1024;
/** Items are handed out in chunks, about this many per thread: one shared counter per item
 *  cost ~1 ms per loop over the 32k blocks of a 512^3 volume (2 threads), and 64 chunks a
 *  thread still balance uneven items. Loops of fewer items than that go one at a time. */
constexpr std::size_t kChunksPerThread = 64;

unsigned
DefaultThreadCount()
{
  if (const char * text = std::getenv("ITK_GLOBAL_DEFAULT_NUMBER_OF_THREADS"))
  {
    char *              end = nullptr;
    const unsigned long value = std::strtoul(text, &end, 10);
    if (end != text && *end == '\0' && value >= 1)
    {
      return static_cast<unsigned>(std::min<unsigned long>(value, kMaxThreads));
    }
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

/** True on a pool worker and on a thread running a loop's items: loops inside run inline. */
thread_local bool t_InLoop = false;

/** Persistent workers that run one loop at a time beside the calling thread. */
class ThreadPool
{
public:
  ~ThreadPool() { Stop(); }

  unsigned Count() const { return m_Count; }

  void SetCount(unsigned count)
  {
    std::lock_guard<std::mutex> lock(m_Submit);
    if (count != m_Count)
    {
      Stop();
      m_Count = count;
    }
  }

  /** Runs the loop on the pool; false if the pool is busy with another thread's loop. */
  bool TryRun(std::size_t begin, std::size_t end, const std::function<void(std::size_t)> & body)
  {
    std::unique_lock<std::mutex> submit(m_Submit, std::try_to_lock);
    if (!submit.owns_lock())
    {
      return false;
    }
    if (m_Count <= 1 || end - begin <= 1)
    {
      RunInline(begin, end, body);
      return true;
    }
    Start();
    {
      std::lock_guard<std::mutex> lock(m_Mutex);
      m_Body = &body;
      m_Next = begin;
      m_End = end;
      m_Chunk = std::max<std::size_t>(1, (end - begin) / (std::size_t(m_Count) * kChunksPerThread));
      m_Failed = false;
      m_Error = nullptr;
      m_Pending = m_Workers.size();
      ++m_Generation;
    }
    m_Wake.notify_all();
    t_InLoop = true;
    Work();
    t_InLoop = false;
    std::unique_lock<std::mutex> lock(m_Mutex);
    m_Done.wait(lock, [this] { return m_Pending == 0; });
    m_Body = nullptr;
    if (m_Error)
    {
      std::rethrow_exception(m_Error);
    }
    return true;
  }

  static void RunInline(std::size_t begin, std::size_t end, const std::function<void(std::size_t)> & body)
  {
    const bool outer = t_InLoop;
    t_InLoop = true;
    try
    {
      for (std::size_t i = begin; i < end; ++i)
      {
        body(i);
      }
    }
    catch (...)
    {
      t_InLoop = outer;
      throw;
    }
    t_InLoop = outer;
  }

private:
  void Start()
  {
    if (!m_Workers.empty())
    {
      return;
    }
    m_Stopping = false;
    for (unsigned t = 1; t < m_Count; ++t)
    {
      m_Workers.emplace_back([this] { WorkerLoop(); });
    }
  }

  void Stop()
  {
    {
      std::lock_guard<std::mutex> lock(m_Mutex);
      m_Stopping = true;
    }
    m_Wake.notify_all();
    for (std::thread & worker : m_Workers)
    {
      worker.join();
    }
    m_Workers.clear();
  }

  void WorkerLoop()
  {
    t_InLoop = true;
    std::uint64_t seen = 0;
    for (;;)
    {
      {
        std::unique_lock<std::mutex> lock(m_Mutex);
        m_Wake.wait(lock, [&] { return m_Stopping || m_Generation != seen; });
        if (m_Stopping)
        {
          return;
        }
        seen = m_Generation;
      }
      Work();
      std::lock_guard<std::mutex> lock(m_Mutex);
      if (--m_Pending == 0)
      {
        m_Done.notify_one();
      }
    }
  }

  /** Takes chunks of items until none are left or one has failed. */
  void Work()
  {
    const std::size_t chunk = m_Chunk;
    for (std::size_t first = m_Next.fetch_add(chunk); first < m_End && !m_Failed; first = m_Next.fetch_add(chunk))
    {
      try
      {
        for (std::size_t i = first, last = std::min(first + chunk, m_End); i < last && !m_Failed; ++i)
        {
          (*m_Body)(i);
        }
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(m_Mutex);
        if (!m_Error)
        {
          m_Error = std::current_exception();
        }
        m_Failed = true;
      }
    }
  }

  std::mutex               m_Submit; ///< held for a whole loop, and to change the count
  std::atomic<unsigned>    m_Count{ DefaultThreadCount() };
  std::vector<std::thread> m_Workers;

  std::mutex                                m_Mutex; ///< guards the fields below that are not atomic
  std::condition_variable                   m_Wake, m_Done;
  bool                                      m_Stopping = false;
  std::uint64_t                             m_Generation = 0;
  std::size_t                               m_Pending = 0;
  const std::function<void(std::size_t)> *  m_Body = nullptr;
  std::atomic<std::size_t>                  m_Next{ 0 };
  std::size_t                               m_End = 0;
  std::size_t                               m_Chunk = 1;
  std::atomic<bool>                         m_Failed{ false };
  std::exception_ptr                        m_Error;
};

ThreadPool &
Pool()
{
  static ThreadPool pool;
  return pool;
}
} // namespace

unsigned
ThreadCount()
{
  return Pool().Count();
}

void
SetThreadCount(unsigned count)
{
  if (count < 1 || count > kMaxThreads)
  {
    throw std::invalid_argument("the thread count must be 1 to " + std::to_string(kMaxThreads) + ", not " +
                                std::to_string(count));
  }
  Pool().SetCount(count);
}

void
ParallelFor(std::size_t begin, std::size_t end, const std::function<void(std::size_t)> & body)
{
  if (end <= begin)
  {
    return;
  }
  if (t_InLoop || !Pool().TryRun(begin, end, body))
  {
    ThreadPool::RunInline(begin, end, body);
  }
}

} // namespace tfad
