#include "tfadTFADImageIO.h"

#include "tfadCodecError.h"
#include "tfadItkMetaData.h"
#include "tfadSidecarLocation.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include <itkMetaDataObject.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>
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
bool
IsIdentity(const StoredValueEncoding & e)
{
  return e.rescaleSlope == 1 && e.rescaleIntercept == 0;
}

/** True where every modality value of the stored values the encoding allows, widened by a quarter
 *  of their range on either side for the overshoot of reduced levels, is a whole number short holds. */
bool
ModalityFitsShort(const StoredValueEncoding & e)
{
  const double range = std::ldexp(1.0, e.bitsStored);
  const double lowest = e.isSigned ? -range / 2 : 0, highest = lowest + range - 1;
  const double a = e.rescaleSlope * (lowest - range / 4) + e.rescaleIntercept;
  const double b = e.rescaleSlope * (highest + range / 4) + e.rescaleIntercept;
  const bool   whole = e.rescaleSlope == std::round(e.rescaleSlope) && e.rescaleIntercept == std::round(e.rescaleIntercept);
  return whole && std::min(a, b) >= -32768 && std::max(a, b) <= 32767;
}

/** Modality values back to the stored values they came from; throws unless each is one exactly. */
template <typename TValue>
std::vector<std::int16_t>
StoredFromModality(const TValue * values, std::size_t count, const StoredValueEncoding & e, const std::string & file)
{
  std::vector<std::int16_t> stored(count);
  for (std::size_t n = 0; n < count; ++n)
  {
    const double s = (double(values[n]) - e.rescaleIntercept) / e.rescaleSlope;
    if (!(s == std::round(s) && s >= -32768 && s <= 32767))
    {
      throw std::runtime_error(file + ": modality value " + std::to_string(double(values[n])) + " is no stored value of slope " +
                               std::to_string(e.rescaleSlope) + " and intercept " + std::to_string(e.rescaleIntercept));
    }
    stored[n] = static_cast<std::int16_t>(s);
  }
  return stored;
}
} // namespace

TFADImageIO::TFADImageIO()
{
  const char * values = std::getenv("TFAD_IMAGEIO_VALUES");
  m_StoredValues = values != nullptr && std::string(values) == "stored";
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
  if (!m_Reader || m_ReaderFileName != this->GetFileName())
  {
    try
    {
      m_Reader = std::make_unique<SidecarReader>(OpenSidecarSource(this->GetFileName()));
      m_ReaderFileName = this->GetFileName();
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
  const bool rescaled = !m_StoredValues && !IsIdentity(h.encoding);
  this->SetComponentType(!rescaled || ModalityFitsShort(h.encoding) ? itk::IOComponentEnum::SHORT : itk::IOComponentEnum::FLOAT);
  this->SetPixelType(itk::IOPixelEnum::SCALAR);
  this->SetNumberOfComponents(1);
  itk::MetaDataDictionary & dictionary = this->GetMetaDataDictionary();
  PutVolumeTags(dictionary, { h.encoding, h.modality, h.seriesInstanceUID, !m_StoredValues });
  itk::EncapsulateMetaData<int>(dictionary, "tfad.Level", int(Side(m_ReadLevel)));
}

void
TFADImageIO::Read(void * buffer)
{
  const StoredValueEncoding & e = Reader().Header().encoding;
  const std::size_t           count = this->GetIORegion().GetNumberOfPixels();
  if (m_StoredValues || IsIdentity(e))
  {
    ReadStored(static_cast<std::int16_t *>(buffer));
    return;
  }
  const auto modality = [&](std::int16_t v) { return e.rescaleSlope * v + e.rescaleIntercept; };
  if (this->GetComponentType() == itk::IOComponentEnum::FLOAT)
  {
    std::vector<std::int16_t> stored(count);
    ReadStored(stored.data());
    std::transform(stored.begin(), stored.end(), static_cast<float *>(buffer), [&](std::int16_t v) { return float(modality(v)); });
    return;
  }
  auto * values = static_cast<std::int16_t *>(buffer);
  ReadStored(values);
  for (std::size_t n = 0; n < count; ++n)
  {
    const double v = modality(values[n]);
    if (v < -32768 || v > 32767) // beyond what the encoding allows, from a reduced level's overshoot
    {
      itkExceptionMacro(<< this->GetFileName() << ": modality value " << v << " at " << LevelName(m_ReadLevel)
                        << " does not fit short; read stored values (StoredValuesOn) or into a float image");
    }
    values[n] = static_cast<std::int16_t>(v);
  }
}

void
TFADImageIO::ReadStored(std::int16_t * out)
{
  const SidecarReader & reader = Reader();
  const itk::ImageIORegion & region = this->GetIORegion();
  std::array<std::size_t, 3> start{ 0, 0, 0 }, size{ 1, 1, 1 };
  for (unsigned a = 0; a < region.GetImageDimension() && a < 3; ++a)
  {
    start[a] = std::size_t(region.GetIndex()[a]);
    size[a] = region.GetSize()[a];
  }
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
  const VolumeTags  tags = VolumeTagsOf(this->GetMetaDataDictionary());
  const bool        fromModality = tags.modalityValues && !IsIdentity(tags.encoding);
  const bool        floats = this->GetComponentType() == itk::IOComponentEnum::FLOAT && fromModality;
  if ((this->GetComponentType() != itk::IOComponentEnum::SHORT && !floats) || this->GetNumberOfComponents() != 1)
  {
    itkExceptionMacro(<< this->GetFileName() << ": TFAD stores scalar int16 (short) values, not "
                      << itk::ImageIOBase::GetComponentTypeAsString(this->GetComponentType())
                      << "; cast the image to short first");
  }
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
    const std::size_t         count = this->GetImageSizeInPixels();
    std::vector<std::int16_t> stored;
    if (floats)
    {
      stored = StoredFromModality(static_cast<const float *>(buffer), count, tags.encoding, this->GetFileName());
    }
    else if (fromModality)
    {
      stored = StoredFromModality(static_cast<const std::int16_t *>(buffer), count, tags.encoding, this->GetFileName());
    }
    CompressVolume(stored.empty() ? static_cast<const std::int16_t *>(buffer) : stored.data(), volume, {}, this->GetFileName());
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
     << indent << "StoredValues: " << (m_StoredValues ? "on" : "off") << '\n'
     << indent << "Open sidecar: " << (m_Reader ? m_Reader->Path() : std::string("none")) << '\n';
}

} // namespace tfad
