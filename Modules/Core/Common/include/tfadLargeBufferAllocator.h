#ifndef tfadLargeBufferAllocator_h
#define tfadLargeBufferAllocator_h

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <utility>

#if defined(__linux__)
#  include <sys/mman.h>
#endif

namespace tfad
{
/** \brief An allocator for buffers of many megabytes: aligned to 2 MiB and backed by transparent
 *  huge pages where the system offers them (Linux, `madvise`).
 *
 * Touching a fresh buffer costs a page fault per 4 KiB page; on a virtual machine that is most of
 * the cost of filling it (measured: 100 ms to zero 45 MB in 4 KiB pages, 3.5 ms in 2 MiB ones).
 * Smaller buffers come from the ordinary heap.
 */
template <typename T>
struct LargeBufferAllocator
{
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t(1) << 21;

  LargeBufferAllocator() = default;
  template <typename U>
  LargeBufferAllocator(const LargeBufferAllocator<U> &) noexcept
  {}

  T * allocate(std::size_t count)
  {
    if (count > std::size_t(-1) / sizeof(T))
    {
      throw std::bad_array_new_length();
    }
    const std::size_t bytes = count * sizeof(T);
    if (bytes < kHugePage)
    {
      return static_cast<T *>(::operator new(bytes));
    }
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void *            memory = std::aligned_alloc(kHugePage, rounded);
    if (memory == nullptr)
    {
      throw std::bad_alloc();
    }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(memory, rounded, MADV_HUGEPAGE); // advice only: without huge pages the buffer works the same
#endif
    return static_cast<T *>(memory);
  }

  void deallocate(T * memory, std::size_t count) noexcept
  {
    if (count * sizeof(T) < kHugePage)
    {
      ::operator delete(memory);
    }
    else
    {
      std::free(memory);
    }
  }

  template <typename U>
  bool operator==(const LargeBufferAllocator<U> &) const noexcept
  {
    return true;
  }
  template <typename U>
  bool operator!=(const LargeBufferAllocator<U> &) const noexcept
  {
    return false;
  }
};

/** \brief `count` default-initialised T in LargeBufferAllocator's memory: a scratch buffer of
 *  many megabytes whose elements are written before they are read, so nothing zeroes it. */
template <typename T>
class LargeArray
{
public:
  explicit LargeArray(std::size_t count)
    : m_Count(count)
    , m_Data(LargeBufferAllocator<T>().allocate(count))
  {
    std::uninitialized_default_construct_n(m_Data, count);
  }
  ~LargeArray()
  {
    if (m_Data)
    {
      std::destroy_n(m_Data, m_Count);
      LargeBufferAllocator<T>().deallocate(m_Data, m_Count);
    }
  }
  LargeArray(LargeArray && other) noexcept
    : m_Count(std::exchange(other.m_Count, 0))
    , m_Data(std::exchange(other.m_Data, nullptr))
  {}
  LargeArray & operator=(LargeArray && other) noexcept
  {
    std::swap(m_Count, other.m_Count);
    std::swap(m_Data, other.m_Data);
    return *this;
  }
  LargeArray(const LargeArray &) = delete;
  LargeArray & operator=(const LargeArray &) = delete;

  T &       operator[](std::size_t i) { return m_Data[i]; }
  const T & operator[](std::size_t i) const { return m_Data[i]; }

private:
  std::size_t m_Count;
  T *         m_Data;
};

} // namespace tfad

#endif
