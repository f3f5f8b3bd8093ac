#include "tfadSidecarFormat.h"

#include "tfadBlockGrid.h"
#include "tfadCoefficientCoder.h"
#include "tfadCodecError.h"
#include "tfadCrc32c.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace tfad::sidecar
{
namespace
{
/** Little-endian writes at fixed offsets. */
class Bytes
{
public:
  explicit Bytes(std::uint8_t * p)
    : m_P(p)
  {}
  template <typename T>
  void Put(std::size_t offset, T value) const
  {
    std::memcpy(m_P + offset, &value, sizeof(T)); // the format is little endian, as is every target
  }
  void PutText(std::size_t offset, std::size_t width, const std::string & text) const
  {
    std::memset(m_P + offset, 0, width);
    std::memcpy(m_P + offset, text.data(), std::min(width, text.size()));
  }

private:
  std::uint8_t * m_P;
};

class ConstBytes
{
public:
  explicit ConstBytes(const std::uint8_t * p)
    : m_P(p)
  {}
  template <typename T>
  T Get(std::size_t offset) const
  {
    T value;
    std::memcpy(&value, m_P + offset, sizeof(T));
    return value;
  }
  std::string Text(std::size_t offset, std::size_t width) const
  {
    const char * begin = reinterpret_cast<const char *>(m_P + offset);
    return std::string(begin, strnlen(begin, width));
  }

private:
  const std::uint8_t * m_P;
};

static_assert(sizeof(double) == 8 && sizeof(float) == 4, "IEEE 754 binary64/binary32 expected");

// The header's fields, by their offset (docs/SidecarFormat.md, "Header"): the writer and the parser use these alone.
constexpr std::size_t kVersionAt = 8, kHeaderSizeAt = 12;
constexpr std::size_t kSizeAt = 16, kSpacingAt = 28, kOriginAt = 52, kAxesAt = 76; // 3 x u32, 3 x f64, 3 x f64, 3 x 3 f64
constexpr std::size_t kValueTypeAt = 148, kBitsAllocatedAt = 149, kBitsStoredAt = 150, kHighBitAt = 151, kSignedAt = 152;
constexpr std::size_t kHasPaddingAt = 153, kPaddingAt = 154, kSlopeAt = 156, kInterceptAt = 164;
constexpr std::size_t kRescaleTypeAt = 172, kModalityAt = 188, kSeriesUidAt = 204; // text fields of these widths:
constexpr std::size_t kRescaleTypeWidth = 16, kModalityWidth = 16, kSeriesUidWidth = 64;
constexpr std::size_t kFingerprintAt = 268, kQuantizationAt = 272, kSegmentCountAt = 280, kBlockCountAt = 284;
constexpr std::size_t kSectionTable = 288;
constexpr std::size_t kLayerShifts = 384;
constexpr std::size_t kFlags = 390;
constexpr std::size_t kAttributes = 392;
constexpr std::size_t kReservedEnd = 408; ///< the version 3 fields end here; then reserved bytes
constexpr std::uint8_t kResampledFlag = 1;
constexpr std::size_t kHeaderCrc = kHeaderSize - 4;
} // namespace

const char *
SectionName(std::size_t section)
{
  static const char * names[] = { "tables", "index", "metadata", "data" };
  return section < SectionCount ? names[section] : "header";
}

std::size_t
Header::BlocksPerGroup() const
{
  return version >= kFirstSegmentMajorVersion ? std::max<std::size_t>(1, blockCount) : 1;
}

bool
Header::IsLossless() const
{
  for (std::uint16_t step : quantization)
  {
    if (step != 1)
    {
      return false;
    }
  }
  return true;
}

std::vector<std::uint8_t>
SerializeHeader(const Header & h)
{
  std::vector<std::uint8_t> bytes(kHeaderSize, 0);
  const Bytes               out(bytes.data());
  std::memcpy(bytes.data(), kMagic.data(), kMagic.size());
  out.Put<std::uint32_t>(kVersionAt, h.version);
  out.Put<std::uint32_t>(kHeaderSizeAt, std::uint32_t(kHeaderSize));
  for (unsigned a = 0; a < 3; ++a)
  {
    out.Put<std::uint32_t>(kSizeAt + 4 * a, std::uint32_t(h.geometry.size[a]));
    out.Put<double>(kSpacingAt + 8 * a, h.geometry.spacing[a]);
    out.Put<double>(kOriginAt + 8 * a, h.geometry.origin[a]);
    for (unsigned w = 0; w < 3; ++w)
    {
      out.Put<double>(kAxesAt + 24 * a + 8 * w, h.geometry.axes[a][w]);
    }
  }
  const StoredValueEncoding & e = h.encoding;
  out.Put<std::uint8_t>(kValueTypeAt, 1); // stored value type: int16
  out.Put<std::uint8_t>(kBitsAllocatedAt, std::uint8_t(e.bitsAllocated));
  out.Put<std::uint8_t>(kBitsStoredAt, std::uint8_t(e.bitsStored));
  out.Put<std::uint8_t>(kHighBitAt, std::uint8_t(e.highBit));
  out.Put<std::uint8_t>(kSignedAt, e.isSigned ? 1 : 0);
  out.Put<std::uint8_t>(kHasPaddingAt, e.paddingValue ? 1 : 0);
  out.Put<std::int16_t>(kPaddingAt, std::int16_t(e.paddingValue.value_or(0)));
  out.Put<double>(kSlopeAt, e.rescaleSlope);
  out.Put<double>(kInterceptAt, e.rescaleIntercept);
  out.PutText(kRescaleTypeAt, kRescaleTypeWidth, e.rescaleType);
  out.PutText(kModalityAt, kModalityWidth, h.modality);
  out.PutText(kSeriesUidAt, kSeriesUidWidth, h.seriesInstanceUID);
  out.Put<std::uint32_t>(kFingerprintAt, h.fingerprint);
  for (std::size_t p = 1; p < kReadLevelCount; ++p)
  {
    out.Put<std::uint16_t>(kQuantizationAt + 2 * (p - 1), h.quantization[p]);
  }
  out.Put<std::uint32_t>(kSegmentCountAt, std::uint32_t(kSegmentCount));
  out.Put<std::uint32_t>(kBlockCountAt, std::uint32_t(h.blockCount));
  for (std::size_t s = 0; s < SectionCount; ++s)
  {
    out.Put<std::uint64_t>(kSectionTable + 24 * s, h.sections[s].offset);
    out.Put<std::uint64_t>(kSectionTable + 24 * s + 8, h.sections[s].storedLength);
    out.Put<std::uint64_t>(kSectionTable + 24 * s + 16, h.sections[s].rawLength);
  }
  for (std::size_t part = 0; part < 2; ++part)
    for (std::size_t layer = 0; layer < kPrecisionCount; ++layer)
    {
      out.Put<std::uint8_t>(kLayerShifts + kPrecisionCount * part + layer, h.layerShifts[part][layer]);
    }
  out.Put<std::uint8_t>(kFlags, h.resampled ? kResampledFlag : 0);
  out.Put<std::uint64_t>(kAttributes, h.attributes.storedLength);
  out.Put<std::uint64_t>(kAttributes + 8, h.attributes.rawLength);
  out.Put<std::uint32_t>(kHeaderCrc, Crc32c(bytes.data(), kHeaderCrc));
  return bytes;
}

namespace
{
std::uint32_t
BindingOfBytes(const std::uint8_t * header)
{
  std::array<std::uint8_t, kHeaderCrc> bound;
  std::memcpy(bound.data(), header, bound.size());
  std::fill(bound.begin() + kSectionTable, bound.begin() + kLayerShifts, std::uint8_t(0));
  std::fill(bound.begin() + kAttributes, bound.begin() + kReservedEnd, std::uint8_t(0));
  return Crc32c(bound.data(), bound.size());
}
} // namespace

std::uint32_t
Binding(const Header & header)
{
  return header.version < kFirstBoundVersion ? 0 : BindingOfBytes(SerializeHeader(header).data());
}

namespace
{
/** The characters of the DICOM value representations the header's text goes into (PS3.5 6.2). */
bool
IsCodeStringCharacter(char c)
{
  return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == ' ' || c == '_';
}
bool
IsUidCharacter(char c)
{
  return (c >= '0' && c <= '9') || c == '.';
}
bool
IsLongStringCharacter(char c)
{
  return c >= 0x20 && c <= 0x7e && c != '\\';
}

/** \brief Reads a header's fields in the order they are checked, each refusal a CodecError naming the file. */
class HeaderParser
{
public:
  HeaderParser(const std::uint8_t * bytes, std::uint64_t fileSize, const std::string & file)
    : m_In(bytes), m_FileSize(fileSize), m_File(file)
  {}

  [[noreturn]] void Fail(CodecErrorCode code, const std::string & problem) const
  {
    throw CodecError(code, m_File, "header", problem);
  }
  void ParseGeometry(Header & h) const;
  void ParseEncoding(Header & h) const;
  /** The fingerprint, quantisation, segments, layers, the block count and the flags. */
  void ParseCoding(Header & h) const;
  /** The sections and the attributes, which must follow each other to the end of the file. */
  void ParseSections(Header & h) const;

private:
  /** A zero-padded text field whose characters `allowed` takes, zeros after its end. */
  std::string TextField(const char * name, std::size_t at, std::size_t width, bool (*allowed)(char)) const;

  ConstBytes          m_In;
  std::uint64_t       m_FileSize;
  const std::string & m_File;
};

void
HeaderParser::ParseGeometry(Header & h) const
{
  const ConstBytes & in = m_In;
  for (unsigned a = 0; a < 3; ++a)
  {
    h.geometry.size[a] = in.Get<std::uint32_t>(kSizeAt + 4 * a);
    h.geometry.spacing[a] = in.Get<double>(kSpacingAt + 8 * a);
    h.geometry.origin[a] = in.Get<double>(kOriginAt + 8 * a);
    for (unsigned w = 0; w < 3; ++w)
    {
      h.geometry.axes[a][w] = in.Get<double>(kAxesAt + 24 * a + 8 * w);
    }
    if (h.geometry.size[a] == 0 || h.geometry.size[a] > kMaxDimension)
    {
      Fail(CodecErrorCode::Corrupt, "absurd dimensions " + std::to_string(h.geometry.size[0]) + "x" +
                                      std::to_string(in.Get<std::uint32_t>(kSizeAt + 4)) + "x" +
                                      std::to_string(in.Get<std::uint32_t>(kSizeAt + 8)));
    }
  }
  if (const std::string problem = GeometryProblem(h.geometry); !problem.empty())
  {
    Fail(CodecErrorCode::Corrupt, "geometry: " + problem);
  }
}

void
HeaderParser::ParseEncoding(Header & h) const
{
  const ConstBytes & in = m_In;
  StoredValueEncoding & e = h.encoding;
  if (in.Get<std::uint8_t>(kValueTypeAt) != 1)
  {
    Fail(CodecErrorCode::Corrupt, "unknown stored value type " + std::to_string(in.Get<std::uint8_t>(kValueTypeAt)));
  }
  e.bitsAllocated = in.Get<std::uint8_t>(kBitsAllocatedAt);
  e.bitsStored = in.Get<std::uint8_t>(kBitsStoredAt);
  e.highBit = in.Get<std::uint8_t>(kHighBitAt);
  for (const auto & [name, at] : { std::pair{ "signed", kSignedAt }, std::pair{ "padding", kHasPaddingAt } })
  {
    if (in.Get<std::uint8_t>(at) > 1)
    {
      Fail(CodecErrorCode::Corrupt, std::string("the ") + name + " flag is " + std::to_string(in.Get<std::uint8_t>(at)) +
                                      ", not 0 or 1");
    }
  }
  e.isSigned = in.Get<std::uint8_t>(kSignedAt) != 0;
  if (in.Get<std::uint8_t>(kHasPaddingAt) != 0)
  {
    e.paddingValue = in.Get<std::int16_t>(kPaddingAt);
  }
  if (!((e.bitsAllocated == 8 || e.bitsAllocated == 16) && e.bitsStored >= 1 && e.bitsStored <= e.bitsAllocated &&
        e.highBit + 1 >= e.bitsStored && e.highBit < e.bitsAllocated))
  {
    Fail(CodecErrorCode::Corrupt, "stored value encoding: " + std::to_string(e.bitsStored) + " bits stored, high bit " +
                                    std::to_string(e.highBit) + ", " + std::to_string(e.bitsAllocated) + " allocated");
  }
  e.rescaleSlope = in.Get<double>(kSlopeAt);
  e.rescaleIntercept = in.Get<double>(kInterceptAt);
  if (const std::string problem = RescaleProblem(e); !problem.empty())
  {
    Fail(CodecErrorCode::Corrupt, problem);
  }
  // Text that goes into DICOM: each field in its VR's characters (PS3.5 6.2), so that a
  // decompressed series is valid DICOM.
  e.rescaleType = TextField("rescale type", kRescaleTypeAt, kRescaleTypeWidth, IsLongStringCharacter);
  h.modality = TextField("modality", kModalityAt, kModalityWidth, IsCodeStringCharacter);
  h.seriesInstanceUID = TextField("series UID", kSeriesUidAt, kSeriesUidWidth, IsUidCharacter);
}

std::string
HeaderParser::TextField(const char * name, std::size_t at, std::size_t width, bool (*allowed)(char)) const
{
  const std::string text = m_In.Text(at, width);
  for (std::size_t k = text.size(); k < width; ++k)
  {
    if (m_In.Get<std::uint8_t>(at + k) != 0)
    {
      Fail(CodecErrorCode::Corrupt, std::string("the ") + name + " field has bytes after its end");
    }
  }
  for (const char c : text)
  {
    if (!allowed(c))
    {
      std::ostringstream byte;
      byte << "0x" << std::hex << int(static_cast<unsigned char>(c));
      Fail(CodecErrorCode::Corrupt, std::string("the ") + name + " holds the byte " + byte.str() + ", which its VR does not allow");
    }
  }
  return text;
}

void
HeaderParser::ParseCoding(Header & h) const
{
  const ConstBytes & in = m_In;
  h.fingerprint = in.Get<std::uint32_t>(kFingerprintAt);
  for (std::size_t p = 1; p < kReadLevelCount; ++p)
  {
    h.quantization[p] = in.Get<std::uint16_t>(kQuantizationAt + 2 * (p - 1));
    if (h.quantization[p] == 0)
    {
      Fail(CodecErrorCode::Corrupt, "quantization step 0");
    }
  }
  h.blockCount = in.Get<std::uint32_t>(kBlockCountAt);
  if (const std::uint32_t segments = in.Get<std::uint32_t>(kSegmentCountAt); segments != kSegmentCount)
  {
    Fail(CodecErrorCode::Corrupt, "segments per block " + std::to_string(segments) + " (versions 2 to 5 have " +
                                    std::to_string(kSegmentCount) + ")");
  }
  for (std::size_t part = 0; part < 2; ++part)
    for (std::size_t layer = 0; layer < kPrecisionCount; ++layer)
    {
      h.layerShifts[part][layer] = in.Get<std::uint8_t>(kLayerShifts + kPrecisionCount * part + layer);
    }
  if (const std::string problem = CheckLayerShifts(h.layerShifts); !problem.empty())
  {
    Fail(CodecErrorCode::Corrupt, "layer shifts: " + problem);
  }
  if (h.blockCount != BlockGrid(h.geometry.size).BlockCount())
  {
    Fail(CodecErrorCode::Corrupt, "block count does not match the dimensions");
  }
  const std::uint8_t flags = in.Get<std::uint8_t>(kFlags);
  if ((flags & ~kResampledFlag) != 0)
  {
    Fail(CodecErrorCode::Corrupt, "unknown flags " + std::to_string(flags));
  }
  h.resampled = (flags & kResampledFlag) != 0;
  // Reserved bytes are zero; in version 2 files, so are the version 3 fields (flags, attributes).
  for (std::size_t at = kFlags; at < kHeaderCrc; ++at)
  {
    const bool version3Field = at == kFlags || (at >= kAttributes && at < kReservedEnd);
    if ((!version3Field || h.version < 3) && in.Get<std::uint8_t>(at) != 0)
    {
      Fail(CodecErrorCode::Corrupt, "byte " + std::to_string(at) + " is not zero (" +
                                      (version3Field ? "a version 3 field in a version 2 file" : "reserved") + ")");
    }
  }
}

void
HeaderParser::ParseSections(Header & h) const
{
  const ConstBytes &  in = m_In;
  const std::string & file = m_File;
  const std::uint64_t fileSize = m_FileSize;
  h.attributes.storedLength = in.Get<std::uint64_t>(kAttributes);
  h.attributes.rawLength = in.Get<std::uint64_t>(kAttributes + 8);
  std::uint64_t expectedOffset = kHeaderSize;
  for (std::size_t s = 0; s < SectionCount; ++s)
  {
    if (s == Data) // the attributes lie between the metadata and the data
    {
      h.attributes.offset = expectedOffset;
      if (h.attributes.storedLength > fileSize - std::min(fileSize, expectedOffset))
      {
        throw CodecError(CodecErrorCode::Truncated, file, "attributes", "section extends past the end of the file (truncated)");
      }
      expectedOffset += h.attributes.storedLength;
    }
    SectionEntry & entry = h.sections[s];
    entry.offset = in.Get<std::uint64_t>(kSectionTable + 24 * s);
    entry.storedLength = in.Get<std::uint64_t>(kSectionTable + 24 * s + 8);
    entry.rawLength = in.Get<std::uint64_t>(kSectionTable + 24 * s + 16);
    if (entry.offset != expectedOffset || entry.storedLength > fileSize || entry.offset > fileSize - entry.storedLength)
    {
      throw CodecError(entry.offset + entry.storedLength > fileSize ? CodecErrorCode::Truncated : CodecErrorCode::Corrupt,
                       file, SectionName(s),
                       entry.offset + entry.storedLength > fileSize ? "section extends past the end of the file (truncated)"
                                                                    : "section is not where the header says");
    }
    expectedOffset += entry.storedLength;
  }
  if (expectedOffset != fileSize)
  {
    Fail(CodecErrorCode::Corrupt, "the sections do not add up to the file size");
  }
}
} // namespace

Header
ParseHeader(const std::uint8_t * bytes, std::size_t size, std::uint64_t fileSize, const std::string & file)
{
  const HeaderParser parser(bytes, fileSize, file);
  if (size < kMagic.size() || std::memcmp(bytes, kMagic.data(), kMagic.size()) != 0)
  {
    parser.Fail(CodecErrorCode::BadMagic, "bad magic: not a .tfad file");
  }
  if (size < 16)
  {
    parser.Fail(CodecErrorCode::Truncated, "the file ends inside the header (truncated)");
  }
  const ConstBytes in(bytes);
  Header           h;
  h.version = in.Get<std::uint32_t>(kVersionAt);
  if (h.version < kOldestReadableVersion || h.version > kVersion)
  {
    parser.Fail(CodecErrorCode::UnsupportedVersion,
                "format version " + std::to_string(h.version) + (h.version > kVersion ? " is newer than" : " is older than") +
                  " this reader's (" + std::to_string(kVersion) + ")" +
                  (h.version < kOldestReadableVersion && h.version > 0 ? "; compress the series again" : ""));
  }
  if (in.Get<std::uint32_t>(kHeaderSizeAt) != kHeaderSize)
  {
    parser.Fail(CodecErrorCode::Corrupt, "unknown header size");
  }
  if (size < kHeaderSize)
  {
    parser.Fail(CodecErrorCode::Truncated, "the file ends inside the header (truncated)");
  }
  if (in.Get<std::uint32_t>(kHeaderCrc) != Crc32c(bytes, kHeaderCrc))
  {
    parser.Fail(CodecErrorCode::Checksum, "checksum mismatch");
  }
  parser.ParseGeometry(h);
  parser.ParseEncoding(h);
  parser.ParseCoding(h);
  parser.ParseSections(h);
  h.binding = h.version < kFirstBoundVersion ? 0 : BindingOfBytes(bytes);
  return h;
}

namespace
{
/** An RMS as 16 log2(1 + rms), 0..255. */
std::uint8_t
RmsCode(float rms)
{
  return static_cast<std::uint8_t>(std::min(255.0, std::round(16.0 * std::log2(1.0 + double(rms)))));
}
float
RmsOfCode(std::uint8_t code)
{
  return static_cast<float>(std::exp2(double(code) / 16.0) - 1.0);
}
/** A bin's share of the voxels as 15 + 2 log2(share), 1..15; 0 for an empty bin. */
std::uint32_t
HeightCode(std::uint32_t count, std::size_t voxels)
{
  if (count == 0)
  {
    return 0;
  }
  const double code = std::round(15.0 + 2.0 * std::log2(double(count) / double(voxels)));
  return static_cast<std::uint32_t>(std::clamp(code, 1.0, 15.0));
}
double
ShareOfCode(std::uint32_t code)
{
  return code == 0 ? 0.0 : std::exp2((double(code) - 15.0) / 2.0);
}

constexpr std::size_t kRms = 5, kLayerErrors = 9, kBins = 13;
constexpr unsigned    kHeightBits = 4;
} // namespace

void
WriteMetadataRecord(const BlockMetadata & m, std::uint8_t * record)
{
  const EqualWidthBins bins = EqualWidthBinsOf(m.minimum, m.maximum);
  if (m.segmentCount != bins.count)
  {
    throw std::logic_error("the meta-data record needs the equal-width histogram");
  }
  std::memset(record, 0, kMetadataRecordSize);
  const Bytes        out(record);
  const std::int32_t range = m.maximum - m.minimum;
  out.Put<std::int16_t>(0, m.minimum);
  out.Put<std::uint16_t>(2, static_cast<std::uint16_t>(range));
  out.Put<std::uint8_t>(4, range == 0 ? 0 : static_cast<std::uint8_t>(std::lround(255.0 * (m.average - m.minimum) / range)));
  for (std::size_t part = 4; part >= 1; --part)
  {
    out.Put<std::uint8_t>(kRms + 4 - part, RmsCode(m.rms[part])); // C_RMS(16), (8), (4), (2)
  }
  for (std::size_t n = 0; n < 4; ++n)
  {
    out.Put<std::uint8_t>(kLayerErrors + n, RmsCode(m.layerErrorRms[n / 2][n % 2]));
  }
  std::size_t voxels = 0;
  for (std::size_t k = 0; k < bins.count; ++k)
  {
    voxels += m.segments[k].count;
  }
  std::uint64_t heights = 0; // 12 codes of 4 bits, bin 0 in the lowest bits
  for (std::size_t k = 0; k < bins.count; ++k)
  {
    heights |= std::uint64_t(HeightCode(m.segments[k].count, voxels)) << (kHeightBits * k);
  }
  for (std::size_t n = 0; n < 6; ++n)
  {
    out.Put<std::uint8_t>(kBins + n, static_cast<std::uint8_t>(heights >> (8 * n)));
  }
}

BlockMetadata
ReadMetadataRecord(const std::uint8_t * record, std::size_t block, std::size_t voxels, const std::string & file)
{
  const ConstBytes in(record);
  BlockMetadata    m;
  const auto       fail = [&](const std::string & problem) {
    throw CodecError(CodecErrorCode::Corrupt, file, "metadata", "block " + std::to_string(block) + ": " + problem);
  };
  const std::int32_t minimum = in.Get<std::int16_t>(0), range = in.Get<std::uint16_t>(2);
  if (minimum + range > 32767)
  {
    fail("maximum beyond the stored value range");
  }
  m.minimum = static_cast<std::int16_t>(minimum);
  m.maximum = static_cast<std::int16_t>(minimum + range);
  m.average = static_cast<float>(minimum + range * in.Get<std::uint8_t>(4) / 255.0);
  for (std::size_t part = 4; part >= 1; --part)
  {
    m.rms[part] = RmsOfCode(in.Get<std::uint8_t>(kRms + 4 - part));
  }
  for (std::size_t n = 0; n < 4; ++n)
  {
    m.layerErrorRms[n / 2][n % 2] = RmsOfCode(in.Get<std::uint8_t>(kLayerErrors + n));
  }
  const EqualWidthBins bins = EqualWidthBinsOf(m.minimum, m.maximum);
  std::array<double, BlockMetadata::kSegments> shares{};
  double                                        total = 0;
  std::uint64_t heights = 0;
  for (std::size_t n = 0; n < 6; ++n)
  {
    heights |= std::uint64_t(in.Get<std::uint8_t>(kBins + n)) << (8 * n);
  }
  if ((heights >> (kHeightBits * bins.count)) != 0)
  {
    fail("a histogram bin beyond the range");
  }
  for (std::size_t k = 0; k < bins.count; ++k)
  {
    shares[k] = ShareOfCode(static_cast<std::uint32_t>(heights >> (kHeightBits * k)) & 15u);
    total += shares[k];
  }
  if (total == 0)
  {
    fail("the histogram is empty");
  }
  // Counts in proportion to the shares, summing to the block's voxels (largest remainders).
  m.segmentCount = static_cast<std::uint8_t>(bins.count);
  std::size_t assigned = 0;
  for (std::size_t k = 0; k < bins.count; ++k)
  {
    HistogramSegment & s = m.segments[k];
    s.low = m.minimum + std::int32_t(k) * bins.width;
    s.high = std::min<std::int32_t>(m.maximum, s.low + bins.width - 1);
    s.count = static_cast<std::uint32_t>(std::floor(shares[k] / total * double(voxels)));
    assigned += s.count;
  }
  for (std::size_t k = 0; assigned < voxels; k = (k + 1) % bins.count)
  {
    if (shares[k] > 0)
    {
      ++m.segments[k].count;
      ++assigned;
    }
  }
  return m;
}

std::vector<std::uint8_t>
Deflate(const std::vector<std::uint8_t> & raw)
{
  uLongf                    length = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> out(length);
  if (compress2(out.data(), &length, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
  {
    throw std::runtime_error("zlib could not compress");
  }
  out.resize(length);
  return out;
}

std::vector<std::uint8_t>
Inflate(const std::uint8_t * bytes, std::size_t size, std::size_t rawLength, const std::string & file,
        const std::string & section)
{
  // Deflate compresses at most 1032:1; a longer stated length is a lie that would be allocated.
  constexpr std::size_t kMaximumDeflateRatio = 1032;
  if (rawLength / kMaximumDeflateRatio > size + 64)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, section,
                     std::to_string(size) + " compressed bytes cannot inflate to the stated " +
                       std::to_string(rawLength));
  }
  std::vector<std::uint8_t> out(rawLength);
  uLongf                    length = static_cast<uLongf>(rawLength);
  const int status = uncompress(out.data(), &length, bytes, static_cast<uLong>(size));
  if (status != Z_OK || length != rawLength)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, section, "the compressed section does not inflate to its length");
  }
  return out;
}

} // namespace tfad::sidecar
