#ifndef tfadParallel_h
#define tfadParallel_h

#include <cstddef>
#include <functional>

namespace tfad
{
/** \brief The number of threads every parallel loop of the toolkit uses.
 *
 * One pool of worker threads serves the whole process; it is made on first use. The count
 * starts as ITK's does: ITK_GLOBAL_DEFAULT_NUMBER_OF_THREADS when set, else the hardware's
 * threads. The ITK bridge's tfad::SetNumberOfThreads sets it and ITK's global default together.
 */
unsigned ThreadCount();

/** Sets the pool's thread count (1 .. 1024; throws std::invalid_argument otherwise). Not from inside a loop. */
void SetThreadCount(unsigned count);

/** \brief Calls `body(i)` for every i in [begin, end) on the shared pool.
 *
 * Items are handed out from a shared counter in chunks of about 1/64 of a thread's share
 * (one at a time for short loops), so uneven items balance.
 * Results must not depend on which thread runs an item (they are then identical for
 * any thread count). The first exception thrown by a body is rethrown after all
 * threads have stopped; remaining items are then skipped. A loop started inside another
 * loop's body, or while another thread's loop holds the pool, runs on the calling thread.
 */
void ParallelFor(std::size_t begin, std::size_t end, const std::function<void(std::size_t)> & body);

} // namespace tfad

#endif
