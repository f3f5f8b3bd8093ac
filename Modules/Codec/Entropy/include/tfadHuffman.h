#ifndef tfadHuffman_h
#define tfadHuffman_h

#include "tfadBitStream.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tfad
{
/** \brief Canonical, length-limited Huffman codes and their table-driven decoder.
 *
 * A code is given by one length per symbol (0 = symbol absent); codes are assigned
 * canonically (shorter first, then by symbol), so the lengths are all a file stores.
 */
namespace huffman
{
constexpr unsigned kMaxLength = 12;

/** Optimal lengths under the kMaxLength limit (JPEG Annex K.3 adjustment); a lone symbol gets length 1. */
std::vector<std::uint8_t> BuildLengths(const std::vector<std::uint64_t> & frequencies);

/** True if the lengths are <= kMaxLength and satisfy Kraft's inequality (a prefix code exists). */
bool ValidLengths(const std::vector<std::uint8_t> & lengths);

/** Bits needed to code a histogram with these lengths; UINT64_MAX if a used symbol has no code. */
std::uint64_t CodedBits(const std::vector<std::uint8_t> & lengths, const std::uint32_t * histogram);

class Encoder
{
public:
  Encoder() = default;
  explicit Encoder(const std::vector<std::uint8_t> & lengths);
  void Write(BitWriter & out, unsigned symbol) const { out.Write(m_Codes[symbol], m_Lengths[symbol]); }
  bool Has(unsigned symbol) const { return symbol < m_Lengths.size() && m_Lengths[symbol] > 0; }

private:
  std::vector<std::uint32_t> m_Codes;
  std::vector<std::uint8_t>  m_Lengths;
};

/** \brief Table-driven decoding: one lookup on the next kPrimaryBits bits decodes every code of
 *  up to that length (nearly all symbols); longer codes take a short canonical search. The
 *  small primary table keeps the tables of all contexts in the first-level cache. */
class Decoder
{
public:
  static constexpr unsigned kPrimaryBits = 10;

  Decoder() = default;
  /** The lengths must be ValidLengths. Unused bit patterns decode as invalid. */
  explicit Decoder(const std::vector<std::uint8_t> & lengths);

  /** The next symbol, or -1 for a bit pattern that is no code (corrupt data). Needs kMaxLength bits. */
  int Read(BitReader & in) const
  {
    const std::uint16_t entry = m_Table[in.Peek(kPrimaryBits)];
    if (entry != 0)
    {
      in.Skip(entry >> 8);
      return entry & 0xFF;
    }
    return ReadLong(in);
  }

private:
  int ReadLong(BitReader & in) const;

  std::array<std::uint16_t, 1u << kPrimaryBits> m_Table{}; ///< symbol | length << 8; 0 = longer or invalid
  std::array<std::uint32_t, kMaxLength + 1>     m_FirstCode{};
  std::array<std::uint32_t, kMaxLength + 1>     m_CodeCount{};
  std::array<std::uint32_t, kMaxLength + 1>     m_FirstIndex{};
  std::vector<std::uint8_t>                     m_Symbols; ///< by length, then by symbol
};

} // namespace huffman
} // namespace tfad

#endif
