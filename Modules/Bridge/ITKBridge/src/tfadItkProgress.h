#ifndef tfadItkProgress_h
#define tfadItkProgress_h

#include <itkProcessObject.h>

#include <atomic>
#include <thread>

namespace tfad
{
/** \brief Progress of work that several threads share, reported as ITK expects it.
 *
 * Any thread may say how far the work has come; ITK's ProgressEvent goes out from the thread
 * that made this object (the one updating the filter) only, and never goes backwards. ITK
 * 5.2's TotalProgressReporter adds float increments into a fixed-point counter that can wrap
 * past 1 (progress read 0.99, then 0.00); this sets the fraction instead.
 */
class SharedProgress
{
public:
  /** Reports fractions of this work as filter progress from `start` to `end`. */
  SharedProgress(itk::ProcessObject * filter, float start = 0.0f, float end = 1.0f);

  /** The share of this work done so far (0..1), from any thread. */
  void Reached(double fraction);

private:
  itk::ProcessObject * m_Filter;
  float                m_Start, m_End;
  std::thread::id      m_Reporter;
  std::atomic<float>   m_Reached{ 0.0f };
};

} // namespace tfad

#endif
