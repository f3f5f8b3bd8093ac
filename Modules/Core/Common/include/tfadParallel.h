#ifndef tfadParallel_h
#define tfadParallel_h

#include <cstddef>
#include <functional>

namespace tfad
{
/** \brief Calls `body(i)` for every i in [begin, end) on up to `threads` threads.
 *
 * Items are handed out one at a time from a shared counter, so uneven items balance.
 * Results must not depend on which thread runs an item (they are then identical for
 * any thread count). The first exception thrown by a body is rethrown after all
 * threads have stopped; remaining items are then skipped.
 */
void ParallelFor(std::size_t begin, std::size_t end, unsigned threads, const std::function<void(std::size_t)> & body);

/** The number of hardware threads, at least 1. */
unsigned HardwareThreads();

} // namespace tfad

#endif
