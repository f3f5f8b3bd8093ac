#ifndef tfadLargeBufferAllocator_h
#define tfadLargeBufferAllocator_h

#include <cstddef>
#include <cstdlib>
#include <new>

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

} // namespace tfad

#endif
