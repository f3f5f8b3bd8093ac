#include "tfadBlockCoder.h"

#include "tfadCodecError.h"
#include "tfadCrc32c.h"

#include <cstring>

namespace tfad
{
namespace
{
std::vector<coefficients::ScanEntry>
MakeCodingScan(std::size_t part)
{
  constexpr std::uint16_t              none = coefficients::kNoNeighbour;
  const std::size_t                    k = Side(LevelOfPart(part)) / 2; // subband side; 0 for L1
  std::vector<coefficients::ScanEntry> scan;
  for (std::uint16_t position : wavelet::PartScan(part))
  {
    const std::size_t x = position % kBlockSide, y = (position / kBlockSide) % kBlockSide, z = position / (kBlockSide * kBlockSide);
    if (k == 0)
    {
      scan.push_back({ position, none, none, none, none, none });
      continue;
    }
    // Offsets inside the subband, which starts at 0 or k along each axis.
    const std::size_t lx = x % k, ly = y % k, lz = z % k;
    const auto        at = [](std::size_t xx, std::size_t yy, std::size_t zz) {
      return std::uint16_t(zz * 256 + yy * 16 + xx);
    };
    coefficients::ScanEntry entry{ position, none, none, none, none, none };
    if (ly > 0)
    {
      entry.up = at(x, y - 1, z);
      entry.upLeft = lx > 0 ? at(x - 1, y - 1, z) : none;
      entry.upRight = lx + 1 < k ? at(x + 1, y - 1, z) : none;
    }
    entry.back = lz > 0 ? at(x, y, z - 1) : none;
    if (k >= 2)
    {
      // The same subband one level coarser: origin halves, offsets halve.
      const std::size_t h = k / 2;
      entry.parent = at((x >= k ? h : 0) + lx / 2, (y >= k ? h : 0) + ly / 2, (z >= k ? h : 0) + lz / 2);
    }
    scan.push_back(entry);
  }
  return scan;
}
} // namespace

CodeBook::CodeBook(std::vector<std::vector<std::uint8_t>> lengths, const std::string & file)
  : m_Lengths(std::move(lengths))
{
  if (m_Lengths.size() != kTableCount)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, "tables", "wrong number of tables");
  }
  for (const auto & table : m_Lengths)
  {
    if (table.size() != coefficients::kSymbolCount || !huffman::ValidLengths(table))
    {
      throw CodecError(CodecErrorCode::Corrupt, file, "tables", "a Huffman table is not a valid prefix code");
    }
  }
  for (std::size_t t = 0; t < kTableCount; ++t)
  {
    for (unsigned copies = (t == 0 ? coefficients::kContexts : 1); copies > 0; --copies)
    {
      m_Encoders.emplace_back(m_Lengths[t]);
      m_Decoders.emplace_back(m_Lengths[t]);
    }
  }
}

const huffman::Encoder *
CodeBook::Encoders(std::size_t part) const
{
  return m_Encoders.data() + part * coefficients::kContexts;
}

const huffman::Decoder *
CodeBook::Decoders(std::size_t part) const
{
  return m_Decoders.data() + part * coefficients::kContexts;
}

std::vector<std::uint8_t>
CodeBook::Serialize() const
{
  std::vector<std::uint8_t> bytes;
  for (const auto & table : m_Lengths)
  {
    bytes.insert(bytes.end(), table.begin(), table.end());
  }
  return bytes;
}

CodeBook
CodeBook::Parse(const std::uint8_t * bytes, std::size_t size, const std::string & file)
{
  if (size != kTableCount * coefficients::kSymbolCount)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, "tables", "section length does not match the table count");
  }
  std::vector<std::vector<std::uint8_t>> lengths(kTableCount);
  for (std::size_t t = 0; t < kTableCount; ++t)
  {
    lengths[t].assign(bytes + t * coefficients::kSymbolCount, bytes + (t + 1) * coefficients::kSymbolCount);
  }
  return CodeBook(std::move(lengths), file);
}

const std::vector<coefficients::ScanEntry> &
PartCodingScan(std::size_t part)
{
  static const std::array<std::vector<coefficients::ScanEntry>, kReadLevelCount> scans{
    MakeCodingScan(0), MakeCodingScan(1), MakeCodingScan(2), MakeCodingScan(3), MakeCodingScan(4)
  };
  return scans.at(part);
}

bool
PartIsZero(const BlockCoefficients & block, std::size_t part)
{
  for (std::uint16_t position : wavelet::PartScan(part))
  {
    if (block[position] != 0)
    {
      return false;
    }
  }
  return true;
}

void
Quantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps)
{
  for (std::size_t part = 1; part < kReadLevelCount; ++part)
  {
    const std::int32_t step = steps[part];
    if (step == 1)
    {
      continue;
    }
    for (std::uint16_t position : wavelet::PartScan(part))
    {
      block[position] /= step; // truncation towards zero: a dead zone around 0
    }
  }
}

void
Dequantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps, std::size_t lastPart)
{
  for (std::size_t part = 1; part <= lastPart; ++part)
  {
    const std::int32_t step = steps[part];
    if (step == 1)
    {
      continue;
    }
    const std::int32_t middle = (step - 1) / 2;
    for (std::uint16_t position : wavelet::PartScan(part))
    {
      const std::int32_t q = block[position];
      block[position] = q > 0 ? q * step + middle : q < 0 ? q * step - middle : 0;
    }
  }
}

void
CountPart(const BlockCoefficients & block, std::size_t part, coefficients::ContextHistograms & histograms)
{
  const auto & scan = PartCodingScan(part);
  coefficients::CountSymbols(block.data(), scan.data(), scan.size(), histograms);
}

void
EncodePart(const BlockCoefficients & block, std::size_t part, const CodeBook & book, std::vector<std::uint8_t> & out)
{
  const std::size_t start = out.size();
  BitWriter         writer(out);
  const auto &      scan = PartCodingScan(part);
  coefficients::Encode(block.data(), scan.data(), scan.size(), book.Encoders(part), writer);
  writer.Flush();
  const std::uint32_t crc = Crc32c(out.data() + start, out.size() - start);
  const auto *        crcBytes = reinterpret_cast<const std::uint8_t *>(&crc); // little endian
  out.insert(out.end(), crcBytes, crcBytes + 4);
}

PartProblem
DecodePart(const std::uint8_t * bytes, std::size_t length, std::size_t part, const CodeBook & book,
           BlockCoefficients & block)
{
  if (length < 5)
  {
    return { CodecErrorCode::Corrupt, "too short" };
  }
  std::uint32_t stored;
  std::memcpy(&stored, bytes + length - 4, 4);
  if (Crc32c(bytes, length - 4) != stored)
  {
    return { CodecErrorCode::Checksum, "checksum mismatch" };
  }
  const auto & scan = PartCodingScan(part);
  BitReader    reader(bytes, length - 4);
  if (!coefficients::Decode(reader, book.Decoders(part), scan.data(), scan.size(), block.data()) || reader.Overrun())
  {
    return { CodecErrorCode::Corrupt, "invalid Huffman data" };
  }
  return {};
}

} // namespace tfad
