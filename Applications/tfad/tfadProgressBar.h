#ifndef tfadProgressBar_h
#define tfadProgressBar_h

#include "tfadProgress.h"

#include <chrono>
#include <mutex>
#include <string>

namespace tfad
{
/** \brief Progress on stderr for work that takes over a second.
 *
 * On a terminal, one line redrawn in place; otherwise a plain line every 10%. Nothing is
 * shown for work that finishes within a second. Callable from any thread.
 */
class ProgressBar
{
public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();

  void             Update(double fraction);
  ProgressCallback Callback();

private:
  std::string                           m_Label;
  std::chrono::steady_clock::time_point m_Start;
  std::mutex                            m_Mutex;
  bool                                  m_Terminal;
  bool                                  m_Shown = false;
  int                                   m_LastShown = -1;
};

} // namespace tfad

#endif
