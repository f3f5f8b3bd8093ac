#ifndef tfadProgressBar_h
#define tfadProgressBar_h

#include "tfadProgress.h"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace tfad
{
/** \brief Progress on stderr for work that takes over a second.
 *
 * On a terminal, one line redrawn in place; otherwise a plain line every 10%. Nothing is
 * shown for work that finishes within a second. Callable from any thread: threads that
 * finish parts in one order may report in another, so a fraction below one already heard
 * is ignored and the bar never goes backwards.
 */
class ProgressBar
{
public:
  /** On stderr; `out` and `quiet` (how long nothing is shown) for tests. */
  explicit ProgressBar(std::string label, std::FILE * out = stderr,
                       std::chrono::milliseconds quiet = std::chrono::seconds(1));
  ~ProgressBar();

  void             Update(double fraction);
  ProgressCallback Callback();

private:
  std::string                           m_Label;
  std::FILE *                           m_Out;
  std::chrono::steady_clock::time_point m_ShowFrom;
  std::mutex                            m_Mutex;
  bool                                  m_Terminal;
  bool                                  m_Shown = false;
  int                                   m_LastShown = -1;
  double                                m_Highest = 0;
};

} // namespace tfad

#endif
