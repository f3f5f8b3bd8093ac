#ifndef tfadBlockCoder_h
#define tfadBlockCoder_h

#include "tfadCodecError.h"
#include "tfadCoefficientCoder.h"
#include "tfadLifting53.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tfad
{
/** Coefficient buffer of one block: 16^3 values plus the always-zero neighbour slot. */
using BlockCoefficients = std::array<std::int32_t, kBlockVoxels + 1>;

/** \brief The Huffman tables of a file: one for the L1 part, one per context for each detail part. */
class CodeBook
{
public:
  static constexpr std::size_t kTableCount = 1 + (kReadLevelCount - 1) * coefficients::kContexts;

  CodeBook() = default;
  /** lengths[Index(part, context)]; throws CodecError ("tables") unless every table is a valid code. */
  explicit CodeBook(std::vector<std::vector<std::uint8_t>> lengths, const std::string & file = "");

  static std::size_t Index(std::size_t part, unsigned context)
  {
    return part == 0 ? 0 : 1 + (part - 1) * coefficients::kContexts + context;
  }
  /** The kContexts tables of a detail part (part 0: its single table, for every context). */
  const huffman::Encoder *          Encoders(std::size_t part) const;
  const huffman::Decoder *          Decoders(std::size_t part) const;

  /** Table section bytes: the code lengths of every table, one byte per symbol (no CRC). */
  std::vector<std::uint8_t> Serialize() const;
  static CodeBook           Parse(const std::uint8_t * bytes, std::size_t size, const std::string & file);

private:
  std::vector<std::vector<std::uint8_t>> m_Lengths;
  std::vector<huffman::Encoder>          m_Encoders; ///< part 0's table repeated kContexts times, then the rest
  std::vector<huffman::Decoder>          m_Decoders;
};

/** The coding order of a part with each coefficient's causal neighbours in its subband. */
const std::vector<coefficients::ScanEntry> & PartCodingScan(std::size_t part);

/** True if every coefficient of the part is zero (the part is then stored as nothing). */
bool PartIsZero(const BlockCoefficients & block, std::size_t part);

/** Level-dependent uniform quantisation of the detail parts (steps[part], 1 = exact). */
void Quantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps);
/** Midpoint reconstruction of quantised detail parts up to `lastPart`. */
void Dequantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps, std::size_t lastPart);

/** Adds the symbols of a part to the histograms of its contexts. */
void CountPart(const BlockCoefficients & block, std::size_t part, coefficients::ContextHistograms & histograms);

/** Appends one non-empty part as stored: [Huffman bits][CRC-32C of them]. */
void EncodePart(const BlockCoefficients & block, std::size_t part, const CodeBook & book, std::vector<std::uint8_t> & out);

/** What is wrong with a stored part: its error code and a few words; no words, nothing. */
struct PartProblem
{
  CodecErrorCode code = CodecErrorCode::Corrupt;
  std::string    text;
};

/** \brief Decodes one stored part into `block` (zero there beforehand); checks its CRC first. */
PartProblem DecodePart(const std::uint8_t * bytes, std::size_t length, std::size_t part, const CodeBook & book,
                       BlockCoefficients & block);

} // namespace tfad

#endif
