#include "tfadProgressBar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace tfad
{
ProgressBar::ProgressBar(std::string label)
  : m_Label(std::move(label))
  , m_Start(std::chrono::steady_clock::now())
  , m_Terminal(::isatty(STDERR_FILENO) == 1)
{}

ProgressBar::~ProgressBar()
{
  if (m_Shown && m_Terminal)
  {
    std::fputc('\n', stderr);
  }
}

void
ProgressBar::Update(double fraction)
{
  std::lock_guard<std::mutex> lock(m_Mutex);
  if (std::chrono::steady_clock::now() - m_Start < std::chrono::seconds(1))
  {
    return;
  }
  m_Shown = true;
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  if (m_Terminal)
  {
    if (percent == m_LastShown)
    {
      return;
    }
    constexpr int width = 40;
    const int     filled = percent * width / 100;
    std::fprintf(stderr, "\r%s [%s%s] %3d%%", m_Label.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), percent);
  }
  else
  {
    if (percent / 10 == m_LastShown / 10 && m_LastShown >= 0)
    {
      return;
    }
    std::fprintf(stderr, "%s: %d%%\n", m_Label.c_str(), percent / 10 * 10);
  }
  m_LastShown = percent;
  std::fflush(stderr);
}

ProgressCallback
ProgressBar::Callback()
{
  return [this](double fraction) { Update(fraction); };
}

} // namespace tfad
