#ifndef tfadThreadCountScope_h
#define tfadThreadCountScope_h

#include "tfadParallel.h"

namespace tfad::test
{
/** Sets the shared pool's thread count for a scope (a test comparing counts) and restores it. */
class ThreadCountScope
{
public:
  explicit ThreadCountScope(unsigned count)
    : m_Previous(ThreadCount())
  {
    SetThreadCount(count);
  }
  ~ThreadCountScope() { SetThreadCount(m_Previous); }
  ThreadCountScope(const ThreadCountScope &) = delete;
  ThreadCountScope & operator=(const ThreadCountScope &) = delete;

private:
  unsigned m_Previous;
};
} // namespace tfad::test

#endif
