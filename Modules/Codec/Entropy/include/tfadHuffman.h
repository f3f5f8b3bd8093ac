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

/** One lookup on the next kMaxLength bits gives symbol and length. */
class Decoder
{
public:
  Decoder() = default;
  /** The lengths must be ValidLengths. Unused bit patterns decode as invalid. */
  explicit Decoder(const std::vector<std::uint8_t> & lengths);

  /** The next symbol, or -1 for a bit pattern that is no code (corrupt data). */
  int Read(BitReader & in) const
  {
    const Entry entry = m_Table[in.Peek(kMaxLength)];
    if (entry.length == 0)
    {
      return -1;
    }
    in.Skip(entry.length);
    return entry.symbol;
  }

private:
  struct Entry
  {
    std::uint8_t symbol = 0;
    std::uint8_t length = 0;
  };
  std::array<Entry, 1u << kMaxLength> m_Table{};
};

} // namespace huffman
} // namespace tfad

#endif
