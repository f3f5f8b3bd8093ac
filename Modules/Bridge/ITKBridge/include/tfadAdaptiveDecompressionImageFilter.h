#ifndef tfadAdaptiveDecompressionImageFilter_h
#define tfadAdaptiveDecompressionImageFilter_h

#include "tfadLodSelector.h"
#include "tfadVirtuallyLosslessSearch.h"

#include <itkImage.h>
#include <itkImageSource.h>

#include <memory>
#include <optional>

namespace tfad
{
/** \class AdaptiveDecompressionImageFilter
 * \brief Decodes a `.tfad` sidecar with a level per block chosen by the TF and the viewpoint.
 *
 * Output 0 is the volume of stored values with each block reconstructed at its level and
 * expanded to 16^3; discarded blocks are not read and hold a transparent value of theirs as
 * a stand-in (DecodeSelection), so renderers see empty space there. Output 1 (GetLevelMap)
 * is the side of each block's level (0 = discarded) over the block grid, a sample at each
 * block's centre. Blocks are decoded whole, so the output is produced whole.
 *
 * A selection session is kept across updates: a new view direction redoes occlusion and
 * the queue only, a new ratio the queue only (docs/Method.md, "Occlusion"). The
 * sidecar's encoding and tags travel in the output's meta-data dictionary as TFADImageIO
 * puts them, so a RayCastImageFilter downstream applies the right rescale. The pixel types
 * are the codec's: int16 stored values, and the level sides as bytes.
 */
class AdaptiveDecompressionImageFilter : public itk::ImageSource<itk::Image<std::int16_t, 3>>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(AdaptiveDecompressionImageFilter);

  using Self = AdaptiveDecompressionImageFilter;
  using Superclass = itk::ImageSource<itk::Image<std::int16_t, 3>>;
  using Pointer = itk::SmartPointer<Self>;
  using ConstPointer = itk::SmartPointer<const Self>;
  using OutputImageType = itk::Image<std::int16_t, 3>;
  using LevelMapType = itk::Image<std::uint8_t, 3>;
  using VectorType = itk::Vector<double, 3>;

  itkNewMacro(Self)
  itkTypeMacro(AdaptiveDecompressionImageFilter, ImageSource)

  /** Opens the sidecar at `fileName` (a new selection session). */
  void SetFileName(const std::string & fileName);
  /** Shares an open sidecar (a new selection session). */
  void SetSidecar(std::shared_ptr<const SidecarReader> reader);

  void SetTransferFunction(const TransferFunction & tf);
  /** Scheme, target ratio, occlusion mode and constants. */
  void SetLodSettings(const LodSettings & settings);
  itkGetConstReferenceMacro(LodSettings, LodSettings);
  /** From the viewer into the scene, in physical space (any length). */
  itkSetMacro(ViewDirection, VectorType);
  itkGetConstMacro(ViewDirection, VectorType);
  /** The render's sampling step in mm, which occlusion counts samples with (default 0.5). */
  itkSetClampMacro(RenderStep, double, 1e-6, itk::NumericTraits<double>::max());
  itkGetConstMacro(RenderStep, double);
  /** How the render composites (default emission): MIP and MinIP take no occlusion. */
  itkSetEnumMacro(Compositing, Compositing);
  itkGetEnumMacro(Compositing, Compositing);

  /** Virtually lossless verified by this render (SearchVirtuallyLossless): the camera the
   *  volume will be seen with, the render's settings and background; its view direction
   *  replaces ViewDirection. Without one (the default, or after ClearVerificationRender),
   *  virtually lossless is the per-block estimate (kVirtuallyLosslessDeltaE). */
  void SetVerificationRender(const Camera & camera, const RenderSettings & settings,
                             const std::array<double, 3> & background = { 0, 0, 0 });
  void ClearVerificationRender();

  LevelMapType * GetLevelMap();

  const SelectionOutcome &      GetOutcome() const { return m_Outcome; }
  itkGetConstMacro(DecodeMilliseconds, double);
  const LodSelector::Counters & GetStageCounts() const;

protected:
  AdaptiveDecompressionImageFilter();
  ~AdaptiveDecompressionImageFilter() override = default;

  using DataObjectPointerArraySizeType = itk::ProcessObject::DataObjectPointerArraySizeType;
  itk::DataObject::Pointer MakeOutput(DataObjectPointerArraySizeType index) override;
  void                     GenerateOutputInformation() override;
  void                     EnlargeOutputRequestedRegion(itk::DataObject * output) override;
  void                     GenerateData() override;
  void                     PrintSelf(std::ostream & os, itk::Indent indent) const override;

private:
  std::shared_ptr<const SidecarReader> m_Reader;
  std::unique_ptr<LodSelector>         m_Selector;
  TransferFunction                     m_TransferFunction;
  LodSettings                          m_LodSettings;
  VectorType                           m_ViewDirection;
  double                               m_RenderStep = RenderSettings{}.step;
  Compositing                          m_Compositing = Compositing::Emission;
  struct VerificationRender
  {
    Camera                camera;
    RenderSettings        settings;
    std::array<double, 3> background;
  };
  std::optional<VerificationRender>    m_Verification;
  SelectionOutcome                     m_Outcome;
  double                               m_DecodeMilliseconds = 0;
};

} // namespace tfad

#endif
