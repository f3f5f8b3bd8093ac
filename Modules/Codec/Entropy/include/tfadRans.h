#ifndef tfadRans_h
#define tfadRans_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tfad
{
/** \brief Range asymmetric numeral systems (rANS) with static frequency tables.
 *
 * One 32-bit state renormalised in 16-bit words; probabilities in units of 1 / kScale.
 * Unlike Huffman codes a symbol costs a fraction of a bit, which matters for the skewed
 * distributions of wavelet details and refinement bits (p(0) > 0.9 codes at 1 bit with
 * Huffman, at 0.15 bit here). The encoder runs backwards, so it buffers a part's symbols
 * and codes them at Finish(); the decoder reads forwards.
 */
namespace rans
{
constexpr unsigned      kScaleBits = 11;
constexpr std::uint32_t kScale = 1u << kScaleBits;
constexpr std::uint32_t kLow = 1u << 16; ///< the state stays in [kLow, kLow << 16)
constexpr unsigned      kMaxRawBits = 12; ///< raw bits per call of PutBits / Bits

/** \brief A distribution over a small alphabet, frequencies summing to kScale (or all zero: unused). */
class FrequencyTable
{
public:
  static constexpr std::size_t kMaxSymbols = 64;

  FrequencyTable() = default;
  /** The given frequencies; they must be IsValid. An all-zero (unused) table decodes any
   *  slot as symbol `fallback`, so corrupt data stays harmless. */
  explicit FrequencyTable(const std::vector<std::uint16_t> & frequencies, unsigned fallback = 0);

  /** Frequencies proportional to the counts, every counted symbol at least 1, summing to kScale. */
  static std::vector<std::uint16_t> Normalize(const std::vector<std::uint64_t> & counts);
  /** True for at most kMaxSymbols frequencies that sum to kScale or are all zero. */
  static bool IsValid(const std::vector<std::uint16_t> & frequencies);

  std::uint16_t Frequency(unsigned symbol) const { return m_Frequency[symbol]; }
  std::uint16_t Start(unsigned symbol) const { return m_Start[symbol]; }
  unsigned      SymbolAt(std::uint32_t slot) const { return m_Symbol[slot]; }

private:
  std::array<std::uint16_t, kMaxSymbols> m_Frequency{};
  std::array<std::uint16_t, kMaxSymbols> m_Start{};
  std::array<std::uint8_t, kScale>       m_Symbol{};
};

/** \brief A FrequencyTable as a decoding step needs it, slot by slot in one u32: the slot's symbol,
 *  the symbol's frequency and the slot's distance from the symbol's start.
 *
 * For decoders that gather in vector lanes (tfadRefinementLanes.h): one gather a step instead of
 * two dependent ones (the symbol, then its frequency and start). Four times the bytes of a
 * FrequencyTable's symbols, so a scalar decoder, whose two loads hit the L1 cache, keeps to
 * FrequencyTable (from slot entries the values segments decode 30% slower).
 */
class SlotTable
{
public:
  static constexpr unsigned      kSymbolShift = 26; ///< the symbol: the top 6 bits
  static constexpr unsigned      kOffsetShift = 12; ///< the distance: kScaleBits above the frequency
  static constexpr std::uint32_t kFrequencyMask = 0xFFF, kOffsetMask = kScale - 1;

  SlotTable() = default;
  explicit SlotTable(const FrequencyTable & table);

  std::uint32_t Entry(std::uint32_t slot) const { return m_Entry[slot]; }
  /** Byte offset of the entries, for decoders that gather them. */
  static constexpr std::size_t EntriesOffset() { return offsetof(SlotTable, m_Entry); }

private:
  static_assert(FrequencyTable::kMaxSymbols <= (1u << (32 - kSymbolShift)) && kScale <= kFrequencyMask &&
                  kOffsetShift + kScaleBits <= kSymbolShift,
                "a slot entry holds symbol, frequency and distance");
  std::array<std::uint32_t, kScale> m_Entry{};
};

/** ceil(2^63 / d): for every 32-bit x and d <= 2^31, x / d = (2x * ReciprocalOf(d)) >> 64, since
 *  the error, below x / 2^63 <= 2^-31, stays under 1 / d (Granlund and Montgomery 1994). */
constexpr std::uint64_t
ReciprocalOf(std::uint32_t d)
{
  return ((std::uint64_t(1) << 63) + d - 1) / d;
}
/** x / d, given ReciprocalOf(d): the high word of one multiplication, no shift after it (the
 *  encoder's chain of steps runs through it). */
inline std::uint32_t
DivideByReciprocal(std::uint32_t x, std::uint64_t reciprocal)
{
  __extension__ typedef unsigned __int128 Product;
  return static_cast<std::uint32_t>((Product(2 * std::uint64_t(x)) * reciprocal) >> 64);
}

/** ReciprocalOf every frequency 0..kScale (0 is never coded). One table for all: the
 *  frequency tables stay as compact as the decoder needs them. */
struct Reciprocals
{
  constexpr Reciprocals()
  {
    for (std::uint32_t d = 1; d <= kScale; ++d)
    {
      of[d] = ReciprocalOf(d);
    }
  }
  std::uint64_t of[kScale + 1] = {};
};
inline constexpr Reciprocals kReciprocals;

/** \brief rANS coding of a stream's symbols given last first, straight into the state: for a
 *  caller that can walk its symbols backwards (rANS codes backwards), with no buffer. A small
 *  value that a loop keeps in registers; Encoder::StartBackward gives it, EndBackward takes it back. */
class BackwardCoder
{
public:
  /** A symbol of the table; it must have a non-zero frequency. */
  void Put(const FrequencyTable & table, unsigned symbol) { Code(table.Start(symbol), table.Frequency(symbol), kScaleBits); }
  /** `count` (1..kMaxRawBits) raw bits, the low bits of `value`. */
  void PutBits(std::uint32_t value, unsigned count) { Code(value & ((1u << count) - 1), 1, count); }

private:
  friend class Encoder;
  explicit BackwardCoder(std::uint16_t * words)
    : m_Word(words)
  {}
  /** One coding step; a word goes out first when the state would overflow. */
  void Code(std::uint32_t start, std::uint32_t frequency, std::uint32_t scaleBits)
  {
    const std::uint64_t limit = std::uint64_t((kLow >> scaleBits) << 16) * frequency; // 2^32 at probability 1
    const bool          flush = m_State >= limit; // as random as the data: no branch
    *m_Word = static_cast<std::uint16_t>(m_State);
    m_Word += flush;
    const std::uint32_t state = flush ? m_State >> 16 : m_State;
    // (q << scaleBits) + (state - q * frequency) + start, with one step fewer after the division.
    const std::uint32_t quotient = DivideByReciprocal(state, kReciprocals.of[frequency]);
    m_State = (state + start) + quotient * ((1u << scaleBits) - frequency);
  }

  std::uint16_t * m_Word; ///< where the next word goes out
  std::uint32_t   m_State = kLow;
};

/** \brief Codes streams: Put and PutBits take a stream's symbols in coding order and buffer them,
 *  Finish codes them backwards; or StartBackward gives a BackwardCoder for symbols given last
 *  first, EndBackward takes it back, and Finish ends that stream. */
class Encoder
{
public:
  /** A symbol of the table; it must have a non-zero frequency. */
  void Put(const FrequencyTable & table, unsigned symbol)
  {
    Append(table.Start(symbol), table.Frequency(symbol), kScaleBits);
  }
  /** `count` (1..kMaxRawBits) raw bits, the low bits of `value`. */
  void PutBits(std::uint32_t value, unsigned count)
  {
    Append(std::uint16_t(value & ((1u << count) - 1)), 1, count);
  }

  /** A stream of at most `symbols` symbols, given last first; nothing may be put before it. */
  BackwardCoder StartBackward(std::size_t symbols);
  void          EndBackward(const BackwardCoder & coder) { m_Backward = coder; }

  /** Codes everything put so far and appends the stream to `out`; the encoder is then empty
   *  and keeps its buffers for the next stream. */
  void Finish(std::vector<std::uint8_t> & out);

private:
  struct Pending
  {
    std::uint16_t start;
    std::uint16_t frequency;
    std::uint32_t scaleBits;
  };
  // Field by field into place: a Pending built aside and copied whole stalls on store forwarding.
  void Append(std::uint16_t start, std::uint16_t frequency, std::uint32_t scaleBits)
  {
    if (m_Count == m_Pending.size())
    {
      m_Pending.resize(2 * m_Count + 256);
    }
    Pending & pending = m_Pending[m_Count++];
    pending.start = start;
    pending.frequency = frequency;
    pending.scaleBits = scaleBits;
  }

  std::vector<Pending>       m_Pending; // the first m_Count are put
  std::size_t                m_Count = 0;
  std::vector<std::uint16_t> m_Words;   // the words pushed out, last word first
  BackwardCoder              m_Backward{ nullptr }; // the stream's state once coded
};

/** \brief Decodes a stream of Encoder. Reading past its end yields zero words and marks it overrun. */
class Decoder
{
public:
  Decoder(const std::uint8_t * bytes, std::size_t size)
    : m_Next(bytes)
    , m_End(bytes + (size & ~std::size_t(1)))
  {
    m_State = Word();
    m_State = (m_State << 16) | Word();
    m_Overrun = m_Overrun || (size & 1) != 0;
  }

  unsigned Symbol(const FrequencyTable & table)
  {
    const std::uint32_t slot = m_State & (kScale - 1);
    const unsigned      symbol = table.SymbolAt(slot);
    m_State = table.Frequency(symbol) * (m_State >> kScaleBits) + slot - table.Start(symbol);
    Renormalize();
    return symbol;
  }

  std::uint32_t Bits(unsigned count)
  {
    const std::uint32_t value = m_State & ((1u << count) - 1);
    m_State >>= count;
    Renormalize();
    return value;
  }

  /** True when the stream was consumed exactly and the state came back to its start. */
  bool Finished() const { return !m_Overrun && m_Next == m_End && m_State == kLow; }

private:
  std::uint32_t Word()
  {
    if (m_Next == m_End)
    {
      m_Overrun = true;
      return 0;
    }
    const std::uint32_t word = std::uint32_t(m_Next[0]) | (std::uint32_t(m_Next[1]) << 8);
    m_Next += 2;
    return word;
  }
  // One word always suffices for a valid stream: a step leaves the state >= kLow >> kMaxRawBits.
  void Renormalize()
  {
    if (m_State < kLow)
    {
      m_State = (m_State << 16) | Word();
    }
  }

  const std::uint8_t * m_Next;
  const std::uint8_t * m_End;
  std::uint32_t        m_State = 0;
  bool                 m_Overrun = false;
};

} // namespace rans
} // namespace tfad

#endif
