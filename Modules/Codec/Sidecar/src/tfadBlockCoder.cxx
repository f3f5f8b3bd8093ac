#include "tfadBlockCoder.h"

#include "tfadCodecError.h"
#include "tfadCrc32c.h"

#include <cstring>

namespace tfad
{
CodeBook::CodeBook(unsigned classes, std::vector<std::vector<std::uint8_t>> lengths, const std::string & file)
  : m_Classes(classes)
  , m_Lengths(std::move(lengths))
{
  if (m_Lengths.size() != TableCount(classes))
  {
    throw CodecError(CodecErrorCode::Corrupt, file, "tables", "wrong number of tables");
  }
  for (const auto & table : m_Lengths)
  {
    if (table.size() != coefficients::kSymbolCount || !huffman::ValidLengths(table))
    {
      throw CodecError(CodecErrorCode::Corrupt, file, "tables", "a Huffman table is not a valid prefix code");
    }
    m_Encoders.emplace_back(table);
    m_Decoders.emplace_back(table);
  }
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
CodeBook::Parse(const std::uint8_t * bytes, std::size_t size, unsigned classes, const std::string & file)
{
  const std::size_t tables = TableCount(classes);
  if (size != tables * coefficients::kSymbolCount)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, "tables", "section length does not match the table count");
  }
  std::vector<std::vector<std::uint8_t>> lengths(tables);
  for (std::size_t t = 0; t < tables; ++t)
  {
    lengths[t].assign(bytes + t * coefficients::kSymbolCount, bytes + (t + 1) * coefficients::kSymbolCount);
  }
  return CodeBook(classes, std::move(lengths), file);
}

bool
GatherPart(const std::int32_t * block, std::size_t part, std::int32_t * values)
{
  const auto & scan = wavelet::PartScan(part);
  bool         any = false;
  for (std::size_t i = 0; i < scan.size(); ++i)
  {
    values[i] = block[scan[i]];
    any |= values[i] != 0;
  }
  return any;
}

void
Quantize(std::int32_t * block, const std::array<std::uint16_t, 5> & steps)
{
  for (std::size_t part = 1; part < wavelet::kPartCount; ++part)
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
Dequantize(std::int32_t * block, const std::array<std::uint16_t, 5> & steps, std::size_t lastPart)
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
EncodePart(const std::int32_t * values, std::size_t part, unsigned cls, const CodeBook & book,
           std::vector<std::uint8_t> & out)
{
  const std::size_t start = out.size();
  if (part > 0)
  {
    out.push_back(static_cast<std::uint8_t>(cls));
  }
  BitWriter writer(out);
  coefficients::Encode(values, wavelet::PartScan(part).size(), book.Encoder(part, cls), writer);
  writer.Flush();
  const std::uint32_t crc = Crc32c(out.data() + start, out.size() - start);
  const auto *        crcBytes = reinterpret_cast<const std::uint8_t *>(&crc); // little endian
  out.insert(out.end(), crcBytes, crcBytes + 4);
}

std::string
DecodePart(const std::uint8_t * bytes, std::size_t length, std::size_t part, const CodeBook & book,
           std::int32_t * block)
{
  const std::size_t header = part > 0 ? 1 : 0;
  if (length < header + 4 + 1)
  {
    return "too short";
  }
  std::uint32_t stored;
  std::memcpy(&stored, bytes + length - 4, 4);
  if (Crc32c(bytes, length - 4) != stored)
  {
    return "checksum mismatch";
  }
  const unsigned cls = part > 0 ? bytes[0] : 0;
  if (cls >= book.Classes())
  {
    return "table class " + std::to_string(cls) + " does not exist";
  }
  const auto & scan = wavelet::PartScan(part);
  BitReader    reader(bytes + header, length - header - 4);
  if (!coefficients::Decode(reader, book.Decoder(part, cls), scan.data(), scan.size(), block) || reader.Overrun())
  {
    return "invalid Huffman data";
  }
  return {};
}

} // namespace tfad
