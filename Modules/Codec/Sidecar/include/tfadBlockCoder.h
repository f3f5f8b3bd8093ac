#ifndef tfadBlockCoder_h
#define tfadBlockCoder_h

#include "tfadCoefficientCoder.h"
#include "tfadLifting53.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tfad
{
/** \brief The Huffman tables of a file: one for the L1 part, `classes` for each detail part.
 *
 * A detail part names the class of table it was coded with in its first byte; the encoder
 * gives each part the class that codes it in the fewest bits.
 */
class CodeBook
{
public:
  CodeBook() = default;
  /** lengths[Index(part, class)]; throws CodecError ("tables") unless every table is a valid code. */
  CodeBook(unsigned classes, std::vector<std::vector<std::uint8_t>> lengths, const std::string & file = "");

  static std::size_t TableCount(unsigned classes) { return 1 + (wavelet::kPartCount - 1) * classes; }
  std::size_t        Index(std::size_t part, unsigned cls) const { return part == 0 ? 0 : 1 + (part - 1) * m_Classes + cls; }
  unsigned           Classes() const { return m_Classes; }

  const huffman::Encoder & Encoder(std::size_t part, unsigned cls) const { return m_Encoders[Index(part, cls)]; }
  const huffman::Decoder & Decoder(std::size_t part, unsigned cls) const { return m_Decoders[Index(part, cls)]; }
  const std::vector<std::uint8_t> & Lengths(std::size_t table) const { return m_Lengths[table]; }

  /** Table section bytes: the code lengths of every table, one byte per symbol (no CRC). */
  std::vector<std::uint8_t> Serialize() const;
  static CodeBook           Parse(const std::uint8_t * bytes, std::size_t size, unsigned classes, const std::string & file);

private:
  unsigned                               m_Classes = 0;
  std::vector<std::vector<std::uint8_t>> m_Lengths;
  std::vector<huffman::Encoder>          m_Encoders;
  std::vector<huffman::Decoder>          m_Decoders;
};

/** The coefficients of one part in coding order; true if any is non-zero. */
bool GatherPart(const std::int32_t * block, std::size_t part, std::int32_t * values);

/** Level-dependent uniform quantisation of the detail parts (steps[part], 1 = exact). */
void Quantize(std::int32_t * block, const std::array<std::uint16_t, 5> & steps);
/** Midpoint reconstruction of quantised detail parts up to `lastPart`. */
void Dequantize(std::int32_t * block, const std::array<std::uint16_t, 5> & steps, std::size_t lastPart);

/** Appends one non-empty part as stored: [class byte, detail parts only][Huffman bits][CRC-32C]. */
void EncodePart(const std::int32_t * values, std::size_t part, unsigned cls, const CodeBook & book,
                std::vector<std::uint8_t> & out);

/** \brief Decodes one stored part into `block` (zero there beforehand); checks its CRC first.
 *  Returns an empty string on success, else what is wrong with the part. */
std::string DecodePart(const std::uint8_t * bytes, std::size_t length, std::size_t part, const CodeBook & book,
                       std::int32_t * block);

} // namespace tfad

#endif
