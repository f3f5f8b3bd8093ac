#include "tfadRayCastImageFilter.h"

#include "tfadItkImageAdapters.h"

#include <itkTotalProgressReporter.h>

#include <algorithm>

namespace tfad
{
RayCastImageFilter::RayCastImageFilter()
  : m_TransferFunction("transparent", { { 0, 0, 0, 0 } }, { { 0, 0 } })
{
  this->DynamicMultiThreadingOn();
}

void
RayCastImageFilter::SetTransferFunction(const TransferFunction & tf)
{
  m_TransferFunction = tf;
  this->Modified();
}

void
RayCastImageFilter::SetEncoding(const StoredValueEncoding & encoding)
{
  m_Encoding = encoding;
  this->Modified();
}

void
RayCastImageFilter::SetCamera(const Camera & camera)
{
  m_Camera = camera;
  this->Modified();
}

void
RayCastImageFilter::SetSettings(const RenderSettings & settings)
{
  if (settings.width == 0 || settings.height == 0 || !(settings.step > 0))
  {
    itkExceptionMacro(<< "the image needs a size and the sampling step must be positive");
  }
  m_Settings = settings;
  this->Modified();
}

void
RayCastImageFilter::GenerateOutputInformation()
{
  OutputImageType *           output = this->GetOutput();
  OutputImageType::RegionType region;
  region.SetSize({ { m_Settings.width, m_Settings.height } });
  output->SetLargestPossibleRegion(region);
  OutputImageType::SpacingType spacing;
  spacing.Fill(1.0);
  output->SetSpacing(spacing);
}

void
RayCastImageFilter::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  auto * input = const_cast<InputImageType *>(this->GetInput());
  if (input)
  {
    input->SetRequestedRegionToLargestPossibleRegion(); // any ray may cross any voxel
  }
}

void
RayCastImageFilter::EnlargeOutputRequestedRegion(itk::DataObject * output)
{
  Superclass::EnlargeOutputRequestedRegion(output);
  output->SetRequestedRegionToLargestPossibleRegion();
}

void
RayCastImageFilter::BeforeThreadedGenerateData()
{
  const InputImageType * input = this->GetInput();
  const std::int16_t *   voxels = input->GetBufferPointer();
  const std::size_t      count = input->GetLargestPossibleRegion().GetNumberOfPixels();
  const auto [low, high] = std::minmax_element(voxels, voxels + count);
  m_Table = std::make_unique<TransferFunctionTable>(m_TransferFunction, m_Encoding, *low, *high);
  m_Caster = std::make_unique<RayCaster>(voxels, GeometryOf(*input), *m_Table, m_Settings);
}

void
RayCastImageFilter::DynamicThreadedGenerateData(const OutputImageRegionType & region)
{
  itk::TotalProgressReporter progress(this, this->GetOutput()->GetRequestedRegion().GetNumberOfPixels());
  auto *                     rgba = reinterpret_cast<float *>(this->GetOutput()->GetBufferPointer());
  const std::size_t          first = std::size_t(region.GetIndex()[1]);
  const std::size_t          rows = region.GetSize()[1];
  for (std::size_t j = first; j < first + rows; ++j)
  {
    m_Caster->RenderRows(m_Camera, j, j + 1, rgba);
    progress.Completed(m_Settings.width);
  }
}

void
RayCastImageFilter::PrintSelf(std::ostream & os, itk::Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "TransferFunction: " << m_TransferFunction.Name() << '\n'
     << indent << "Image: " << m_Settings.width << " x " << m_Settings.height << '\n'
     << indent << "Step (mm): " << m_Settings.step << '\n'
     << indent << "PreIntegration: " << m_Settings.preIntegration << '\n'
     << indent << "EarlyTermination: " << m_Settings.earlyTermination << '\n'
     << indent << "EmptySpaceSkipping: " << m_Settings.emptySpaceSkipping << '\n'
     << indent << "Shading: " << m_Settings.shading << '\n';
}

} // namespace tfad
