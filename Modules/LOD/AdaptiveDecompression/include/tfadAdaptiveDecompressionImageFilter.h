#ifndef tfadAdaptiveDecompressionImageFilter_h
#define tfadAdaptiveDecompressionImageFilter_h

#include "tfadCamera.h"
#include "tfadLodSelector.h"

#include <itkImage.h>
#include <itkImageSource.h>

#include <memory>

namespace tfad
{
/** \class AdaptiveDecompressionImageFilter
 * \brief Decodes a `.tfad` sidecar with a level per block chosen by the TF and the viewpoint.
 *
 * The output is the volume of stored values with each block reconstructed at its level and
 * expanded to 16^3; discarded blocks are not read and hold a transparent value of theirs as a
 * stand-in (DecodeSelection), so renderers see empty space there. A selection session is
 * kept across updates, so a new camera redoes occlusion and the queue only, a new ratio the
 * queue only (sec. 3.3 of the paper; METHOD.md).
 */
class AdaptiveDecompressionImageFilter : public itk::ImageSource<itk::Image<std::int16_t, 3>>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(AdaptiveDecompressionImageFilter);

  using Self = AdaptiveDecompressionImageFilter;
  using Superclass = itk::ImageSource<itk::Image<std::int16_t, 3>>;
  using Pointer = itk::SmartPointer<Self>;
  using OutputImageType = itk::Image<std::int16_t, 3>;
  using LevelMapType = itk::Image<std::uint8_t, 3>;

  itkNewMacro(Self)
  itkTypeMacro(AdaptiveDecompressionImageFilter, ImageSource)

  void SetSidecar(std::shared_ptr<const SidecarReader> reader);
  /** Scheme, ratio, TF, occlusion; the view direction comes from SetCamera. */
  void SetRequest(const SelectionRequest & request);
  void SetCamera(const Camera & camera);

  const SelectionOutcome &  GetOutcome() const { return m_Outcome; }
  /** The level of each block (0 = discarded) as an image over the block grid. */
  LevelMapType::Pointer     GetLevelMap() const;
  double                    GetDecodeMilliseconds() const { return m_DecodeMs; }
  const LodSelector::Counters & GetStageCounts() const;

protected:
  AdaptiveDecompressionImageFilter() = default;
  ~AdaptiveDecompressionImageFilter() override = default;

  void GenerateOutputInformation() override;
  void GenerateData() override;
  void PrintSelf(std::ostream & os, itk::Indent indent) const override;

private:
  std::shared_ptr<const SidecarReader> m_Reader;
  std::unique_ptr<LodSelector>         m_Selector;
  SelectionRequest                     m_Request;
  SelectionOutcome                     m_Outcome;
  double                               m_DecodeMs = 0;
};

} // namespace tfad

#endif
