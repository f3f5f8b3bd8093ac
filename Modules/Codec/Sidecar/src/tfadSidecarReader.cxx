#include "tfadSidecarReader.h"

#include "tfadBlockCoder.h"
#include "tfadRefinementLanes.h"

#include "tfadCodecError.h"
#include "tfadCrc32c.h"
#include "tfadMemoryLimit.h"
#include "tfadParallel.h"

#include <algorithm>
#include <atomic>
#include <cstring>

namespace tfad
{
static_assert(SidecarReader::kBlocksDecodedTogether == coefficients::kLanes, "a block a lane");

namespace
{
/** The thread's coefficients of the blocks it decodes side by side. */
std::vector<BlockCoefficients> &
LaneBlocks()
{
  thread_local std::vector<BlockCoefficients> blocks(SidecarReader::kBlocksDecodedTogether);
  return blocks;
}

/** Where a block of the grid lies in a volume of `size`, for the lanes to write it. */
coefficients::LaneDestination
LaneDestinationOf(const BlockGrid & grid, const std::array<std::size_t, 3> & size, std::size_t block,
                  std::int16_t * volume)
{
  const auto c = grid.BlockCoordinates(block);
  const auto valid = grid.ValidExtent(block);
  return { volume + ((c[2] * kBlockSide * size[1]) + c[1] * kBlockSide) * size[0] + c[0] * kBlockSide, valid[0],
           valid[1], valid[2] };
}

/** A section's bytes without their trailing CRC, after checking it (continuing from the header's binding). */
std::vector<std::uint8_t>
CheckedSection(std::vector<std::uint8_t> bytes, std::uint32_t binding, const std::string & file, const char * section)
{
  if (bytes.size() < 4)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, section, "too short for its checksum");
  }
  std::uint32_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
  bytes.resize(bytes.size() - 4);
  if (Crc32c(bytes.data(), bytes.size(), binding) != stored)
  {
    throw CodecError(CodecErrorCode::Checksum, file, section,
                     binding == 0 ? "checksum mismatch"
                                  : "checksum mismatch (the section, or the header fields it is bound to, changed)");
  }
  return bytes;
}
} // namespace

SidecarReader::SidecarReader(const std::string & path)
  : SidecarReader(OpenFileSource(path))
{}

SidecarReader::SidecarReader(std::unique_ptr<ByteSource> source)
  : m_Source(std::move(source))
  , m_Path(m_Source->Name())
{
  const std::uint64_t       fileSize = m_Source->Size();
  std::vector<std::uint8_t> header(std::min<std::uint64_t>(fileSize, sidecar::kHeaderSize));
  ReadAt(0, header.size(), header.data(), "header");
  m_Header = sidecar::ParseHeader(header.data(), header.size(), fileSize, m_Path);
  m_Grid = BlockGrid(m_Header.geometry.size);
  RequireMemoryForBlocks();
  PrefetchSections();
  ReadTables();
  ReadIndex();
  ReadMetadata();
  if (m_Header.attributes.storedLength > 0)
  {
    const std::vector<std::uint8_t> deflated = ReadSection(m_Header.attributes, "attributes");
    m_SourceAttributes =
      sidecar::Inflate(deflated.data(), deflated.size(), std::size_t(m_Header.attributes.rawLength), m_Path, "attributes");
  }
}

void
SidecarReader::RequireMemoryForBlocks() const
{
  const std::string & path = m_Path;
  const std::size_t   blocks = m_Header.blockCount;
  // What this reader holds per block, with the inflated sections, before any of it is made.
  constexpr std::size_t perBlock = sidecar::kIndexRecordSize + sidecar::kMetadataRecordSize +
                                   kSegmentCount * (sizeof(std::uint16_t) + sizeof(std::uint64_t)) + sizeof(BlockMetadata);
  try
  {
    RequireMemory({ blocks, perBlock }, "the block index and meta-data (" + std::to_string(blocks) + " blocks)");
  }
  catch (const std::runtime_error & e)
  {
    throw CodecError(CodecErrorCode::InvalidArgument, path, "header", e.what());
  }
}

std::vector<std::uint8_t>
SidecarReader::ReadSection(const sidecar::SectionEntry & entry, const char * name) const
{
  std::vector<std::uint8_t> bytes(entry.storedLength);
  ReadAt(entry.offset, bytes.size(), bytes.data(), name);
  return CheckedSection(std::move(bytes), m_Header.binding, m_Path, name);
}

void
SidecarReader::PrefetchSections() const
{
  // Everything before the block data in one go (a remote source's first request after the header).
  std::vector<ByteRange> sections;
  for (std::size_t s : { std::size_t(sidecar::Tables), std::size_t(sidecar::Index), std::size_t(sidecar::Metadata) })
  {
    sections.push_back({ m_Header.sections[s].offset, m_Header.sections[s].storedLength });
  }
  if (m_Header.attributes.storedLength > 0)
  {
    sections.push_back({ m_Header.attributes.offset, m_Header.attributes.storedLength });
  }
  std::sort(sections.begin(), sections.end(), [](const ByteRange & a, const ByteRange & b) { return a.offset < b.offset; });
  Prefetch(sections, "tables");
}

void
SidecarReader::ReadTables()
{
  const std::string & path = m_Path;
  const std::vector<std::uint8_t> tablesDeflated = ReadSection(m_Header.sections[sidecar::Tables], "tables");
  constexpr std::size_t           tableBytes = CodeBook::kTableCount * 2 * coefficients::kSymbolCount;
  if (m_Header.sections[sidecar::Tables].rawLength != tableBytes)
  {
    throw CodecError(CodecErrorCode::Corrupt, path, "tables", "length does not match the table count");
  }
  const std::vector<std::uint8_t> tables =
    sidecar::Inflate(tablesDeflated.data(), tablesDeflated.size(), tableBytes, path, "tables");
  m_Book = std::make_unique<const CodeBook>(CodeBook::Parse(tables.data(), tables.size(), path));
}

void
SidecarReader::ReadIndex()
{
  const std::string &  path = m_Path;
  const std::size_t    blocks = m_Header.blockCount;
  for (std::size_t s : { std::size_t(sidecar::Index), std::size_t(sidecar::Metadata) })
  {
    const std::size_t record = s == sidecar::Index ? sidecar::kIndexRecordSize : sidecar::kMetadataRecordSize;
    if (m_Header.sections[s].rawLength != blocks * record)
    {
      throw CodecError(CodecErrorCode::Corrupt, path, sidecar::SectionName(s), "length does not match the block count");
    }
  }
  const std::vector<std::uint8_t> indexDeflated = ReadSection(m_Header.sections[sidecar::Index], "index");
  const std::vector<std::uint8_t> index = sidecar::Inflate(indexDeflated.data(), indexDeflated.size(),
                                                           blocks * sidecar::kIndexRecordSize, path, "index");
  m_SegmentLengths.resize(blocks * kSegmentCount);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    for (std::size_t s = 0; s < kSegmentCount; ++s)
    {
      const std::uint8_t * at = index.data() + b * sidecar::kIndexRecordSize + 2 * s;
      const auto           length = static_cast<std::uint16_t>(at[0] | (at[1] << 8));
      if (length > 0 && length < 8)
      {
        throw CodecError(CodecErrorCode::Corrupt, path, "index",
                         "block " + std::to_string(b) + ": a segment shorter than its state and checksum");
      }
      m_SegmentLengths[b * kSegmentCount + s] = length;
    }
  }
  m_SegmentOffsets.resize(blocks * kSegmentCount);
  std::uint64_t offset = m_Header.sections[sidecar::Data].offset;
  sidecar::ForEachStoredSegment(0, blocks, m_Header.BlocksPerGroup(), [&](std::size_t b, std::size_t s) {
    m_SegmentOffsets[b * kSegmentCount + s] = offset;
    offset += SegmentLength(b, s);
  });
  if (offset != m_Header.sections[sidecar::Data].offset + m_Header.sections[sidecar::Data].storedLength)
  {
    throw CodecError(CodecErrorCode::Corrupt, path, "index", "part lengths do not add up to the data section");
  }
}

void
SidecarReader::ReadMetadata()
{
  const std::string &  path = m_Path;
  const std::size_t    blocks = m_Header.blockCount;
  const std::vector<std::uint8_t> metadataDeflated = ReadSection(m_Header.sections[sidecar::Metadata], "metadata");
  const std::vector<std::uint8_t> metadata = sidecar::Inflate(
    metadataDeflated.data(), metadataDeflated.size(), blocks * sidecar::kMetadataRecordSize, path, "metadata");
  m_Metadata.resize(blocks);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    const auto valid = m_Grid.ValidExtent(b);
    m_Metadata[b] = sidecar::ReadMetadataRecord(metadata.data() + b * sidecar::kMetadataRecordSize, b,
                                                valid[0] * valid[1] * valid[2], path);
  }
}

SidecarReader::~SidecarReader() = default;

void
SidecarReader::ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out, const char * section,
                      bool counted) const
{
  const ByteSource::Failure failure = m_Source->ReadAt(offset, length, out);
  if (!failure.text.empty())
  {
    throw CodecError(failure.code, m_Path, section, failure.text);
  }
  m_BytesRead += counted ? length : 0;
}

/** \brief Ranges of the file to read, added in ascending order, and the bytes they add up to.
 *
 * A range that starts where the last one ends extends it; so does one after a gap of at most
 * `readThrough` bytes (ByteSource::ReadThroughGap), which is read with it and not used. */
class SidecarReader::ReadPlan
{
public:
  explicit ReadPlan(std::uint64_t readThrough = 0)
    : m_ReadThrough(readThrough)
  {}
  /** Adds a range; returns where it will lie in the buffer that Read fills. */
  std::uint64_t Add(std::uint64_t offset, std::uint64_t length)
  {
    const std::uint64_t end = m_Ranges.empty() ? 0 : m_Ranges.back().first + m_Ranges.back().second;
    if (!m_Ranges.empty() && offset >= end && offset - end <= m_ReadThrough)
    {
      m_Ranges.back().second = offset + length - m_Ranges.back().first;
      m_BufferBytes += offset - end;
    }
    else
    {
      m_Ranges.emplace_back(offset, length);
    }
    m_Bytes += length;
    m_BufferBytes += length;
    return m_BufferBytes - length;
  }
  /** The bytes of the ranges added, without the gaps read through. */
  std::uint64_t                                                Bytes() const { return m_Bytes; }
  std::uint64_t                                                BufferBytes() const { return m_BufferBytes; }
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> & Ranges() const { return m_Ranges; }

private:
  std::vector<std::pair<std::uint64_t, std::uint64_t>> m_Ranges;
  std::uint64_t                                        m_ReadThrough;
  std::uint64_t                                        m_Bytes = 0;
  std::uint64_t                                        m_BufferBytes = 0;
};

std::uint64_t
SidecarReader::PartLength(std::size_t block, std::size_t part) const
{
  std::uint64_t length = 0;
  for (std::size_t s = 0; s < kSegmentCount; ++s)
  {
    length += kSegments[s].part == part ? SegmentLength(block, s) : 0;
  }
  return length;
}

std::uint64_t
SidecarReader::PrefixLength(std::size_t block, Level level, std::size_t precision) const
{
  std::uint64_t length = 0;
  for (std::size_t s = 0; s < kSegmentCount; ++s)
  {
    length += Reads(kSegments[s], level, precision) ? SegmentLength(block, s) : 0;
  }
  return length;
}

void
SidecarReader::CheckState(std::size_t block, Level level, std::size_t precision) const
{
  if (block >= m_Header.blockCount || level == Level::Discarded || !IsLevel(unsigned(level)) ||
      precision > kExactPrecision)
  {
    throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data",
                     "no block " + std::to_string(block) + " at " + LevelName(level) + ", precision " +
                       std::to_string(precision));
  }
}

void
SidecarReader::PlanSegment(std::size_t block, std::size_t segment, Level level, std::size_t precision,
                           ReadPlan & plan, SegmentPlacement & placement) const
{
  const std::uint32_t length = SegmentLength(block, segment);
  if (length > 0 && Reads(kSegments[segment], level, precision))
  {
    placement.position[segment] = plan.Add(m_SegmentOffsets[block * kSegmentCount + segment], length);
  }
}

SidecarReader::SegmentPlacement
SidecarReader::Plan(std::size_t block, Level level, std::size_t precision, ReadPlan & plan) const
{
  CheckState(block, level, precision);
  SegmentPlacement placement;
  for (std::size_t s = 0; s < kSegmentCount; ++s)
  {
    PlanSegment(block, s, level, precision, plan, placement);
  }
  return placement;
}

void
SidecarReader::PlanRows(std::size_t first, std::size_t count, const std::vector<Level> & levels,
                        const std::vector<std::uint8_t> & precisions, ReadPlan & plan,
                        std::vector<SegmentPlacement> & placements) const
{
  const auto precisionOf = [&](std::size_t b) -> std::size_t {
    return precisions.empty() ? kExactPrecision : precisions[b];
  };
  placements.assign(count, {});
  for (std::size_t b = first; b < first + placements.size(); ++b)
  {
    if (levels[b] != Level::Discarded)
    {
      CheckState(b, levels[b], precisionOf(b));
    }
  }
  // In the file's order, so that segments stored side by side make one range.
  sidecar::ForEachStoredSegment(first, first + placements.size(), m_Header.BlocksPerGroup(), [&](std::size_t b, std::size_t s) {
    if (levels[b] != Level::Discarded)
    {
      PlanSegment(b, s, levels[b], precisionOf(b), plan, placements[b - first]);
    }
  });
}

std::vector<std::uint8_t>
SidecarReader::Read(const ReadPlan & plan) const
{
  std::vector<std::uint8_t> buffer(plan.BufferBytes());
  std::uint64_t             at = 0;
  for (const auto & [offset, length] : plan.Ranges())
  {
    ReadAt(offset, length, buffer.data() + at, "data", false);
    at += length;
  }
  m_BytesRead += plan.Bytes(); // the gaps read through are not what the blocks read
  return buffer;
}

void
SidecarReader::Prefetch(const std::vector<ByteRange> & ranges, const char * section) const
{
  const ByteSource::Failure failure = m_Source->Prefetch(ranges);
  if (!failure.text.empty())
  {
    throw CodecError(failure.code, m_Path, section, failure.text);
  }
}

void
SidecarReader::Prefetch(const std::vector<Level> & levels, const std::vector<std::uint8_t> & precisions) const
{
  if (levels.size() != m_Header.blockCount || (!precisions.empty() && precisions.size() != m_Header.blockCount))
  {
    throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data",
                     "the level and precision maps do not have one entry per block");
  }
  ReadPlan plan;
  for (std::size_t b = 0; b < levels.size(); ++b)
  {
    if (levels[b] != Level::Discarded)
    {
      CheckState(b, levels[b], precisions.empty() ? kExactPrecision : precisions[b]);
    }
  }
  // The whole file's order, not row by row: a remote source takes the ranges ascending.
  SegmentPlacement unused;
  sidecar::ForEachStoredSegment(0, levels.size(), m_Header.BlocksPerGroup(), [&](std::size_t b, std::size_t s) {
    if (levels[b] != Level::Discarded)
    {
      PlanSegment(b, s, levels[b], precisions.empty() ? kExactPrecision : precisions[b], plan, unused);
    }
  });
  std::vector<ByteRange> ranges;
  ranges.reserve(plan.Ranges().size());
  for (const auto & [offset, length] : plan.Ranges())
  {
    ranges.push_back({ offset, length });
  }
  Prefetch(ranges, "data");
}

StoredSegments
SidecarReader::Stored(const std::uint8_t * buffer, const SegmentPlacement & placement, std::size_t block) const
{
  StoredSegments stored;
  for (std::size_t s = 0; s < kSegmentCount; ++s)
  {
    stored.segments[s] = buffer + placement.position[s];
    stored.lengths[s] = SegmentLength(block, s);
  }
  return stored;
}

void
SidecarReader::ThrowSegmentProblem(std::size_t block, const PartProblem & problem, std::size_t failed) const
{
  const Segment & segment = kSegments[failed];
  throw CodecError(problem.code, m_Path, "data",
                   "block " + std::to_string(block) + " part " + LevelName(LevelOfPart(segment.part)) +
                     (IsLayered(segment.part) ? " layer " + std::to_string(segment.layer) : std::string()) + ": " +
                     problem.text);
}

void
SidecarReader::DecodeQuantized(const std::uint8_t * buffer, const SegmentPlacement & placement, std::size_t block,
                                  Level level, std::size_t precision, BlockCoefficients & coefficients) const
{
  std::size_t       failed = 0;
  const PartProblem problem = DecodeSegments(Stored(buffer, placement, block), level, precision, m_Header.layerShifts,
                                             *m_Book, m_Header.binding, coefficients, &failed);
  if (!problem.text.empty())
  {
    ThrowSegmentProblem(block, problem, failed);
  }
}

void
SidecarReader::DecodeRows(const std::uint8_t * buffer, const std::vector<SegmentPlacement> & placements,
                         std::size_t first, const std::vector<Level> & levels,
                         const std::vector<std::uint8_t> & precisions, std::int16_t * volume, std::int16_t fill) const
{
  constexpr std::size_t lanes = kBlocksDecodedTogether;
  const auto            precisionOf = [&](std::size_t b) -> std::size_t {
    return precisions.empty() ? kExactPrecision : precisions[b];
  };
  std::vector<BlockCoefficients> & coefficients = LaneBlocks();
  // Nothing to dequantise: the lanes may invert the blocks and write them into the volume.
  const bool lossless = std::all_of(m_Header.quantization.begin(), m_Header.quantization.end(),
                                    [](std::uint16_t step) { return step == 1; });
  const auto & size = m_Header.geometry.size;
  std::array<coefficients::LaneDestination, lanes> destinations;
  const SampleDestinations                        samples{ destinations.data(), size[0], size[0] * size[1] };
  std::vector<bool>                taken(placements.size(), false);
  for (std::size_t i = 0; i < placements.size(); ++i)
  {
    const std::size_t b = first + i;
    if (taken[i] || levels[b] == Level::Discarded)
    {
      if (!taken[i])
      {
        m_Grid.Fill(fill, b, volume);
      }
      continue;
    }
    // This block and the next ones of the work item at its state, up to a lane each.
    std::array<std::size_t, lanes>    group{};
    std::array<StoredSegments, lanes> stored;
    std::size_t                       count = 0;
    for (std::size_t j = i; j < placements.size() && count < lanes; ++j)
    {
      if (!taken[j] && levels[first + j] == levels[b] && precisionOf(first + j) == precisionOf(b))
      {
        taken[j] = true;
        stored[count] = Stored(buffer, placements[j], first + j);
        destinations[count] = LaneDestinationOf(m_Grid, size, first + j, volume);
        group[count++] = first + j;
      }
    }
    std::array<SegmentsDecoded, lanes> results;
    DecodeSegmentsSideBySide(stored.data(), count, levels[b], precisionOf(b), m_Header.layerShifts, *m_Book,
                             m_Header.binding, lossless ? &samples : nullptr, coefficients.data(), results.data());
    for (std::size_t k = 0; k < count; ++k)
    {
      if (!results[k].problem.text.empty())
      {
        ThrowSegmentProblem(group[k], results[k].problem, results[k].failedSegment);
      }
      if (!results[k].inverted)
      {
        Dequantized(coefficients[k], group[k], levels[b]);
        wavelet::Inverse53(coefficients[k].data(), levels[b]);
        m_Grid.InsertClamped(coefficients[k].data(), group[k], volume);
      }
    }
  }
}

void
SidecarReader::Dequantized(BlockCoefficients & coefficients, std::size_t block, Level level) const
{
  if (!Dequantize(coefficients, m_Header.quantization, PartIndex(level)))
  {
    ThrowBeyondTheCodersRange(block);
  }
}

void
SidecarReader::ThrowBeyondTheCodersRange(std::size_t block) const
{
  throw CodecError(CodecErrorCode::Corrupt, m_Path, "data",
                   "block " + std::to_string(block) + ": a coefficient beyond the coder's range");
}

void
SidecarReader::DecodeCoefficients(const std::uint8_t * buffer, const SegmentPlacement & placement, std::size_t block,
                                  Level level, std::size_t precision, BlockCoefficients & coefficients) const
{
  DecodeQuantized(buffer, placement, block, level, precision, coefficients);
  Dequantized(coefficients, block, level);
}

std::uint64_t
SidecarReader::ReadCoefficients(std::size_t block, Level level, std::size_t precision,
                                BlockCoefficients & coefficients) const
{
  ReadPlan                        plan;
  const SegmentPlacement          placement = Plan(block, level, precision, plan);
  const std::vector<std::uint8_t> buffer = Read(plan);
  DecodeCoefficients(buffer.data(), placement, block, level, precision, coefficients);
  return plan.Bytes();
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
SidecarReader::DecodeBlock(std::size_t block, Level level, std::int16_t * out, std::size_t precision) const
{
  BlockCoefficients coefficients;
  ReadCoefficients(block, level, precision, coefficients);
  Reconstruct(coefficients, level, out);
}

void
SidecarReader::ReconstructStates(const BlockCoefficients & quantized, std::size_t block, BlockStates & out) const
{
  for (std::size_t n = 0; n < kReadStateCount; ++n)
  {
    if (!ReconstructState(quantized, m_Header.quantization, m_Header.layerShifts, kReadStates[n], out[n].data()))
    {
      ThrowBeyondTheCodersRange(block);
    }
  }
}

void
SidecarReader::DecodeBlockStates(std::size_t block, BlockStates & out) const
{
  ReadPlan                        plan;
  const SegmentPlacement          placement = Plan(block, Level::L16, kExactPrecision, plan);
  const std::vector<std::uint8_t> buffer = Read(plan);
  BlockCoefficients               quantized;
  DecodeQuantized(buffer.data(), placement, block, Level::L16, kExactPrecision, quantized);
  ReconstructStates(quantized, block, out);
}

SidecarReader::HeldBlocks
SidecarReader::ReadBlocksWhole(const std::vector<std::size_t> & blocks) const
{
  HeldBlocks held;
  if (blocks.empty())
  {
    return held;
  }
  if (!std::is_sorted(blocks.begin(), blocks.end()) || std::adjacent_find(blocks.begin(), blocks.end()) != blocks.end())
  {
    throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data", "the blocks to hold are not ascending");
  }
  const std::size_t          first = blocks.front(), end = blocks.back() + 1;
  std::vector<std::uint32_t> placeOf(end - first, std::uint32_t(-1)); // [b - first]: k, for held block k
  for (std::size_t k = 0; k < blocks.size(); ++k)
  {
    CheckState(blocks[k], Level::L16, kExactPrecision);
    placeOf[blocks[k] - first] = std::uint32_t(k);
  }
  held.m_Blocks = blocks;
  held.m_Placements.resize(blocks.size());
  ReadPlan plan(m_Source->ReadThroughGap());
  sidecar::ForEachStoredSegment(first, end, m_Header.BlocksPerGroup(), [&](std::size_t b, std::size_t s) {
    if (const std::uint32_t k = placeOf[b - first]; k != std::uint32_t(-1))
    {
      PlanSegment(b, s, Level::L16, kExactPrecision, plan, held.m_Placements[k]);
    }
  });
  held.m_Bytes = Read(plan);
  return held;
}

void
SidecarReader::DecodeBlockStates(const HeldBlocks & held, std::size_t first, std::size_t count, BlockStates * out) const
{
  if (count > kBlocksDecodedTogether || first > held.Count() || count > held.Count() - first)
  {
    throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data",
                     "no held blocks " + std::to_string(first) + " to " + std::to_string(first + count) + " of " +
                       std::to_string(held.Count()) + " (at most " + std::to_string(kBlocksDecodedTogether) +
                       " at once)");
  }
  std::array<StoredSegments, kBlocksDecodedTogether>  stored;
  std::array<SegmentsDecoded, kBlocksDecodedTogether> results;
  for (std::size_t i = 0; i < count; ++i)
  {
    stored[i] = Stored(held.m_Bytes.data(), held.m_Placements[first + i], held.m_Blocks[first + i]);
  }
  std::vector<BlockCoefficients> & quantized = LaneBlocks();
  DecodeSegmentsSideBySide(stored.data(), count, Level::L16, kExactPrecision, m_Header.layerShifts, *m_Book,
                           m_Header.binding, nullptr, quantized.data(), results.data());
  for (std::size_t i = 0; i < count; ++i)
  {
    if (!results[i].problem.text.empty())
    {
      ThrowSegmentProblem(held.m_Blocks[first + i], results[i].problem, results[i].failedSegment);
    }
    ReconstructStates(quantized[i], held.m_Blocks[first + i], out[i]);
  }
}

std::uint64_t
SidecarReader::DecodeBlockSamples(std::size_t block, Level level, std::int16_t * out, std::size_t precision) const
{
  BlockCoefficients   coefficients;
  const std::uint64_t read = ReadCoefficients(block, level, precision, coefficients);
  wavelet::InverseToSamples(coefficients.data(), level);
  const std::size_t side = Side(level);
  for (std::size_t z = 0; z < side; ++z)
    for (std::size_t y = 0; y < side; ++y)
      for (std::size_t x = 0; x < side; ++x)
      {
        out[(z * side + y) * side + x] =
          static_cast<std::int16_t>(std::clamp(coefficients[(z * kBlockSide + y) * kBlockSide + x], -32768, 32767));
      }
  return read;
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
  std::vector<Level>         levels(m_Header.blockCount, Level::Discarded);
  const auto                 blockAt = [&](std::size_t n) {
    const std::array<std::size_t, 3> c{ firstBlock[0] + n % blockCount[0],
                                        firstBlock[1] + (n / blockCount[0]) % blockCount[1],
                                        firstBlock[2] + n / (blockCount[0] * blockCount[1]) };
    return std::make_pair(c, (c[2] * m_Grid.BlockCounts()[1] + c[1]) * m_Grid.BlockCounts()[0] + c[0]);
  };
  for (std::size_t n = 0; n < touched; ++n)
  {
    levels[blockAt(n).second] = level;
  }
  Prefetch(levels);
  std::atomic<std::uint64_t> read{ 0 };
  std::atomic<std::size_t>   finished{ 0 };
  ParallelFor(0, touched, [&](std::size_t n) {
    const auto [c, block] = blockAt(n);
    std::int16_t samples[kBlockVoxels];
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
SidecarReader::DecodeVolume(const std::vector<Level> & levels, const std::vector<std::uint8_t> & precisions,
                            std::int16_t * volume, std::int16_t fill, const ProgressCallback & progress) const
{
  if (levels.size() != m_Header.blockCount)
  {
    throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data", "the level map does not have one level per block");
  }
  if (!precisions.empty() && precisions.size() != m_Header.blockCount)
  {
    throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data",
                     "the precision map does not have one precision per block");
  }
  for (const Level level : levels)
  {
    if (!IsLevel(static_cast<unsigned>(level)))
    {
      throw CodecError(CodecErrorCode::InvalidArgument, m_Path, "data",
                       "level " + std::to_string(static_cast<unsigned>(level)) + " does not exist (0, 1, 2, 4, 8 or 16)");
    }
  }
  Prefetch(levels, precisions);
  // A work item is a run of rows of blocks along x, read with one call per run of adjacent
  // segments (blocks read at the same state side by side make one run), enough blocks that those
  // at one state fill the groups decoded side by side.
  const std::size_t          row = m_Grid.BlockCounts()[0], blocks = levels.size();
  const std::size_t          itemBlocks = row * ((kBlocksPerWorkItem + row - 1) / row);
  const std::size_t          items = (blocks + itemBlocks - 1) / itemBlocks;
  std::atomic<std::uint64_t> read{ 0 };
  std::atomic<std::size_t>   finished{ 0 };
  ParallelFor(0, items, [&](std::size_t item) {
    const std::size_t             first = item * itemBlocks, count = std::min(itemBlocks, blocks - first);
    ReadPlan                      plan(m_Source->ReadThroughGap());
    std::vector<SegmentPlacement> placements;
    PlanRows(first, count, levels, precisions, plan, placements);
    const std::vector<std::uint8_t> buffer = Read(plan);
    read += plan.Bytes();
    DecodeRows(buffer.data(), placements, first, levels, precisions, volume, fill);
    if (progress)
    {
      progress(double(++finished) / double(items));
    }
  });
  const bool whole = std::all_of(levels.begin(), levels.end(), [](Level l) { return l == Level::L16; }) &&
                     std::all_of(precisions.begin(), precisions.end(), [](std::uint8_t p) { return p == kExactPrecision; });
  // Every part's CRC matched, but a header with a recomputed CRC can still change what the
  // parts mean (steps, sizes): the lossless volume must be the one the file was made from.
  if (whole && m_Header.IsLossless() &&
      Crc32c(volume, m_Header.geometry.VoxelCount() * sizeof(std::int16_t)) != m_Header.fingerprint)
  {
    throw CodecError(CodecErrorCode::Corrupt, m_Path, "data",
                     "the decoded volume does not match the fingerprint of the series it was made from (a "
                     "damaged or altered header?)");
  }
  return read;
}

} // namespace tfad
