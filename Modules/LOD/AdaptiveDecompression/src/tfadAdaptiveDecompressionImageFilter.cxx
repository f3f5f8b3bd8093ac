#include "tfadAdaptiveDecompressionImageFilter.h"

#include "tfadCodecError.h"
#include "tfadItkImageAdapters.h"
#include "tfadSelectionDecoding.h"

#include <chrono>

namespace tfad
{
void
AdaptiveDecompressionImageFilter::SetSidecar(std::shared_ptr<const SidecarReader> reader)
{
  m_Reader = std::move(reader);
  m_Selector = m_Reader ? std::make_unique<LodSelector>(*m_Reader) : nullptr;
  this->Modified();
}

void
AdaptiveDecompressionImageFilter::SetRequest(const SelectionRequest & request)
{
  const Vector3 view = m_Request.viewDirection;
  m_Request = request;
  m_Request.viewDirection = view;
  this->Modified();
}

void
AdaptiveDecompressionImageFilter::SetCamera(const Camera & camera)
{
  m_Request.viewDirection = Normalized(camera.target - camera.eye);
  this->Modified();
}

const LodSelector::Counters &
AdaptiveDecompressionImageFilter::GetStageCounts() const
{
  static const LodSelector::Counters none;
  return m_Selector ? m_Selector->StageCounts() : none;
}

void
AdaptiveDecompressionImageFilter::GenerateOutputInformation()
{
  if (!m_Reader)
  {
    itkExceptionMacro(<< "no sidecar: call SetSidecar first");
  }
  SetGeometry(*this->GetOutput(), m_Reader->Header().geometry);
}

void
AdaptiveDecompressionImageFilter::GenerateData()
{
  OutputImageType * output = this->GetOutput();
  output->SetBufferedRegion(output->GetLargestPossibleRegion()); // blocks are decoded whole
  output->Allocate();
  try
  {
    m_Request.threads = static_cast<unsigned>(this->GetNumberOfWorkUnits());
    m_Outcome = m_Selector->Select(m_Request);
    const auto start = std::chrono::steady_clock::now();
    DecodeSelection(*m_Reader, m_Outcome.selection, output->GetBufferPointer(), m_Request.threads);
    m_DecodeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  catch (const CodecError & e)
  {
    itkExceptionMacro(<< e.what());
  }
}

AdaptiveDecompressionImageFilter::LevelMapType::Pointer
AdaptiveDecompressionImageFilter::GetLevelMap() const
{
  auto         map = LevelMapType::New();
  const auto & counts = m_Reader->Grid().BlockCounts();
  map->SetRegions(LevelMapType::RegionType(LevelMapType::SizeType{ { counts[0], counts[1], counts[2] } }));
  map->Allocate();
  std::copy(m_Outcome.selection.levels.begin(), m_Outcome.selection.levels.end(), map->GetBufferPointer());
  const ImageGeometry & g = m_Reader->Header().geometry;
  LevelMapType::SpacingType spacing;
  LevelMapType::PointType   origin;
  LevelMapType::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a)
  {
    spacing[a] = 16 * g.spacing[a];
    for (unsigned w = 0; w < 3; ++w)
    {
      direction[w][a] = g.axes[a][w];
    }
  }
  // A block's centre: voxel 7.5 of the block.
  const Vector3 centre = g.PhysicalPoint(7.5, 7.5, 7.5);
  for (unsigned a = 0; a < 3; ++a)
  {
    origin[a] = centre[a];
  }
  map->SetSpacing(spacing);
  map->SetOrigin(origin);
  map->SetDirection(direction);
  return map;
}

void
AdaptiveDecompressionImageFilter::PrintSelf(std::ostream & os, itk::Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Sidecar: " << (m_Reader ? m_Reader->Path() : std::string("none")) << '\n'
     << indent << "Scheme: " << LodSchemeName(m_Request.scheme) << ", ratio " << m_Request.ratio << '\n'
     << indent << "Achieved ratio: " << m_Outcome.achievedRatio << '\n';
}

} // namespace tfad
