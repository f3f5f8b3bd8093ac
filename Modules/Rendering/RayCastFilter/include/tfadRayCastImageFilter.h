#ifndef tfadRayCastImageFilter_h
#define tfadRayCastImageFilter_h

#include "tfadRayCaster.h"
#include "tfadStoredValueEncoding.h"
#include "tfadTransferFunction.h"

#include <itkImage.h>
#include <itkImageToImageFilter.h>
#include <itkRGBAPixel.h>

#include <memory>

namespace tfad
{
/** \class RayCastImageFilter
 * \brief Direct volume rendering of a 3D image of stored values into a 2D RGBA image.
 *
 * A thin ITK adapter over tfad::RayCaster: the input's spacing, origin and direction place
 * it in physical space; the camera, transfer function (applied to slope * stored +
 * intercept of the encoding) and settings say what to render. The output is premultiplied
 * linear RGBA, Width x Height pixels, row 0 at the top. Multi-threaded over image rows; the
 * image is identical for any number of threads.
 */
class RayCastImageFilter
  : public itk::ImageToImageFilter<itk::Image<std::int16_t, 3>, itk::Image<itk::RGBAPixel<float>, 2>>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(RayCastImageFilter);

  using Self = RayCastImageFilter;
  using Superclass = itk::ImageToImageFilter<itk::Image<std::int16_t, 3>, itk::Image<itk::RGBAPixel<float>, 2>>;
  using Pointer = itk::SmartPointer<Self>;
  using InputImageType = itk::Image<std::int16_t, 3>;
  using OutputImageType = itk::Image<itk::RGBAPixel<float>, 2>;

  itkNewMacro(Self)
  itkTypeMacro(RayCastImageFilter, ImageToImageFilter)

  void SetTransferFunction(const TransferFunction & tf);
  void SetEncoding(const StoredValueEncoding & encoding);
  void SetCamera(const Camera & camera);
  void SetSettings(const RenderSettings & settings);
  const RenderSettings & GetSettings() const { return m_Settings; }

protected:
  RayCastImageFilter();
  ~RayCastImageFilter() override = default;

  void GenerateOutputInformation() override;
  void GenerateInputRequestedRegion() override;
  void EnlargeOutputRequestedRegion(itk::DataObject * output) override;
  void BeforeThreadedGenerateData() override;
  void DynamicThreadedGenerateData(const OutputImageRegionType & region) override;
  void PrintSelf(std::ostream & os, itk::Indent indent) const override;

private:
  TransferFunction                       m_TransferFunction;
  StoredValueEncoding                    m_Encoding;
  Camera                                 m_Camera;
  RenderSettings                         m_Settings;
  std::unique_ptr<TransferFunctionTable> m_Table;
  std::unique_ptr<RayCaster>             m_Caster;
};

} // namespace tfad

#endif
