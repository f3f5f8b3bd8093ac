#ifndef tfadCoefficientCoder_h
#define tfadCoefficientCoder_h

#include "tfadHuffman.h"

#include <array>
#include <cstdint>
#include <cstdlib>

namespace tfad
{
/** \brief The symbol alphabet for wavelet coefficients and the context-adaptive coding of one block part.
 *
 * Symbols: the values -15..15 directly (31 symbols); for larger magnitudes a category c
 * (magnitude in [2^(c-1), 2^c), c = 5..24) followed by a sign bit and the c-1 low bits;
 * runs of 2, 4 and 7 zeros (the paper's extra symbols); and an end-of-part symbol after
 * which every coefficient of the part is zero. Any coefficient of an int16 block
 * (|c| < 2^23 for four 3D 5/3 levels) is representable, so coding is lossless.
 *
 * Each symbol is coded with one of kContexts Huffman tables, chosen by the magnitude of
 * already coded neighbours: above, behind, above-left and above-right in the same subband,
 * and the parent in the coarser level. Smooth regions and edges get codes of their own.
 * The left neighbour is left out on purpose: it would chain every symbol's table lookup to
 * the value decoded just before it, which halves decoding speed for almost no gain.
 */
namespace coefficients
{
constexpr int      kDirectMagnitude = 15;
constexpr unsigned kFirstCategory = 5;
constexpr unsigned kLastCategory = 24;
constexpr unsigned kCategorySymbol = 2 * kDirectMagnitude + 1; // symbol of category kFirstCategory
constexpr unsigned kZeroRun2 = kCategorySymbol + (kLastCategory - kFirstCategory + 1);
constexpr unsigned kZeroRun4 = kZeroRun2 + 1;
constexpr unsigned kZeroRun7 = kZeroRun2 + 2;
constexpr unsigned kEndOfPart = kZeroRun2 + 3;
constexpr unsigned kSymbolCount = kEndOfPart + 1;
constexpr std::int32_t kLimit = std::int32_t(1) << kLastCategory; ///< magnitudes must stay below
constexpr unsigned     kContexts = 12;

using Histogram = std::array<std::uint32_t, kSymbolCount>;
using ContextHistograms = std::array<Histogram, kContexts>;

/** A coefficient's place in the block array and those of its context neighbours. */
struct ScanEntry
{
  std::uint16_t position;
  std::uint16_t up;
  std::uint16_t back;
  std::uint16_t upLeft;
  std::uint16_t upRight;
  std::uint16_t parent;
};
/** Neighbour position for "none": the block array has one extra slot there, always zero. */
constexpr std::uint16_t kNoNeighbour = 4096;

/** The context of a coefficient: the bit length of 2|up| + 2|back| + |up-left| + |up-right| + |parent|, capped. */
inline unsigned
Context(const std::int32_t * block, const ScanEntry & entry)
{
  const auto sum = static_cast<std::uint32_t>(2 * (std::abs(block[entry.up]) + std::abs(block[entry.back])) +
                                              std::abs(block[entry.upLeft]) + std::abs(block[entry.upRight]) +
                                              std::abs(block[entry.parent]));
  const unsigned length = sum ? 32u - static_cast<unsigned>(__builtin_clz(sum)) : 0u;
  return length < kContexts ? length : kContexts - 1;
}

/** Adds the symbols that code the part's coefficients (block[scan[i].position]) to the histograms. */
void CountSymbols(const std::int32_t * block, const ScanEntry * scan, std::size_t count, ContextHistograms & histograms);

/** Codes the part; every symbol must have a code in its context's table (codes[context]). */
void Encode(const std::int32_t * block, const ScanEntry * scan, std::size_t count, const huffman::Encoder * codes,
            BitWriter & out);

/** \brief Decodes the part into block[scan[i].position]; the block must be zero there beforehand.
 *  Returns false on a bit pattern that is no code or a run past the end of the part. */
bool Decode(BitReader & in, const huffman::Decoder * codes, const ScanEntry * scan, std::size_t count,
            std::int32_t * block);

} // namespace coefficients
} // namespace tfad

#endif
