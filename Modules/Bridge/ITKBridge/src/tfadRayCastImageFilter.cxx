#include "tfadRayCastImageFilter.h"

#include "tfadItkImageAdapters.h"
#include "tfadItkMetaData.h"
#include "tfadItkProgress.h"
#include "tfadVolumeRenderer.h"

namespace tfad
{
RayCastImageFilter::RayCastImageFilter()
  : m_TransferFunction("transparent", { { 0, 0, 0, 0 } }, { { 0, 0 } })
{
  const Camera defaults;
  m_EyePosition = ToItkPoint(defaults.eye);
  m_TargetPosition = ToItkPoint(defaults.target);
  m_ViewUp = ToItkVector(defaults.up);
  m_Size.Fill(512);
  this->DynamicMultiThreadingOn();
  this->ThreaderUpdateProgressOff(); // rows report progress as they are done (SharedProgress)
}

RayCastImageFilter::~RayCastImageFilter() = default;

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
  m_EyePosition = ToItkPoint(camera.eye);
  m_TargetPosition = ToItkPoint(camera.target);
  m_ViewUp = ToItkVector(camera.up);
  m_Perspective = camera.projection == Camera::Projection::Perspective;
  m_FieldHeight = camera.fieldHeight;
  m_ViewAngle = camera.viewAngle;
  this->Modified();
}

void
RayCastImageFilter::GenerateOutputInformation()
{
  OutputImageType * output = this->GetOutput();
  output->SetLargestPossibleRegion(OutputImageRegionType(m_Size));
  OutputImageType::SpacingType spacing;
  spacing.Fill(1.0);
  output->SetSpacing(spacing);
}

void
RayCastImageFilter::GenerateInputRequestedRegion()
{
  Superclass::GenerateInputRequestedRegion();
  if (auto * input = const_cast<InputImageType *>(this->GetInput()))
  {
    input->SetRequestedRegionToLargestPossibleRegion(); // any ray may cross any voxel
  }
}

void
RayCastImageFilter::BeforeThreadedGenerateData()
{
  const InputImageType * input = this->GetInput();
  if (input->GetBufferedRegion() != input->GetLargestPossibleRegion())
  {
    itkExceptionMacro(<< "the input must be buffered whole");
  }
  m_Camera.eye = FromItk(m_EyePosition);
  m_Camera.target = FromItk(m_TargetPosition);
  m_Camera.up = FromItk(m_ViewUp);
  m_Camera.projection = m_Perspective ? Camera::Projection::Perspective : Camera::Projection::Orthographic;
  m_Camera.fieldHeight = m_FieldHeight;
  m_Camera.viewAngle = m_ViewAngle;
  if (glm::length(glm::cross(m_Camera.target - m_Camera.eye, m_Camera.up)) < 1e-9)
  {
    itkExceptionMacro(<< "the camera needs an eye apart from its target and a view up across the view direction");
  }
  RenderSettings settings;
  settings.width = m_Size[0];
  settings.height = m_Size[1];
  settings.step = m_Step;
  settings.preIntegration = m_PreIntegration;
  settings.earlyTermination = m_EarlyTermination;
  settings.emptySpaceSkipping = m_EmptySpaceSkipping;
  settings.shading = m_Shading;
  settings.lighting = m_Lighting;
  settings.compositing = m_Compositing;
  settings.packetLanes = m_PacketLanes;
  const StoredValueEncoding encoding = m_Encoding.value_or(EncodingOf(input->GetMetaDataDictionary()));
  m_PixelsDone = 0;
  m_Progress = std::make_unique<SharedProgress>(this);
  try
  {
    m_Renderer = std::make_unique<VolumeRenderer>(input->GetBufferPointer(), GeometryOf(*input), m_TransferFunction,
                                                  encoding, settings);
  }
  catch (const std::exception & e)
  {
    itkExceptionMacro(<< e.what());
  }
}

void
RayCastImageFilter::DynamicThreadedGenerateData(const OutputImageRegionType & region)
{
  OutputImageType *          output = this->GetOutput();
  const double               pixels = double(output->GetRequestedRegion().GetNumberOfPixels());
  const auto &               buffered = output->GetBufferedRegion();
  const std::size_t          pitch = 4 * buffered.GetSize()[0];
  const std::size_t          x0 = std::size_t(region.GetIndex()[0]), x1 = x0 + region.GetSize()[0];
  const std::size_t          y0 = std::size_t(region.GetIndex()[1]);
  for (std::size_t j = y0; j < y0 + region.GetSize()[1]; ++j)
  {
    OutputImageType::IndexType first{ { OutputImageType::IndexValueType(x0), OutputImageType::IndexValueType(j) } };
    float * row = reinterpret_cast<float *>(output->GetBufferPointer() + output->ComputeOffset(first));
    m_Renderer->Render(m_Camera, { x0, x1, j, j + 1 }, row, pitch);
    m_Progress->Reached(double(m_PixelsDone += region.GetSize()[0]) / pixels);
  }
}

void
RayCastImageFilter::AfterThreadedGenerateData()
{
  m_Renderer.reset(); // it points into the input's buffer
  m_Progress.reset();
  this->UpdateProgress(1.0f); // rows the other threads finished last are counted now
}

void
RayCastImageFilter::PrintSelf(std::ostream & os, itk::Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "TransferFunction: " << m_TransferFunction.Name() << '\n'
     << indent << "EyePosition: " << m_EyePosition << '\n'
     << indent << "TargetPosition: " << m_TargetPosition << '\n'
     << indent << "ViewUp: " << m_ViewUp << '\n'
     << indent << "Perspective: " << m_Perspective << " (FieldHeight " << m_FieldHeight << " mm, ViewAngle "
     << m_ViewAngle << ")\n"
     << indent << "Size: " << m_Size << '\n'
     << indent << "Step (mm): " << m_Step << '\n'
     << indent << "PreIntegration: " << m_PreIntegration << '\n'
     << indent << "EarlyTermination: " << m_EarlyTermination << '\n'
     << indent << "EmptySpaceSkipping: " << m_EmptySpaceSkipping << '\n'
     << indent << "Shading: " << m_Shading << " (ambient " << m_Lighting.ambient << ", diffuse " << m_Lighting.diffuse
     << ", specular " << m_Lighting.specular << ", specular power " << m_Lighting.specularPower << ")\n"
     << indent << "Compositing: " << CompositingName(m_Compositing) << '\n'
     << indent << "PacketLanes: " << m_PacketLanes << '\n';
}

} // namespace tfad
