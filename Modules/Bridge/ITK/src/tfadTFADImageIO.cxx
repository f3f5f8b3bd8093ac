#include "tfadTFADImageIO.h"

#include "tfadCodecError.h"
#include "tfadItkMetaData.h"
#include "tfadSidecarLocation.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include <itkMetaDataObject.h>

#include <algorithm>
#include <cctype>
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

void
TFADImageIO::SetReadLevel(Level level)
{
  if (level == Level::Discarded)
  {
    itkExceptionMacro(<< "a volume is read at L16, L8, L4, L2 or L1, not discarded");
  }
  if (level != m_ReadLevel)
  {
    m_ReadLevel = level;
    this->Modified();
  }
}

std::uint64_t
TFADImageIO::GetBytesRead() const
{
  return m_Reader ? m_Reader->BytesRead() : 0;
}

bool
TFADImageIO::CanReadFile(const char * fileName)
{
  // A file named .tfad is ours even when damaged: reading it then says what is wrong
  // (bad magic, truncated) instead of every other reader declining it.
  // A URL is ours by its name only: asking a server costs a request per candidate reader.
  if (NamesSidecar(fileName))
  {
    return true;
  }
  if (IsUrl(fileName))
  {
    return false;
  }
  std::ifstream in(fileName, std::ios::binary);
  char          magic[sidecar::kMagic.size()];
  return in.read(magic, sizeof magic) && std::memcmp(magic, sidecar::kMagic.data(), sizeof magic) == 0;
}

const SidecarReader &
TFADImageIO::Reader()
{
  if (!m_Reader || m_Reader->Path() != this->GetFileName())
  {
    try
    {
      m_Reader = std::make_unique<SidecarReader>(OpenSidecarSource(this->GetFileName()));
    }
    catch (const CodecError & e)
    {
      itkExceptionMacro(<< e.what());
    }
  }
  return *m_Reader;
}

void
TFADImageIO::ReadImageInformation()
{
  const SidecarReader &   reader = Reader();
  const sidecar::Header & h = reader.Header();
  const auto              size = reader.SizeAt(m_ReadLevel);
  const double            reduction = double(kBlockSide / Side(m_ReadLevel));
  this->SetNumberOfDimensions(3);
  for (unsigned a = 0; a < 3; ++a)
  {
    this->SetDimensions(a, static_cast<itk::SizeValueType>(size[a]));
    this->SetSpacing(a, h.geometry.spacing[int(a)] * reduction);
    this->SetOrigin(a, h.geometry.origin[int(a)]);
    const glm::dvec3 & axis = h.geometry.axes[a];
    this->SetDirection(a, std::vector<double>{ axis[0], axis[1], axis[2] });
  }
  this->SetComponentType(itk::IOComponentEnum::SHORT);
  this->SetPixelType(itk::IOPixelEnum::SCALAR);
  this->SetNumberOfComponents(1);
  itk::MetaDataDictionary & dictionary = this->GetMetaDataDictionary();
  PutVolumeTags(dictionary, { h.encoding, h.modality, h.seriesInstanceUID });
  itk::EncapsulateMetaData<int>(dictionary, "tfad.Level", int(Side(m_ReadLevel)));
}

void
TFADImageIO::Read(void * buffer)
{
  const SidecarReader & reader = Reader();
  const itk::ImageIORegion & region = this->GetIORegion();
  std::array<std::size_t, 3> start{ 0, 0, 0 }, size{ 1, 1, 1 };
  for (unsigned a = 0; a < region.GetImageDimension() && a < 3; ++a)
  {
    start[a] = std::size_t(region.GetIndex()[a]);
    size[a] = region.GetSize()[a];
  }
  auto * out = static_cast<std::int16_t *>(buffer);
  try
  {
    if (m_ReadLevel == Level::L16 && size == reader.Header().geometry.size)
    {
      reader.DecodeVolume(Level::L16, out); // reads runs of blocks that follow each other
    }
    else
    {
      reader.DecodeRegion(m_ReadLevel, start, size, out);
    }
  }
  catch (const CodecError & e)
  {
    itkExceptionMacro(<< e.what());
  }
}

itk::ImageIORegion
TFADImageIO::GenerateStreamableReadRegionFromRequestedRegion(const itk::ImageIORegion & requested) const
{
  return requested.GetImageDimension() == 3 ? requested : Superclass::GenerateStreamableReadRegionFromRequestedRegion(requested);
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
  const VolumeTags  tags = VolumeTagsOf(this->GetMetaDataDictionary());
  VolumeDescription volume;
  volume.encoding = tags.encoding;
  volume.modality = tags.modality;
  volume.seriesInstanceUID = tags.seriesInstanceUID;
  for (unsigned a = 0; a < 3; ++a)
  {
    const bool present = a < this->GetNumberOfDimensions();
    volume.geometry.size[a] = present ? this->GetDimensions(a) : 1;
    volume.geometry.spacing[int(a)] = present ? this->GetSpacing(a) : 1.0;
    volume.geometry.origin[int(a)] = present ? this->GetOrigin(a) : 0.0;
    for (unsigned w = 0; w < 3; ++w)
    {
      volume.geometry.axes[a][int(w)] =
        (present && w < this->GetNumberOfDimensions()) ? this->GetDirection(a)[w] : (a == w ? 1.0 : 0.0);
    }
  }
  try
  {
    CompressVolume(static_cast<const std::int16_t *>(buffer), volume, {}, this->GetFileName());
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
  os << indent << "ReadLevel: " << LevelName(m_ReadLevel) << '\n'
     << indent << "Open sidecar: " << (m_Reader ? m_Reader->Path() : std::string("none")) << '\n';
}

} // namespace tfad
