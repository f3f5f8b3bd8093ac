#ifndef tfadProgress_h
#define tfadProgress_h

#include <functional>

namespace tfad
{
/** Receives the completed fraction of a long task, in [0, 1], from any thread. */
using ProgressCallback = std::function<void(double)>;

} // namespace tfad

#endif
