#ifndef tfadCoefficientCoder_h
#define tfadCoefficientCoder_h

#include "tfadRans.h"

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
 * Each symbol is coded (rANS) with one of kValueContexts tables, chosen by the magnitude of
 * already coded neighbours: above, behind, above-left and above-right in the same subband,
 * and the parent in the coarser level. Smooth regions and edges get tables of their own.
 *
 * Precision layers: a part may be coded coarse first, each coefficient c as
 * sign(c) * (|c| >> t), then refined to a smaller shift t' by the t - t' bits below: for a
 * coefficient already non-zero those bits alone, raw (they are nearly uniform, and a table
 * lookup per bit group would halve decoding speed), for one still zero its signed new value,
 * in the contexts of its neighbours as for values.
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
constexpr unsigned     kMagnitudeContexts = 12; ///< by the bit length of the neighbourhood
constexpr unsigned     kBandClasses = 3;        ///< subbands with 1, 2 or 3 high-pass axes
constexpr unsigned     kValueContexts = kBandClasses * kMagnitudeContexts;
constexpr unsigned     kContexts = kValueContexts;
constexpr unsigned     kMaxRefinementBits = 4;         ///< per layer: the refined values stay direct symbols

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
  /** kMagnitudeContexts times the subband's class (its high-pass axes - 1): white noise has
   *  a variance per class, which the neighbours of a coarse layer (mostly zero) do not tell. */
  std::uint8_t  contextBase = 0;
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
  return entry.contextBase + (length < kMagnitudeContexts ? length : kMagnitudeContexts - 1);
}

/** \brief Rows of a part's scan that RowContexts serves: `length` (4 or 8) successive entries
 *  starting at a multiple of it lie side by side along x in the block, and so do their
 *  neighbours above, behind and in the parent (each parent twice), or none for the whole row;
 *  the first entry has no up-left neighbour, the last no up-right one, and the block array holds
 *  a coefficient before and after the up row; one context base. */
bool IsRowScan(const ScanEntry * scan, std::size_t count, std::size_t length);

/** The contexts (as Context gives them) of the row of a row scan that starts at `first`: from
 *  contiguous loads, which vectorise, as no neighbour lies in the row itself. */
void RowContexts(const std::int32_t * block, const ScanEntry & first, std::size_t length, std::uint8_t * contexts);

/** Adds the symbols that code the part's coefficients (block[scan[i].position]) to the
 *  histograms; `rowLength` is 4 or 8 for a row scan of that length (IsRowScan), else 1. */
void CountSymbols(const std::int32_t * block, const ScanEntry * scan, std::size_t count, std::size_t rowLength,
                  ContextHistograms & histograms);

/** Codes the part (`rowLength` as for CountSymbols); every symbol must have a non-zero frequency
 *  in its context's table (tables[context]). */
void Encode(const std::int32_t * block, const ScanEntry * scan, std::size_t count, std::size_t rowLength,
            const rans::FrequencyTable * tables, rans::Encoder & out);

/** \brief Decodes the part into block[scan[i].position]; the block must be zero there beforehand.
 *  Returns false on a symbol that cannot occur or a run past the end of the part. */
bool Decode(rans::Decoder & in, const rans::FrequencyTable * tables, const ScanEntry * scan, std::size_t count,
            std::int32_t * block);
/** \brief Decode of one part of two blocks (the same tables and scan) in one loop, their rANS
 *  chains side by side: as Decode of `firstIn` into `first` and of `secondIn` into `second`;
 *  `firstOk` and `secondOk` are set to Decode's results. */
void DecodeTwo(rans::Decoder & firstIn, std::int32_t * first, rans::Decoder & secondIn, std::int32_t * second,
               const rans::FrequencyTable * tables, const ScanEntry * scan, std::size_t count, bool & firstOk,
               bool & secondOk);

/** The coefficient at shift t: sign(c) * (|c| >> t). */
inline std::int32_t
Shifted(std::int32_t c, unsigned t)
{
  // Without a branch on the sign, which is random for noise: negate, shift, negate back.
  const auto sign = std::uint32_t(c >> 31); // 0 or all ones
  return std::int32_t((((std::uint32_t(c) ^ sign) - sign) >> t ^ sign) - sign);
}

/** \brief A refinement layer: the part's coefficients go from shift `from` to shift `to`
 *  (1 <= from - to <= kMaxRefinementBits). */
struct Refinement
{
  const ScanEntry * scan;
  std::size_t       count;
  unsigned          from;
  unsigned          to;
  std::size_t       rowLength = 1; ///< 4 or 8 if the scan is a row scan of that length (IsRowScan)
};

/** True if every refined bit is zero, given the block before the layer and after it: the layer
 *  then only rescales (Rescale) and is stored empty. */
bool RefinementIsEmpty(const std::int32_t * before, const std::int32_t * after, const Refinement & layer);
/** What an empty layer does: every coefficient of the part shifted left by from - to. Returns
 *  false, leaving the block as it is, if a coefficient would leave the coder's range (|c| < kLimit). */
bool Rescale(std::int32_t * block, const Refinement & layer);
/** Adds the layer's symbols to the histograms, given the block after the layer (`refined`: the
 *  part at shift `to`, the other parts as the decoder holds them then). */
void CountRefinement(const std::int32_t * refined, const Refinement & layer, ContextHistograms & histograms);

/** A refinement layer to code: the block after it (as for CountRefinement), its tables, its encoder. */
struct LayerCoding
{
  Refinement                   layer;
  const std::int32_t *         refined;
  const rans::FrequencyTable * tables;
  rans::Encoder *              out;
};
constexpr std::size_t kMaxLayersCodedTogether = 2;
/** Codes 1..kMaxLayersCodedTogether refinement layers of one part, each into its encoder, in one
 *  loop: their rANS steps are chains of their own, which overlap. */
void EncodeRefinements(const LayerCoding * layers, std::size_t count);
/** Decodes the layer, refining `block`; false on a symbol that cannot occur or a coefficient
 *  leaving the coder's range. */
bool DecodeRefinement(rans::Decoder & in, const rans::FrequencyTable * tables, const Refinement & layer,
                      std::int32_t * block);
/** \brief Decodes two successive refinement layers of one part in one loop, their rANS chains
 *  side by side: as DecodeRefinement of `first` into `afterFirst`, then of `second` into `block`,
 *  where both hold the block before `first` on entry (so each layer's contexts see the block as
 *  it was at that layer). `firstOk` and `secondOk` are set to whether each layer held only
 *  values that can occur (DecodeRefinement's result). */
void DecodeRefinements(rans::Decoder & firstIn, const rans::FrequencyTable * firstTables, const Refinement & first,
                       rans::Decoder & secondIn, const rans::FrequencyTable * secondTables, const Refinement & second,
                       std::int32_t * afterFirst, std::int32_t * block, bool & firstOk, bool & secondOk);

} // namespace coefficients
} // namespace tfad

#endif
