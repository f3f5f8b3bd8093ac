#include "tfadSidecarWriter.h"

#include "tfadAtomicFile.h"
#include "tfadBlockCoder.h"
#include "tfadBlockGrid.h"
#include "tfadCodecError.h"
#include "tfadCrc32c.h"
#include "tfadParallel.h"
#include "tfadSidecarFormat.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace tfad
{
namespace
{
/** The quantisation step of each read level: L16 exact, then the options' four. */
using QuantizationSteps = std::array<std::uint16_t, kReadLevelCount>;

QuantizationSteps
StepsOf(const CompressionOptions & options)
{
  const auto & q = options.quantization;
  return { 1, q[0], q[1], q[2], q[3] };
}

/** The error of a state's voxels against L16 exact, summed per error group. */
struct GroupSums
{
  std::array<double, BlockMetadata::kErrorGroups> count{}, sum{}, squares{};
};

/** The centroids and state errors of `metadata` (whose equal-width histogram is made), from
 *  the voxels inside the volume (`inside`, in block order) and the quantised coefficients:
 *  each state against L16 exact as a reader reconstructs them. */
void
ProfileStates(const BlockCoefficients & quantized, const QuantizationSteps & steps, const LayerShifts & shifts,
              const std::array<std::size_t, 3> & valid, const std::int16_t * inside, BlockMetadata & metadata)
{
  const std::int32_t                           width = EqualWidthBinsOf(metadata.minimum, metadata.maximum).width;
  std::array<std::uint8_t, kBlockVoxels>       binOf{};
  std::array<double, BlockMetadata::kSegments> values{};
  for (std::size_t v = 0; v < valid[0] * valid[1] * valid[2]; ++v)
  {
    binOf[v] = static_cast<std::uint8_t>((inside[v] - metadata.minimum) / width);
    values[binOf[v]] += inside[v];
  }
  for (std::size_t k = 0; k < metadata.segmentCount; ++k)
  {
    const double count = metadata.segments[k].count;
    metadata.centroids[k] = count > 0 ? static_cast<float>(values[k] / count) : 0.0f;
  }
  std::array<std::int16_t, kBlockVoxels> exact, state;
  ReconstructState(quantized, steps, shifts, kReadStates[kFullState], exact.data());
  std::array<GroupSums, BlockMetadata::kProfiledStates> sums;
  for (std::size_t s = 0; s < BlockMetadata::kProfiledStates; ++s)
  {
    ReconstructState(quantized, steps, shifts, kReadStates[s + 1], state.data());
    std::size_t v = 0;
    for (std::size_t z = 0; z < valid[2]; ++z)
      for (std::size_t y = 0; y < valid[1]; ++y)
        for (std::size_t x = 0; x < valid[0]; ++x, ++v)
        {
          const std::size_t n = (z * kBlockSide + y) * kBlockSide + x, g = BlockMetadata::ErrorGroupOf(binOf[v]);
          const double      error = double(state[n]) - double(exact[n]);
          sums[s].count[g] += 1;
          sums[s].sum[g] += error;
          sums[s].squares[g] += error * error;
        }
  }
  // Each state's mean is its own, L8's for (L8, p), 0 for (L16, p); its spread is the RMS
  // about that mean: E[(e - m)^2] = E[e^2] - 2 m E[e] + m^2.
  constexpr std::size_t kL8 = StateIndex({ Level::L8, kExactPrecision }) - 1;
  for (std::size_t s = 0; s < BlockMetadata::kProfiledStates; ++s)
  {
    const Level level = kReadStates[s + 1].level;
    for (std::size_t g = 0; g < BlockMetadata::kErrorGroups; ++g)
    {
      const double count = sums[s].count[g];
      if (count == 0)
      {
        continue;
      }
      const double own = sums[s].sum[g] / count;
      const double given = level == Level::L16 ? 0.0 : level == Level::L8 ? sums[kL8].sum[g] / count : own;
      metadata.stateErrors[s].mean[g] = static_cast<float>(given);
      metadata.stateErrors[s].spread[g] =
        static_cast<float>(std::sqrt(std::max(0.0, sums[s].squares[g] / count - 2 * given * own + given * given)));
    }
  }
  metadata.hasStateErrors = true;
}

/** Per block: the transformed, quantised coefficients, and its meta-data from the voxels. */
BlockMetadata
TransformBlock(const BlockGrid & grid, const std::int16_t * voxels, std::size_t block, const QuantizationSteps & steps, const LayerShifts & shifts,
               bool profileStates, BlockCoefficients & coefficients)
{
  grid.Extract(voxels, block, coefficients.data());
  coefficients[kBlockVoxels] = 0;
  const auto                             valid = grid.ValidExtent(block);
  std::array<std::int16_t, kBlockVoxels> inside;
  std::size_t                            insideCount = 0;
  for (std::size_t z = 0; z < valid[2]; ++z)
    for (std::size_t y = 0; y < valid[1]; ++y)
      for (std::size_t x = 0; x < valid[0]; ++x)
        inside[insideCount++] = static_cast<std::int16_t>(coefficients[(z * 16 + y) * 16 + x]);
  BlockMetadata metadata = DescribeValues(inside.data(), insideCount, HistogramKind::EqualWidth);

  wavelet::Forward53(coefficients.data());
  Quantize(coefficients, steps);
  // C_RMS of what the decoder will reproduce: the dequantised coefficients; the layer errors
  // likewise, between exact and each lower precision. Integer sums of squares, so exact in any
  // order (|restored| < 2^24, kLimit): the loops run row by row, where they vectorise.
  BlockCoefficients restored = coefficients;
  Dequantize(restored, steps, kReadLevelCount - 1);
  for (std::size_t part = 1; part < kReadLevelCount; ++part)
  {
    std::int64_t                                    sum = 0;
    std::array<std::int64_t, kExactPrecision>       squares{};
    const std::array<unsigned, kExactPrecision>     shift{ ShiftAfter(shifts, part, 0), ShiftAfter(shifts, part, 1) };
    ForEachRunOfPart(part, [&](std::size_t first, std::size_t end) {
      for (std::size_t n = first; n < end; ++n)
      {
        sum += std::int64_t(restored[n]) * restored[n];
      }
      for (std::size_t precision = 0; IsLayered(part) && precision < kExactPrecision; ++precision)
      {
        std::int32_t rowSquares = 0; // a difference is below 2^shift <= 2^8: a row's sum fits in 32 bits
        for (std::size_t n = first; n < end; ++n)
        {
          const std::int32_t difference = coefficients[n] - FromLayer(coefficients::Shifted(coefficients[n], shift[precision]), shift[precision]);
          rowSquares += difference * difference;
        }
        squares[precision] += rowSquares;
      }
    });
    const double count = double(wavelet::PartScan(part).size());
    metadata.rms[part] = static_cast<float>(std::sqrt(double(sum) / count));
    for (std::size_t precision = 0; IsLayered(part) && precision < kExactPrecision; ++precision)
    {
      const double step = steps[part];
      metadata.layerErrorRms[part - 3][precision] = static_cast<float>(std::sqrt(step * step * double(squares[precision]) / count));
    }
  }
  if (profileStates && !metadata.IsConstant())
  {
    ProfileStates(coefficients, steps, shifts, valid, inside.data(), metadata);
  }
  return metadata;
}

/** One rANS table per segment and context, from the symbol statistics of the whole volume. */
CodeBook
BuildCodeBook(const SegmentHistograms & histograms)
{
  std::vector<std::vector<std::uint16_t>> tables(CodeBook::kTableCount);
  for (std::size_t segment = 0; segment < kSegmentCount; ++segment)
  {
    for (unsigned context = 0; context < (segment == 0 ? 1u : coefficients::kContexts); ++context)
    {
      std::vector<std::uint64_t> counts(coefficients::kSymbolCount, 0);
      // The L1 segment has a single table whatever its (always empty) neighbourhood says.
      for (unsigned c = (segment == 0 ? 0 : context); c < (segment == 0 ? coefficients::kContexts : context + 1); ++c)
      {
        for (std::size_t s = 0; s < coefficients::kSymbolCount; ++s)
        {
          counts[s] += histograms[segment][c][s];
        }
      }
      tables[CodeBook::Index(segment, context)] = rans::FrequencyTable::Normalize(counts);
    }
  }
  return CodeBook(std::move(tables));
}

void
AppendWithCrc(std::vector<std::uint8_t> & out, const std::vector<std::uint8_t> & section, std::uint32_t binding)
{
  out.insert(out.end(), section.begin(), section.end());
  const std::uint32_t crc = Crc32c(section.data(), section.size(), binding);
  const auto *        bytes = reinterpret_cast<const std::uint8_t *>(&crc);
  out.insert(out.end(), bytes, bytes + 4);
}

void
Validate(const VolumeDescription & volume, const CompressionOptions & options)
{
  for (unsigned a = 0; a < 3; ++a)
  {
    if (volume.geometry.size[a] == 0 || volume.geometry.size[a] > sidecar::kMaxDimension)
    {
      throw std::invalid_argument("volume dimensions must be 1.." + std::to_string(sidecar::kMaxDimension));
    }
    if (!(volume.geometry.spacing[a] > 0))
    {
      throw std::invalid_argument("voxel spacing must be positive");
    }
  }
  for (std::uint16_t step : options.quantization)
  {
    if (step == 0)
    {
      throw std::invalid_argument("quantization steps must be at least 1");
    }
  }
  if (const std::string problem = CheckLayerShifts(options.layerShifts); !problem.empty())
  {
    throw std::invalid_argument("precision layers: " + problem);
  }
}
} // namespace

std::vector<BlockMetadata>
DescribeBlocksExactly(const std::int16_t * voxels, const VolumeDescription & volume, const CompressionOptions & options)
{
  Validate(volume, options);
  const BlockGrid            grid(volume.geometry.size);
  const QuantizationSteps    steps = StepsOf(options);
  std::vector<BlockMetadata> metadata(grid.BlockCount());
  ParallelFor(0, metadata.size(), [&](std::size_t b) {
    BlockCoefficients coefficients;
    metadata[b] = TransformBlock(grid, voxels, b, steps, options.layerShifts, true, coefficients);
  });
  return metadata;
}

namespace
{
/** A compressed volume in the order of the file: header, sections, block parts. */
struct EncodedSidecar
{
  CompressionResult                      result;
  std::vector<std::vector<std::uint8_t>> pieces;
};

/** Reports the blocks done as a fraction of the whole compression: pass 1 is its first 45%,
 *  pass 2 the next. */
class PassProgress
{
public:
  PassProgress(const CompressionOptions & options, std::size_t blocks, double start)
    : m_Progress(options.progress)
    , m_Blocks(double(blocks))
    , m_Start(start)
  {}
  void BlockDone()
  {
    if (m_Progress)
    {
      m_Progress(m_Start + 0.45 * double(++m_Done) / m_Blocks);
    }
  }

private:
  const ProgressCallback & m_Progress;
  double                              m_Blocks, m_Start;
  std::atomic<std::size_t>            m_Done{ 0 };
};

/** Pass 1: every block's meta-data and the symbol histograms of the whole volume. Blocks go in
 *  chunks with histograms of their own, summed afterwards (integer sums: any order). */
void
DescribeAndCount(const BlockGrid & grid, const std::int16_t * voxels, const QuantizationSteps & steps,
                 const CompressionOptions & options, std::vector<BlockMetadata> & metadata, SegmentHistograms & histograms)
{
  constexpr std::size_t kChunk = 64;
  const std::size_t     blocks = grid.BlockCount();
  PassProgress          progress(options, blocks, 0.0);
  std::mutex            merge;
  metadata.resize(blocks);
  ParallelFor(0, (blocks + kChunk - 1) / kChunk, [&](std::size_t chunk) {
    auto              local = std::make_unique<SegmentHistograms>();
    BlockCoefficients coefficients;
    for (std::size_t b = chunk * kChunk; b < std::min(blocks, (chunk + 1) * kChunk); ++b)
    {
      metadata[b] = TransformBlock(grid, voxels, b, steps, options.layerShifts, false, coefficients);
      CountBlock(coefficients, options.layerShifts, *local);
      progress.BlockDone();
    }
    std::lock_guard<std::mutex> lock(merge);
    for (std::size_t segment = 0; segment < kSegmentCount; ++segment)
      for (unsigned c = 0; c < coefficients::kContexts; ++c)
        for (std::size_t s = 0; s < coefficients::kSymbolCount; ++s)
          histograms[segment][c][s] += (*local)[segment][c][s];
  });
}

/** Pass 2: every block's segments, coded with the volume's code book. */
struct CodedBlocks
{
  std::vector<std::vector<std::uint8_t>>                bytes;
  std::vector<std::array<std::uint16_t, kSegmentCount>> lengths;
};

CodedBlocks
CodeBlocks(const BlockGrid & grid, const std::int16_t * voxels, const QuantizationSteps & steps,
           const CompressionOptions & options, const CodeBook & book, std::uint32_t binding)
{
  const std::size_t blocks = grid.BlockCount();
  CodedBlocks       coded{ std::vector<std::vector<std::uint8_t>>(blocks), std::vector<std::array<std::uint16_t, kSegmentCount>>(blocks) };
  PassProgress      progress(options, blocks, 0.45);
  ParallelFor(0, blocks, [&](std::size_t b) {
    BlockCoefficients coefficients;
    grid.Extract(voxels, b, coefficients.data());
    coefficients[kBlockVoxels] = 0;
    wavelet::Forward53(coefficients.data());
    Quantize(coefficients, steps);
    EncodeBlock(coefficients, options.layerShifts, book, binding, coded.bytes[b], coded.lengths[b]);
    progress.BlockDone();
  });
  return coded;
}

/** The meta-data and index sections' raw bytes, and the counts of `result` they give. */
void
SerializeRecords(const std::vector<BlockMetadata> & metadata, const CodedBlocks & coded, std::vector<std::uint8_t> & metadataBytes,
                 std::vector<std::uint8_t> & index, CompressionResult & result)
{
  const std::size_t blocks = metadata.size();
  metadataBytes.assign(blocks * sidecar::kMetadataRecordSize, 0);
  index.clear();
  index.reserve(blocks * sidecar::kIndexRecordSize);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    sidecar::WriteMetadataRecord(metadata[b], metadataBytes.data() + b * sidecar::kMetadataRecordSize);
    result.constantBlocks += metadata[b].IsConstant() ? 1 : 0;
    for (std::size_t s = 0; s < kSegmentCount; ++s)
    {
      index.push_back(static_cast<std::uint8_t>(coded.lengths[b][s]));
      index.push_back(static_cast<std::uint8_t>(coded.lengths[b][s] >> 8));
      result.segmentBytes[s] += coded.lengths[b][s];
      result.partBytes[kSegments[s].part] += coded.lengths[b][s];
    }
  }
  for (const auto & block : coded.bytes)
  {
    result.dataBytes += block.size();
  }
}

/** The data section in the file's order (sidecar::ForEachStoredSegment). */
std::vector<std::uint8_t>
StoredData(std::size_t blocksPerGroup, const CodedBlocks & coded, std::uint64_t dataBytes)
{
  std::vector<std::uint8_t> data;
  data.reserve(dataBytes);
  sidecar::ForEachStoredSegment(0, coded.bytes.size(), blocksPerGroup, [&](std::size_t b, std::size_t s) {
    std::size_t start = 0;
    for (std::size_t before = 0; before < s; ++before)
    {
      start += coded.lengths[b][before];
    }
    const std::uint8_t * segment = coded.bytes[b].data() + start;
    data.insert(data.end(), segment, segment + coded.lengths[b][s]);
  });
  return data;
}

/** The file in order: header, the deflated sections with their CRCs, the source's attributes,
 *  the block data (StoredData); with the section offsets in the header and the byte counts in `result`. */
EncodedSidecar
Assemble(sidecar::Header header, const CodeBook & book, const std::vector<std::uint8_t> & index,
         const std::vector<std::uint8_t> & metadataBytes, const std::vector<std::uint8_t> & sourceAttributes,
         std::vector<std::uint8_t> data, CompressionResult result)
{
  std::array<std::vector<std::uint8_t>, sidecar::SectionCount> sections;
  const std::vector<std::uint8_t> tables = book.Serialize();
  AppendWithCrc(sections[sidecar::Tables], sidecar::Deflate(tables), header.binding);
  AppendWithCrc(sections[sidecar::Index], sidecar::Deflate(index), header.binding);
  AppendWithCrc(sections[sidecar::Metadata], sidecar::Deflate(metadataBytes), header.binding);
  const std::array<std::size_t, sidecar::SectionCount> rawLengths{ tables.size(), index.size(), metadataBytes.size(), 0 };
  std::uint64_t offset = sidecar::kHeaderSize;
  for (std::size_t s = 0; s < sidecar::Data; ++s)
  {
    header.sections[s] = { offset, sections[s].size(), rawLengths[s] };
    offset += sections[s].size();
  }
  std::vector<std::uint8_t> attributes;
  if (!sourceAttributes.empty())
  {
    AppendWithCrc(attributes, sidecar::Deflate(sourceAttributes), header.binding);
    header.attributes = { offset, attributes.size(), sourceAttributes.size() };
    offset += attributes.size();
  }
  header.sections[sidecar::Data] = { offset, result.dataBytes, result.dataBytes };
  result.attributeBytes = attributes.size();
  result.metadataBytes = offset - result.attributeBytes;
  result.fileBytes = offset + result.dataBytes;

  EncodedSidecar encoded{ result, {} };
  encoded.pieces.reserve(3 + sidecar::Data);
  encoded.pieces.push_back(sidecar::SerializeHeader(header));
  for (std::size_t s = 0; s < sidecar::Data; ++s)
  {
    encoded.pieces.push_back(std::move(sections[s]));
  }
  encoded.pieces.push_back(std::move(attributes));
  encoded.pieces.push_back(std::move(data));
  return encoded;
}

EncodedSidecar
Encode(const std::int16_t * voxels, const VolumeDescription & volume, const CompressionOptions & options)
{
  Validate(volume, options);
  const BlockGrid             grid(volume.geometry.size);
  const QuantizationSteps     steps = StepsOf(options);
  std::vector<BlockMetadata>  metadata;
  auto                        histograms = std::make_unique<SegmentHistograms>();
  DescribeAndCount(grid, voxels, steps, options, metadata, *histograms);
  const CodeBook book = BuildCodeBook(*histograms);
  // The header's fields first: the CRCs of the blocks and sections continue from their binding.
  sidecar::Header header;
  header.geometry = volume.geometry;
  header.encoding = volume.encoding;
  header.modality = volume.modality;
  header.seriesInstanceUID = volume.seriesInstanceUID;
  header.fingerprint = Crc32c(voxels, volume.geometry.VoxelCount() * sizeof(std::int16_t));
  header.quantization = steps;
  header.layerShifts = options.layerShifts;
  header.blockCount = grid.BlockCount();
  header.resampled = volume.resampled;
  header.binding = sidecar::Binding(header);
  CodedBlocks       coded = CodeBlocks(grid, voxels, steps, options, book, header.binding);
  CompressionResult result;
  result.blockCount = grid.BlockCount();
  std::vector<std::uint8_t> metadataBytes, index;
  SerializeRecords(metadata, coded, metadataBytes, index, result);
  std::vector<std::uint8_t> data = StoredData(header.BlocksPerGroup(), coded, result.dataBytes);
  coded = {};
  return Assemble(header, book, index, metadataBytes, volume.sourceAttributes, std::move(data), result);
}
} // namespace

CompressionResult
CompressVolume(const std::int16_t * voxels, const VolumeDescription & volume, const CompressionOptions & options,
               const std::string & path)
{
  const EncodedSidecar encoded = Encode(voxels, volume, options);
  AtomicFile           file(path);
  FILE *               out = std::fopen(file.TemporaryPath().c_str(), "wb");
  if (out == nullptr)
  {
    throw CodecError(CodecErrorCode::Io, path, "file", std::string("cannot create the file (") + std::strerror(errno) + ")");
  }
  int error = 0;
  for (const auto & piece : encoded.pieces)
  {
    if (error == 0 && !piece.empty() && std::fwrite(piece.data(), 1, piece.size(), out) != piece.size())
    {
      error = errno;
    }
  }
  if (std::fclose(out) != 0 && error == 0)
  {
    error = errno;
  }
  if (error != 0)
  {
    throw CodecError(CodecErrorCode::Io, path, "file", std::string("cannot write (") + std::strerror(error) + ")");
  }
  file.Commit();
  if (options.progress)
  {
    options.progress(1.0);
  }
  return encoded.result;
}

CompressionResult
CompressVolumeToMemory(const std::int16_t * voxels, const VolumeDescription & volume,
                       const CompressionOptions & options, std::vector<std::uint8_t> & bytes)
{
  const EncodedSidecar encoded = Encode(voxels, volume, options);
  bytes.clear();
  bytes.reserve(encoded.result.fileBytes);
  for (const auto & piece : encoded.pieces)
  {
    bytes.insert(bytes.end(), piece.begin(), piece.end());
  }
  if (options.progress)
  {
    options.progress(1.0);
  }
  return encoded.result;
}

} // namespace tfad
