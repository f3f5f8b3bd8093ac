#include "tfadProgressBar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace tfad
{
ProgressBar::ProgressBar(std::string label, std::FILE * out, std::chrono::milliseconds quiet)
  : m_Label(std::move(label))
  , m_Out(out)
  , m_ShowFrom(std::chrono::steady_clock::now() + quiet)
  , m_Terminal(::isatty(::fileno(out)) == 1)
{}

ProgressBar::~ProgressBar()
{
  if (m_Shown && m_Terminal)
  {
    std::fputc('\n', m_Out);
  }
}

void
ProgressBar::Update(double fraction)
{
  std::lock_guard<std::mutex> lock(m_Mutex);
  if (fraction < m_Highest)
  {
    return;
  }
  m_Highest = fraction;
  if (std::chrono::steady_clock::now() < m_ShowFrom)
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
    std::fprintf(m_Out, "\r%s [%s%s] %3d%%", m_Label.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), percent);
  }
  else
  {
    if (percent / 10 == m_LastShown / 10 && m_LastShown >= 0)
    {
      return;
    }
    std::fprintf(m_Out, "%s: %d%%\n", m_Label.c_str(), percent / 10 * 10);
  }
  m_LastShown = percent;
  std::fflush(m_Out);
}

ProgressCallback
ProgressBar::Callback()
{
  return [this](double fraction) { Update(fraction); };
}

} // namespace tfad
