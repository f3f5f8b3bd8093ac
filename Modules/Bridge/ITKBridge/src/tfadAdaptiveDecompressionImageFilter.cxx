#include "tfadAdaptiveDecompressionImageFilter.h"

#include "tfadCodecError.h"
#include "tfadItkImageAdapters.h"
#include "tfadItkMetaData.h"
#include "tfadItkProgress.h"
#include "tfadSelectionDecoding.h"
#include "tfadSidecarLocation.h"

#include <algorithm>
#include <chrono>

namespace tfad
{
AdaptiveDecompressionImageFilter::AdaptiveDecompressionImageFilter()
{
  m_ViewDirection.Fill(0);
  m_ViewDirection[1] = 1; // from the front, as Camera::Orbit at azimuth 0
  this->SetNumberOfRequiredOutputs(2);
  this->SetNthOutput(1, this->MakeOutput(1));
}

itk::DataObject::Pointer
AdaptiveDecompressionImageFilter::MakeOutput(DataObjectPointerArraySizeType index)
{
  return index == 1 ? itk::DataObject::Pointer(LevelMapType::New()) : Superclass::MakeOutput(index);
}

void
AdaptiveDecompressionImageFilter::SetFileName(const std::string & fileName)
{
  try
  {
    SetSidecar(std::make_shared<const SidecarReader>(OpenSidecarSource(fileName)));
  }
  catch (const CodecError & e)
  {
    itkExceptionMacro(<< e.what());
  }
}

void
AdaptiveDecompressionImageFilter::SetSidecar(std::shared_ptr<const SidecarReader> reader)
{
  m_Reader = std::move(reader);
  m_Selector = m_Reader ? std::make_unique<LodSelector>(*m_Reader) : nullptr;
  this->Modified();
}

void
AdaptiveDecompressionImageFilter::SetTransferFunction(const TransferFunction & tf)
{
  m_TransferFunction = tf;
  this->Modified();
}

void
AdaptiveDecompressionImageFilter::SetLodSettings(const LodSettings & settings)
{
  if (!(settings.ratio >= 1))
  {
    itkExceptionMacro(<< "the target ratio must be at least 1, not " << settings.ratio);
  }
  m_LodSettings = settings;
  this->Modified();
}

AdaptiveDecompressionImageFilter::LevelMapType *
AdaptiveDecompressionImageFilter::GetLevelMap()
{
  return static_cast<LevelMapType *>(this->itk::ProcessObject::GetOutput(1));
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
    itkExceptionMacro(<< "no sidecar: call SetFileName or SetSidecar first");
  }
  const ImageGeometry & g = m_Reader->Header().geometry;
  OutputImageType *     output = this->GetOutput();
  SetGeometry(*output, g);
  const sidecar::Header & h = m_Reader->Header();
  PutVolumeTags(output->GetMetaDataDictionary(), { h.encoding, h.modality, h.seriesInstanceUID });

  // The level map: one sample per block, at the block's centre (voxel 7.5 of the block).
  ImageGeometry map = g;
  map.size = m_Reader->Grid().BlockCounts();
  map.spacing = double(kBlockSide) * g.spacing;
  map.origin = g.PhysicalPoint(0.5 * (kBlockSide - 1), 0.5 * (kBlockSide - 1), 0.5 * (kBlockSide - 1));
  SetGeometry(*GetLevelMap(), map);
}

void
AdaptiveDecompressionImageFilter::EnlargeOutputRequestedRegion(itk::DataObject * output)
{
  Superclass::EnlargeOutputRequestedRegion(output);
  output->SetRequestedRegionToLargestPossibleRegion(); // blocks are decoded whole
}

void
AdaptiveDecompressionImageFilter::GenerateData()
{
  OutputImageType * output = this->GetOutput();
  output->SetBufferedRegion(output->GetLargestPossibleRegion());
  output->Allocate();
  LevelMapType * levels = GetLevelMap();
  levels->SetBufferedRegion(levels->GetLargestPossibleRegion());
  levels->Allocate();
  try
  {
    if (m_Verification && m_LodSettings.scheme == LodScheme::VirtuallyLossless)
    {
      const VerificationRender & v = *m_Verification;
      const SelectionRequest     request = MakeSelectionRequest(m_LodSettings, m_TransferFunction, v.camera.ViewDirection(),
                                                                v.settings.step, v.settings.compositing);
      m_Outcome = SearchVirtuallyLossless(*m_Reader, *m_Selector, request, v.camera, v.settings, v.background).outcome;
    }
    else
    {
      m_Outcome = m_Selector->Select(
        MakeSelectionRequest(m_LodSettings, m_TransferFunction, FromItk(m_ViewDirection), m_RenderStep, m_Compositing));
    }
    this->UpdateProgress(0.1f);
    SharedProgress progress(this, 0.1f, 1.0f); // decoding runs on the shared pool
    const auto     start = std::chrono::steady_clock::now();
    DecodeSelection(*m_Reader, m_Outcome.selection, output->GetBufferPointer(),
                    [&](double fraction) { progress.Reached(fraction); });
    m_DecodeMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  catch (const std::exception & e) // the codec's and the selection's errors
  {
    itkExceptionMacro(<< e.what());
  }
  std::transform(m_Outcome.selection.levels.begin(), m_Outcome.selection.levels.end(), levels->GetBufferPointer(),
                 [](Level level) { return static_cast<std::uint8_t>(Side(level)); });
  this->UpdateProgress(1.0f);
}

void
AdaptiveDecompressionImageFilter::SetVerificationRender(const Camera & camera, const RenderSettings & settings,
                                                        const std::array<double, 3> & background)
{
  m_Verification = VerificationRender{ camera, settings, background };
  this->Modified();
}

void
AdaptiveDecompressionImageFilter::ClearVerificationRender()
{
  m_Verification.reset();
  this->Modified();
}

void
AdaptiveDecompressionImageFilter::PrintSelf(std::ostream & os, itk::Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Sidecar: " << (m_Reader ? m_Reader->Path() : std::string("none")) << '\n'
     << indent << "Scheme: " << LodSchemeName(m_LodSettings.scheme) << ", ratio " << m_LodSettings.ratio
     << ", occlusion " << OcclusionModeName(m_LodSettings.occlusion) << '\n'
     << indent << "ViewDirection: " << m_ViewDirection << '\n'
     << indent << "RenderStep: " << m_RenderStep << '\n'
     << indent << "Compositing: " << CompositingName(m_Compositing) << '\n'
     << indent << "VerificationRender: " << (m_Verification ? "set" : "none") << '\n'
     << indent << "Achieved ratio: " << m_Outcome.achievedRatio << '\n';
}

} // namespace tfad
