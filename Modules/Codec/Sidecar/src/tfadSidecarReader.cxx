#include "tfadSidecarReader.h"

#include "tfadCodecError.h"
#include "tfadCrc32c.h"
#include "tfadParallel.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>

namespace tfad
{
namespace
{
/** A section's bytes without their trailing CRC, after checking it. */
std::vector<std::uint8_t>
CheckedSection(std::vector<std::uint8_t> bytes, const std::string & file, std::size_t section)
{
  if (bytes.size() < 4)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, sidecar::SectionName(section), "too short for its checksum");
  }
  std::uint32_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
  bytes.resize(bytes.size() - 4);
  if (Crc32c(bytes.data(), bytes.size()) != stored)
  {
    throw CodecError(CodecErrorCode::Checksum, file, sidecar::SectionName(section), "checksum mismatch");
  }
  return bytes;
}
} // namespace

SidecarReader::SidecarReader(const std::string & path)
  : m_Path(path)
{
  m_File = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (m_File < 0)
  {
    throw CodecError(CodecErrorCode::Io, path, "file", std::string("cannot open (") + std::strerror(errno) + ")");
  }
  try
  {
    struct stat info;
    if (::fstat(m_File, &info) != 0 || !S_ISREG(info.st_mode))
    {
      throw CodecError(CodecErrorCode::Io, path, "file", "not a regular file");
    }
    const auto fileSize = static_cast<std::uint64_t>(info.st_size);
    std::vector<std::uint8_t> header(std::min<std::uint64_t>(fileSize, sidecar::kHeaderSize));
    ReadAt(0, header.size(), header.data(), "header");
    m_Header = sidecar::ParseHeader(header.data(), header.size(), fileSize, path);
    m_Grid = BlockGrid(m_Header.geometry.size);
    const std::size_t blocks = m_Header.blockCount;

    const auto section = [&](std::size_t s) {
      const sidecar::SectionEntry & entry = m_Header.sections[s];
      std::vector<std::uint8_t>     bytes(entry.storedLength);
      ReadAt(entry.offset, bytes.size(), bytes.data(), sidecar::SectionName(s));
      return CheckedSection(std::move(bytes), path, s);
    };
    const std::vector<std::uint8_t> tables = section(sidecar::Tables);
    m_Book = CodeBook::Parse(tables.data(), tables.size(), path);

    for (std::size_t s : { std::size_t(sidecar::Index), std::size_t(sidecar::Metadata) })
    {
      const std::size_t record = s == sidecar::Index ? sidecar::kIndexRecordSize : sidecar::kMetadataRecordSize;
      if (m_Header.sections[s].rawLength != blocks * record)
      {
        throw CodecError(CodecErrorCode::Corrupt, path, sidecar::SectionName(s), "length does not match the block count");
      }
    }
    const std::vector<std::uint8_t> indexDeflated = section(sidecar::Index);
    const std::vector<std::uint8_t> index = sidecar::Inflate(indexDeflated.data(), indexDeflated.size(),
                                                             blocks * sidecar::kIndexRecordSize, path, "index");
    m_PartLengths.resize(blocks * 5);
    m_BlockOffsets.resize(blocks + 1);
    std::uint64_t offset = m_Header.sections[sidecar::Data].offset;
    for (std::size_t b = 0; b < blocks; ++b)
    {
      m_BlockOffsets[b] = offset;
      for (std::size_t part = 0; part < kReadLevelCount; ++part)
      {
        std::uint16_t length;
        std::memcpy(&length, index.data() + b * sidecar::kIndexRecordSize + 2 * part, 2);
        m_PartLengths[b * kReadLevelCount + part] = length;
        offset += length;
      }
    }
    m_BlockOffsets[blocks] = offset;
    if (offset != m_Header.sections[sidecar::Data].offset + m_Header.sections[sidecar::Data].storedLength)
    {
      throw CodecError(CodecErrorCode::Corrupt, path, "index", "part lengths do not add up to the data section");
    }

    const std::vector<std::uint8_t> metadataDeflated = section(sidecar::Metadata);
    const std::vector<std::uint8_t> metadata = sidecar::Inflate(
      metadataDeflated.data(), metadataDeflated.size(), blocks * sidecar::kMetadataRecordSize, path, "metadata");
    m_Metadata.resize(blocks);
    for (std::size_t b = 0; b < blocks; ++b)
    {
      m_Metadata[b] = sidecar::ReadMetadataRecord(metadata.data() + b * sidecar::kMetadataRecordSize, b, path);
    }
  }
  catch (...)
  {
    ::close(m_File);
    throw;
  }
}

SidecarReader::~SidecarReader()
{
  ::close(m_File);
}

void
SidecarReader::ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out, const char * section) const
{
  std::size_t done = 0;
  while (done < length)
  {
    const ssize_t n = ::pread(m_File, out + done, length - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      throw CodecError(n == 0 ? CodecErrorCode::Truncated : CodecErrorCode::Io, m_Path, section,
                       n == 0 ? "the file ends early (truncated)" : std::string("read failed: ") + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  m_BytesRead += length;
}

std::uint64_t
SidecarReader::PrefixLength(std::size_t block, Level level) const
{
  std::uint64_t length = 0;
  for (std::size_t part = 0; part < PartCount(level); ++part)
  {
    length += PartLength(block, part);
  }
  return length;
}

void
SidecarReader::DecodeCoefficients(const std::uint8_t * prefix, std::size_t block, std::size_t lastPart,
                                  BlockCoefficients & coefficients) const
{
  coefficients.fill(0);
  for (std::size_t part = 0; part <= lastPart; ++part)
  {
    const std::uint32_t length = PartLength(block, part);
    if (length > 0)
    {
      const PartProblem problem = DecodePart(prefix, length, part, m_Book, coefficients);
      if (!problem.text.empty())
      {
        throw CodecError(problem.code, m_Path, "data",
                         "block " + std::to_string(block) + " part " + LevelName(LevelOfPart(part)) + ": " +
                           problem.text);
      }
    }
    prefix += length;
  }
  Dequantize(coefficients, m_Header.quantization, lastPart);
}

void
SidecarReader::Reconstruct(BlockCoefficients & coefficients, Level level, std::int16_t * out)
{
  wavelet::Inverse53(coefficients.data(), level);
  for (std::size_t n = 0; n < kBlockVoxels; ++n)
  {
    out[n] = static_cast<std::int16_t>(std::clamp(coefficients[n], -32768, 32767));
  }
}

void
SidecarReader::DecodePrefix(const std::uint8_t * prefix, std::size_t block, Level level, std::int16_t * out) const
{
  BlockCoefficients coefficients;
  DecodeCoefficients(prefix, block, PartIndex(level), coefficients);
  Reconstruct(coefficients, level, out);
}

std::vector<std::uint8_t>
SidecarReader::ReadPrefix(std::size_t block, Level level) const
{
  if (block >= m_Header.blockCount || level == Level::Discarded)
  {
    throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data",
                     "no block " + std::to_string(block) + " at " + LevelName(level));
  }
  std::vector<std::uint8_t> prefix(PrefixLength(block, level));
  ReadAt(m_BlockOffsets[block], prefix.size(), prefix.data(), "data");
  return prefix;
}

void
SidecarReader::DecodeBlock(std::size_t block, Level level, std::int16_t * out) const
{
  DecodePrefix(ReadPrefix(block, level).data(), block, level, out);
}

void
SidecarReader::DecodeBlockLevels(std::size_t block,
                                 std::array<std::array<std::int16_t, kBlockVoxels>, kReadLevelCount> & out) const
{
  const std::vector<std::uint8_t> prefix = ReadPrefix(block, Level::L16);
  BlockCoefficients               all;
  DecodeCoefficients(prefix.data(), block, PartIndex(Level::L16), all);
  for (const Level level : kReadLevels)
  {
    BlockCoefficients coefficients = all; // Reconstruct zeroes what lies beyond the level
    Reconstruct(coefficients, level, out[PartIndex(level)].data());
  }
}

std::uint64_t
SidecarReader::DecodeBlockSamples(std::size_t block, Level level, std::int16_t * out) const
{
  const std::vector<std::uint8_t> prefix = ReadPrefix(block, level);
  BlockCoefficients               coefficients;
  DecodeCoefficients(prefix.data(), block, PartIndex(level), coefficients);
  wavelet::InverseToSamples(coefficients.data(), level);
  const std::size_t side = Side(level);
  for (std::size_t z = 0; z < side; ++z)
    for (std::size_t y = 0; y < side; ++y)
      for (std::size_t x = 0; x < side; ++x)
      {
        out[(z * side + y) * side + x] =
          static_cast<std::int16_t>(std::clamp(coefficients[(z * kBlockSide + y) * kBlockSide + x], -32768, 32767));
      }
  return prefix.size();
}

std::array<std::size_t, 3>
SidecarReader::SizeAt(Level level) const
{
  const std::size_t          reduction = kBlockSide / std::max<std::size_t>(1, Side(level));
  std::array<std::size_t, 3> size{};
  for (std::size_t a = 0; a < 3; ++a)
  {
    size[a] = (m_Header.geometry.size[a] + reduction - 1) / reduction;
  }
  return size;
}

std::uint64_t
SidecarReader::DecodeRegion(Level level, const std::array<std::size_t, 3> & start, const std::array<std::size_t, 3> & size,
                            std::int16_t * out, const ProgressCallback & progress) const
{
  const std::array<std::size_t, 3> full = SizeAt(level);
  const std::size_t                side = Side(level);
  std::array<std::size_t, 3>       firstBlock{}, blockCount{};
  for (std::size_t a = 0; a < 3; ++a)
  {
    if (level == Level::Discarded || size[a] == 0 || start[a] >= full[a] || size[a] > full[a] - start[a])
    {
      throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data",
                       "the box does not lie inside the volume at " + LevelName(level));
    }
    firstBlock[a] = start[a] / side;
    blockCount[a] = (start[a] + size[a] - 1) / side - firstBlock[a] + 1;
  }
  const std::size_t          touched = blockCount[0] * blockCount[1] * blockCount[2];
  std::atomic<std::uint64_t> read{ 0 };
  std::atomic<std::size_t>   finished{ 0 };
  ParallelFor(0, touched, [&](std::size_t n) {
    const std::array<std::size_t, 3> c{ firstBlock[0] + n % blockCount[0],
                                        firstBlock[1] + (n / blockCount[0]) % blockCount[1],
                                        firstBlock[2] + n / (blockCount[0] * blockCount[1]) };
    const std::size_t block = (c[2] * m_Grid.BlockCounts()[1] + c[1]) * m_Grid.BlockCounts()[0] + c[0];
    std::int16_t      samples[kBlockVoxels];
    read += DecodeBlockSamples(block, level, samples);
    // The block's samples inside the box: [low, high) per axis, in samples of the level.
    std::array<std::size_t, 3> low{}, high{};
    for (std::size_t a = 0; a < 3; ++a)
    {
      low[a] = std::max(start[a], c[a] * side);
      high[a] = std::min(start[a] + size[a], (c[a] + 1) * side);
    }
    for (std::size_t z = low[2]; z < high[2]; ++z)
      for (std::size_t y = low[1]; y < high[1]; ++y)
        for (std::size_t x = low[0]; x < high[0]; ++x)
        {
          out[((z - start[2]) * size[1] + (y - start[1])) * size[0] + (x - start[0])] =
            samples[((z - c[2] * side) * side + (y - c[1] * side)) * side + (x - c[0] * side)];
        }
    if (progress)
    {
      progress(double(++finished) / double(touched));
    }
  });
  return read;
}

std::uint64_t
SidecarReader::DecodeVolume(const std::vector<Level> & levels, std::int16_t * volume, std::int16_t fill,
                            const ProgressCallback & progress) const
{
  if (levels.size() != m_Header.blockCount)
  {
    throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data", "the level map does not have one level per block");
  }
  for (const Level level : levels)
  {
    if (!IsLevel(static_cast<unsigned>(level)))
    {
      throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data",
                       "level " + std::to_string(static_cast<unsigned>(level)) + " does not exist (0, 1, 2, 4, 8 or 16)");
    }
  }
  const auto &             counts = m_Grid.BlockCounts();
  const std::size_t        rows = counts[1] * counts[2];
  std::atomic<std::uint64_t> read{ 0 };
  std::atomic<std::size_t>   finished{ 0 };
  // A work item is a row of blocks along x; prefixes that follow each other in the file
  // (a block read whole, then the next) are read with one call.
  ParallelFor(0, rows, [&](std::size_t row) {
    const std::size_t         first = row * counts[0], end = first + counts[0];
    std::vector<std::uint8_t> buffer;
    std::int16_t              decoded[kBlockVoxels];
    std::size_t               b = first;
    while (b < end)
    {
      if (levels[b] == Level::Discarded)
      {
        std::fill(decoded, decoded + kBlockVoxels, fill);
        m_Grid.Insert(decoded, b, volume);
        ++b;
        continue;
      }
      std::size_t   runEnd = b + 1;
      std::uint64_t runLength = PrefixLength(b, levels[b]);
      while (runEnd < end && levels[runEnd] != Level::Discarded &&
             m_BlockOffsets[runEnd - 1] + PrefixLength(runEnd - 1, levels[runEnd - 1]) == m_BlockOffsets[runEnd])
      {
        runLength += PrefixLength(runEnd, levels[runEnd]);
        ++runEnd;
      }
      const std::uint64_t runStart = m_BlockOffsets[b];
      buffer.resize(runLength);
      ReadAt(runStart, runLength, buffer.data(), "data");
      read += runLength;
      for (; b < runEnd; ++b)
      {
        DecodePrefix(buffer.data() + (m_BlockOffsets[b] - runStart), b, levels[b], decoded);
        m_Grid.Insert(decoded, b, volume);
      }
    }
    if (progress)
    {
      progress(double(++finished) / double(rows));
    }
  });
  return read;
}

} // namespace tfad
