#ifndef tfadRgbaToSrgbImageFilter_h
#define tfadRgbaToSrgbImageFilter_h

#include <itkFixedArray.h>
#include <itkImage.h>
#include <itkImageToImageFilter.h>
#include <itkRGBAPixel.h>
#include <itkRGBPixel.h>

namespace tfad
{
/** \class RgbaToSrgbImageFilter
 * \brief Premultiplied linear float RGBA (RayCastImageFilter's output) to 8-bit sRGB for display.
 *
 * Each pixel is composited over the background (linear RGB, black by default) and encoded
 * with the sRGB transfer function, as `tfad render` writes its PNG; a pipeline can end in
 * itk::ImageFileWriter to a PNG.
 */
class RgbaToSrgbImageFilter
  : public itk::ImageToImageFilter<itk::Image<itk::RGBAPixel<float>, 2>, itk::Image<itk::RGBPixel<std::uint8_t>, 2>>
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(RgbaToSrgbImageFilter);

  using Self = RgbaToSrgbImageFilter;
  using Superclass =
    itk::ImageToImageFilter<itk::Image<itk::RGBAPixel<float>, 2>, itk::Image<itk::RGBPixel<std::uint8_t>, 2>>;
  using Pointer = itk::SmartPointer<Self>;
  using ConstPointer = itk::SmartPointer<const Self>;
  using InputImageType = itk::Image<itk::RGBAPixel<float>, 2>;
  using OutputImageType = itk::Image<itk::RGBPixel<std::uint8_t>, 2>;
  using OutputImageRegionType = OutputImageType::RegionType;
  using BackgroundType = itk::FixedArray<double, 3>;

  itkNewMacro(Self)
  itkTypeMacro(RgbaToSrgbImageFilter, ImageToImageFilter)

  itkSetMacro(Background, BackgroundType);
  itkGetConstMacro(Background, BackgroundType);

protected:
  RgbaToSrgbImageFilter();
  ~RgbaToSrgbImageFilter() override = default;

  void DynamicThreadedGenerateData(const OutputImageRegionType & region) override;
  void PrintSelf(std::ostream & os, itk::Indent indent) const override;

private:
  BackgroundType m_Background;
};

} // namespace tfad

#endif
