#include "tfadItkThreads.h"

#include "tfadParallel.h"

#include <itkMultiThreaderBase.h>

namespace tfad
{
unsigned
SetNumberOfThreads(unsigned count)
{
  SetThreadCount(count);
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(count);
  return ThreadCount();
}

} // namespace tfad
