#ifndef tfadCoefficientCoder_h
#define tfadCoefficientCoder_h

#include "tfadHuffman.h"

#include <array>
#include <cstdint>

namespace tfad
{
/** \brief The symbol alphabet for wavelet coefficients and the coding of one block part.
 *
 * Symbols: the values -15..15 directly (31 symbols); for larger magnitudes a category c
 * (magnitude in [2^(c-1), 2^c), c = 5..24) followed by a sign bit and the c-1 low bits;
 * runs of 2, 4 and 7 zeros (the paper's extra symbols); and an end-of-part symbol after
 * which every coefficient of the part is zero. Any coefficient of an int16 block
 * (|c| < 2^23 for four 3D 5/3 levels) is representable, so coding is lossless.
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

using Histogram = std::array<std::uint32_t, kSymbolCount>;

/** Adds the symbols that code `count` coefficients to a histogram; returns the raw (extra) bits. */
std::uint64_t CountSymbols(const std::int32_t * values, std::size_t count, Histogram & histogram);

/** Codes `count` coefficients (in scan order); every symbol they need must have a code. */
void Encode(const std::int32_t * values, std::size_t count, const huffman::Encoder & code, BitWriter & out);

/** \brief Decodes `count` coefficients into block[scan[i]]; the block must be zero there beforehand.
 *  Returns false on a bit pattern that is no code or a run past the end of the part. */
bool Decode(BitReader & in, const huffman::Decoder & code, const std::uint16_t * scan, std::size_t count,
            std::int32_t * block);

} // namespace coefficients
} // namespace tfad

#endif
