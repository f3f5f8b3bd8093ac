#include "tfadTFADImageIO.h"

#include "tfadCodecError.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include <itkMetaDataObject.h>
#include <itkMultiThreaderBase.h>

#include <cstring>
#include <fstream>

namespace tfad
{
namespace
{
bool
HasExtension(const std::string & name, const std::string & extension)
{
  return name.size() > extension.size() && name.compare(name.size() - extension.size(), extension.size(), extension) == 0;
}
} // namespace

TFADImageIO::TFADImageIO()
{
  this->SetNumberOfDimensions(3);
  this->SetComponentType(itk::IOComponentEnum::SHORT);
  this->SetPixelType(itk::IOPixelEnum::SCALAR);
  this->AddSupportedReadExtension(".tfad");
  this->AddSupportedWriteExtension(".tfad");
}

TFADImageIO::~TFADImageIO() = default;

bool
TFADImageIO::CanReadFile(const char * fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  char          magic[sidecar::kMagic.size()];
  return in.read(magic, sizeof magic) && std::memcmp(magic, sidecar::kMagic.data(), sizeof magic) == 0;
}

void
TFADImageIO::ReadImageInformation()
{
  try
  {
    m_Reader = std::make_unique<SidecarReader>(this->GetFileName());
  }
  catch (const CodecError & e)
  {
    itkExceptionMacro(<< e.what());
  }
  const sidecar::Header & h = m_Reader->Header();
  this->SetNumberOfDimensions(3);
  for (unsigned a = 0; a < 3; ++a)
  {
    this->SetDimensions(a, static_cast<itk::SizeValueType>(h.geometry.size[a]));
    this->SetSpacing(a, h.geometry.spacing[a]);
    this->SetOrigin(a, h.geometry.origin[a]);
    this->SetDirection(a, std::vector<double>(h.geometry.axes[a].begin(), h.geometry.axes[a].end()));
  }
  this->SetComponentType(itk::IOComponentEnum::SHORT);
  this->SetPixelType(itk::IOPixelEnum::SCALAR);
  this->SetNumberOfComponents(1);
  itk::MetaDataDictionary & dictionary = this->GetMetaDataDictionary();
  itk::EncapsulateMetaData<double>(dictionary, "tfad.RescaleSlope", h.encoding.rescaleSlope);
  itk::EncapsulateMetaData<double>(dictionary, "tfad.RescaleIntercept", h.encoding.rescaleIntercept);
  if (h.encoding.paddingValue)
  {
    itk::EncapsulateMetaData<int>(dictionary, "tfad.PaddingValue", *h.encoding.paddingValue);
  }
  itk::EncapsulateMetaData<std::string>(dictionary, "tfad.Modality", h.modality);
  itk::EncapsulateMetaData<std::string>(dictionary, "tfad.SeriesInstanceUID", h.seriesInstanceUID);
}

void
TFADImageIO::Read(void * buffer)
{
  if (!m_Reader || m_Reader->Path() != this->GetFileName())
  {
    this->ReadImageInformation();
  }
  try
  {
    const auto threads = static_cast<unsigned>(itk::MultiThreaderBase::GetGlobalDefaultNumberOfThreads());
    m_Reader->DecodeVolume(Level::L16, static_cast<std::int16_t *>(buffer));
  }
  catch (const CodecError & e)
  {
    itkExceptionMacro(<< e.what());
  }
}

bool
TFADImageIO::CanWriteFile(const char * fileName)
{
  return fileName != nullptr && HasExtension(fileName, ".tfad");
}

void
TFADImageIO::Write(const void * buffer)
{
  if (this->GetComponentType() != itk::IOComponentEnum::SHORT || this->GetNumberOfComponents() != 1)
  {
    itkExceptionMacro(<< this->GetFileName() << ": TFAD stores scalar int16 (short) values, not "
                      << itk::ImageIOBase::GetComponentTypeAsString(this->GetComponentType())
                      << "; cast the image to short first");
  }
  VolumeDescription volume;
  volume.encoding.bitsStored = 16;
  volume.encoding.highBit = 15;
  volume.encoding.isSigned = true;
  volume.encoding.rescaleIntercept = 0;
  volume.encoding.rescaleType.clear();
  volume.modality.clear();
  for (unsigned a = 0; a < 3; ++a)
  {
    const bool present = a < this->GetNumberOfDimensions();
    volume.geometry.size[a] = present ? this->GetDimensions(a) : 1;
    volume.geometry.spacing[a] = present ? this->GetSpacing(a) : 1.0;
    volume.geometry.origin[a] = present ? this->GetOrigin(a) : 0.0;
    for (unsigned w = 0; w < 3; ++w)
    {
      volume.geometry.axes[a][w] =
        (present && w < this->GetNumberOfDimensions()) ? this->GetDirection(a)[w] : (a == w ? 1.0 : 0.0);
    }
  }
  CompressionOptions options;
  options.threads = static_cast<unsigned>(itk::MultiThreaderBase::GetGlobalDefaultNumberOfThreads());
  try
  {
    CompressVolume(static_cast<const std::int16_t *>(buffer), volume, options, this->GetFileName());
  }
  catch (const std::exception & e)
  {
    itkExceptionMacro(<< e.what());
  }
}

void
TFADImageIO::PrintSelf(std::ostream & os, itk::Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  os << indent << "Open sidecar: " << (m_Reader ? m_Reader->Path() : std::string("none")) << '\n';
}

} // namespace tfad
