#ifndef tfadProgressRecorder_h
#define tfadProgressRecorder_h

#include <itkCommand.h>
#include <itkProcessObject.h>

#include <vector>

namespace tfad::test
{
/** Records the progress of every ProgressEvent an ITK filter sends. */
class ProgressRecorder
{
public:
  explicit ProgressRecorder(itk::ProcessObject * filter)
  {
    auto observer = itk::CStyleCommand::New();
    observer->SetClientData(&m_Progress);
    observer->SetCallback([](itk::Object * caller, const itk::EventObject &, void * data) {
      static_cast<std::vector<float> *>(data)->push_back(static_cast<itk::ProcessObject *>(caller)->GetProgress());
    });
    filter->AddObserver(itk::ProgressEvent(), observer);
  }
  const std::vector<float> & Progress() const { return m_Progress; }

private:
  std::vector<float> m_Progress;
};
} // namespace tfad::test

#endif
