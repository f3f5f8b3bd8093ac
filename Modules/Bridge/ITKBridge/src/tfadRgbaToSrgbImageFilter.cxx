#include "tfadRgbaToSrgbImageFilter.h"

#include "tfadDisplayColor.h"

#include <itkImageRegionConstIterator.h>
#include <itkImageRegionIterator.h>

namespace tfad
{
RgbaToSrgbImageFilter::RgbaToSrgbImageFilter()
{
  m_Background.Fill(0.0);
  this->DynamicMultiThreadingOn(); // the threader reports progress by work unit
}

void
RgbaToSrgbImageFilter::DynamicThreadedGenerateData(const OutputImageRegionType & region)
{
  const std::array<double, 3>                      background{ m_Background[0], m_Background[1], m_Background[2] };
  itk::ImageRegionConstIterator<InputImageType>    in(this->GetInput(), region);
  itk::ImageRegionIterator<OutputImageType>        out(this->GetOutput(), region);
  for (; !in.IsAtEnd(); ++in, ++out)
  {
    const auto  rgba = in.Get();
    const float pixel[4]{ rgba.GetRed(), rgba.GetGreen(), rgba.GetBlue(), rgba.GetAlpha() };
    const auto  srgb = CompositeToSrgb8(pixel, background);
    out.Set(OutputImageType::PixelType(srgb.data()));
  }
}

void
RgbaToSrgbImageFilter::PrintSelf(std::ostream & os, itk::Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Background: " << m_Background << '\n';
}

} // namespace tfad
