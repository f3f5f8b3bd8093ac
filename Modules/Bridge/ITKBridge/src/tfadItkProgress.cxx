#include "tfadItkProgress.h"

namespace tfad
{
SharedProgress::SharedProgress(itk::ProcessObject * filter, float start, float end)
  : m_Filter(filter)
  , m_Start(start)
  , m_End(end)
  , m_Reporter(std::this_thread::get_id())
{}

void
SharedProgress::Reached(double fraction)
{
  const float value = m_Start + (m_End - m_Start) * static_cast<float>(fraction);
  float       seen = m_Reached.load();
  while (value > seen && !m_Reached.compare_exchange_weak(seen, value))
  {
  }
  if (std::this_thread::get_id() == m_Reporter)
  {
    m_Filter->UpdateProgress(m_Reached.load());
  }
}

} // namespace tfad
