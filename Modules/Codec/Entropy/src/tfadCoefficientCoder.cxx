#include "tfadCoefficientCoder.h"

#include "tfadInt32x4.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace tfad::coefficients
{
namespace
{
unsigned
BitLength(std::uint32_t magnitude)
{
  return 32u - static_cast<unsigned>(__builtin_clz(magnitude));
}

/** The contexts of W coefficients from `row` on: of a row of a row scan for W = 4 or 8, with
 *  every neighbour row loaded whole (the edge lanes masked), of one coefficient for W = 1. */
template <std::size_t W>
inline void
ContextsAt(const std::int32_t * block, const ScanEntry * row, std::uint8_t * contexts)
{
  if constexpr (W == 1)
  {
    contexts[0] = static_cast<std::uint8_t>(Context(block, row[0]));
  }
  else
  {
    // A missing row reads zeros; the up row is read from one before to one after the row.
    static constexpr std::int32_t kZeros[W + 2] = {};
    const ScanEntry &    first = row[0];
    const std::int32_t * up = first.up == kNoNeighbour ? kZeros + 1 : block + first.up;
    const std::int32_t * back = first.back == kNoNeighbour ? kZeros : block + first.back;
    const std::int32_t * parent = first.parent == kNoNeighbour ? kZeros : block + first.parent;
    using Lanes = simd::Int32x4;
    constexpr std::size_t kVectors = W / 4;
    for (std::size_t v = 0; v < kVectors; ++v)
    {
      const std::size_t x = 4 * v;
      Lanes upLeft = simd::Abs(simd::Load(up + x - 1)), upRight = simd::Abs(simd::Load(up + x + 1));
      if (v == 0)
      {
        upLeft = simd::ClearLane<0>(upLeft); // the row's first coefficient has no up-left neighbour
      }
      if (v + 1 == kVectors)
      {
        upRight = simd::ClearLane<3>(upRight); // nor its last an up-right one
      }
      const Lanes parents = simd::Abs(simd::LoadPairsTwice(parent + x / 2));
      const Lanes sum = ((simd::Abs(simd::Load(up + x)) + simd::Abs(simd::Load(back + x))) << 1) + upLeft + upRight + parents;
      const Lanes length = simd::CappedBitLength(sum, kMagnitudeContexts - 1);
      for (std::size_t lane = 0; lane < 4; ++lane)
      {
        contexts[x + lane] = static_cast<std::uint8_t>(first.contextBase + length[lane]);
      }
    }
  }
}

/** Calls f(std::integral_constant<std::size_t, W>) with the row length W of a layer: 4, 8 or 1
 *  (contexts one coefficient at a time). */
template <typename F>
decltype(auto)
WithRowLength(std::size_t rowLength, F && f)
{
  switch (rowLength)
  {
    case 4:
      return f(std::integral_constant<std::size_t, 4>());
    case 8:
      return f(std::integral_constant<std::size_t, 8>());
    default:
      return f(std::integral_constant<std::size_t, 1>());
  }
}

/** The context of every coefficient of a part, for a block the encoder holds whole. */
const std::uint8_t *
PartContexts(const std::int32_t * block, const ScanEntry * scan, std::size_t count, std::size_t rowLength)
{
  thread_local std::vector<std::uint8_t> contexts;
  contexts.resize(count);
  WithRowLength(rowLength, [&](auto w) {
    for (std::size_t row = 0; row < count; row += w())
    {
      ContextsAt<w()>(block, scan + row, contexts.data() + row);
    }
  });
  return contexts.data();
}

/** Calls emit(context, symbol, extraBits, extraCount) for the symbol stream of a part. */
template <typename TEmit>
void
Symbolize(const std::int32_t * block, const ScanEntry * scan, std::size_t count, std::size_t rowLength, TEmit && emit)
{
  const std::uint8_t * contexts = PartContexts(block, scan, count, rowLength);
  std::size_t last = count; // one past the last non-zero value
  while (last > 0 && block[scan[last - 1].position] == 0)
  {
    --last;
  }
  std::size_t i = 0;
  while (i < last)
  {
    if (block[scan[i].position] == 0)
    {
      std::size_t run = 1;
      while (block[scan[i + run].position] == 0) // stops at a non-zero value before `last`
      {
        ++run;
      }
      // The run's symbols take the context where each starts, as the decoder will see it.
      while (run > 0)
      {
        const unsigned here = contexts[i];
        const unsigned step = run >= 7 ? 7 : run >= 4 ? 4 : run >= 2 ? 2 : 1;
        emit(here, step == 7 ? kZeroRun7 : step == 4 ? kZeroRun4 : step == 2 ? kZeroRun2 : unsigned(kDirectMagnitude),
             0u, 0u);
        i += step;
        run -= step;
      }
      continue;
    }
    const unsigned     context = contexts[i];
    const std::int32_t v = block[scan[i++].position];
    if (v >= -kDirectMagnitude && v <= kDirectMagnitude)
    {
      emit(context, unsigned(v + kDirectMagnitude), 0u, 0u);
      continue;
    }
    const std::uint32_t magnitude = static_cast<std::uint32_t>(v < 0 ? -std::int64_t(v) : v);
    if (magnitude >= std::uint32_t(kLimit))
    {
      throw std::out_of_range("wavelet coefficient " + std::to_string(v) + " is beyond the coder's range");
    }
    const unsigned      category = BitLength(magnitude);
    const std::uint32_t bits = (std::uint32_t(v < 0) << (category - 1)) | (magnitude & ((1u << (category - 1)) - 1));
    emit(context, kCategorySymbol + category - kFirstCategory, bits, category); // sign, then the bits below the top
  }
  if (last < count)
  {
    emit(contexts[last], kEndOfPart, 0u, 0u);
  }
}
} // namespace

bool
IsRowScan(const ScanEntry * scan, std::size_t count, std::size_t length)
{
  if ((length != 4 && length != 8) || count % length != 0)
  {
    return false;
  }
  // A neighbour of lane x: none for the row, or the first lane's plus the offset.
  const auto follows = [](std::uint16_t neighbour, std::uint16_t firstNeighbour, std::size_t offset) {
    return firstNeighbour == kNoNeighbour ? neighbour == kNoNeighbour
                                          : std::size_t(neighbour) == firstNeighbour + offset;
  };
  for (std::size_t row = 0; row < count; row += length)
  {
    const ScanEntry & first = scan[row];
    if (first.up != kNoNeighbour && (first.up == 0 || first.up + length > kNoNeighbour))
    {
      return false; // RowContexts reads the up row from one before to one after it
    }
    for (std::size_t x = 0; x < length; ++x)
    {
      const ScanEntry & entry = scan[row + x];
      const bool        sameUpRow = follows(entry.up, first.up, x) &&
                             (x == 0 ? entry.upLeft == kNoNeighbour : follows(entry.upLeft, first.up, x - 1)) &&
                             (x + 1 == length ? entry.upRight == kNoNeighbour : follows(entry.upRight, first.up, x + 1));
      if (entry.position != first.position + x || !sameUpRow || !follows(entry.back, first.back, x) ||
          !follows(entry.parent, first.parent, x / 2) || entry.contextBase != first.contextBase)
      {
        return false;
      }
    }
  }
  return true;
}

void
RowContexts(const std::int32_t * block, const ScanEntry & first, std::size_t length, std::uint8_t * contexts)
{
  WithRowLength(length, [&](auto w) { ContextsAt<w()>(block, &first, contexts); });
}

void
CountSymbols(const std::int32_t * block, const ScanEntry * scan, std::size_t count, std::size_t rowLength,
             ContextHistograms & histograms)
{
  Symbolize(block, scan, count, rowLength,
            [&](unsigned context, unsigned symbol, std::uint32_t, unsigned) { ++histograms[context][symbol]; });
}

void
Encode(const std::int32_t * block, const ScanEntry * scan, std::size_t count, std::size_t rowLength,
       const rans::FrequencyTable * tables, rans::Encoder & out)
{
  Symbolize(block, scan, count, rowLength, [&](unsigned context, unsigned symbol, std::uint32_t bits, unsigned extra) {
    out.Put(tables[context], symbol);
    if (extra > rans::kMaxRawBits) // the high bits first, as the decoder reads them
    {
      out.PutBits(bits >> rans::kMaxRawBits, extra - rans::kMaxRawBits);
      out.PutBits(bits, rans::kMaxRawBits);
    }
    else if (extra > 0)
    {
      out.PutBits(bits, extra);
    }
  });
}

namespace
{
/** A copy of the decoder for the loop, written back at the end: stores to the block (int32)
 *  could alias the decoder's state (uint32) and would force it through memory after each. */
struct LocalDecoder
{
  explicit LocalDecoder(rans::Decoder & decoder)
    : target(decoder)
    , copy(decoder)
  {}
  ~LocalDecoder() { target = copy; }
  LocalDecoder(const LocalDecoder &) = delete;
  LocalDecoder & operator=(const LocalDecoder &) = delete;

  rans::Decoder & target;
  rans::Decoder   copy;
};

/** What each symbol does, so decoding needs no branch on the kind of symbol. */
struct SymbolAction
{
  std::int32_t  value;   ///< the value for direct symbols (and 0 for runs)
  std::uint32_t high;    ///< for categories: the leading bit of the magnitude (also the sign bit); else 0
  std::uint8_t  extra;   ///< raw bits that follow
  std::uint8_t  advance; ///< coefficients it covers; 0 marks the end of the part
};

constexpr std::array<SymbolAction, kSymbolCount>
MakeActions()
{
  std::array<SymbolAction, kSymbolCount> actions{};
  for (unsigned s = 0; s < kSymbolCount; ++s)
  {
    if (s < kCategorySymbol)
    {
      actions[s] = { std::int32_t(s) - kDirectMagnitude, 0, 0, 1 };
    }
    else if (s < kZeroRun2)
    {
      const unsigned category = s - kCategorySymbol + kFirstCategory;
      actions[s] = { 0, 1u << (category - 1), std::uint8_t(category), 1 };
    }
    else
    {
      actions[s] = { 0, 0, 0, std::uint8_t(s == kZeroRun2 ? 2 : s == kZeroRun4 ? 4 : s == kZeroRun7 ? 7 : 0) };
    }
  }
  return actions;
}
constexpr std::array<SymbolAction, kSymbolCount> kActions = MakeActions();

/** Where a part's decoding stands after a symbol. */
enum class PartState
{
  Running,
  Ended, ///< every coefficient decoded, or the end-of-part symbol
  Failed ///< a symbol that cannot occur, or a run past the end of the part
};

/** Decodes the symbol at scan index i (< count) of a part into the block. */
inline PartState
DecodeSymbol(rans::Decoder & in, const rans::FrequencyTable * tables, const ScanEntry * scan, std::size_t count,
             std::int32_t * block, std::size_t & i)
{
  const unsigned symbol = in.Symbol(tables[Context(block, scan[i])]);
  if (symbol < kCategorySymbol) // the common case first: the branch predictor runs ahead on it
  {
    block[scan[i++].position] = std::int32_t(symbol) - kDirectMagnitude;
    return i < count ? PartState::Running : PartState::Ended;
  }
  if (symbol >= kSymbolCount)
  {
    return PartState::Failed;
  }
  const SymbolAction & action = kActions[symbol];
  if (action.high != 0)
  {
    std::uint32_t bits =
      action.extra > rans::kMaxRawBits ? in.Bits(action.extra - rans::kMaxRawBits) << rans::kMaxRawBits : 0u;
    bits |= in.Bits(std::min<unsigned>(action.extra, rans::kMaxRawBits));
    const auto magnitude = static_cast<std::int32_t>(action.high | (bits & (action.high - 1)));
    block[scan[i++].position] = (bits & action.high) ? -magnitude : magnitude;
    return i < count ? PartState::Running : PartState::Ended;
  }
  if (action.advance == 0)
  {
    return PartState::Ended; // end of part: the rest is zero
  }
  i += action.advance;
  return i < count ? PartState::Running : i == count ? PartState::Ended : PartState::Failed;
}
} // namespace

bool
Decode(rans::Decoder & decoder, const rans::FrequencyTable * tables, const ScanEntry * scan, std::size_t count,
       std::int32_t * block)
{
  LocalDecoder local(decoder);
  std::size_t  i = 0;
  PartState    state = count > 0 ? PartState::Running : PartState::Ended;
  while (state == PartState::Running)
  {
    state = DecodeSymbol(local.copy, tables, scan, count, block, i);
  }
  return state == PartState::Ended;
}

void
DecodeTwo(rans::Decoder & firstIn, std::int32_t * first, rans::Decoder & secondIn, std::int32_t * second,
          const rans::FrequencyTable * tables, const ScanEntry * scan, std::size_t count, bool & firstOk,
          bool & secondOk)
{
  LocalDecoder a(firstIn), b(secondIn);
  std::size_t  i = 0, j = 0;
  PartState    stateA = count > 0 ? PartState::Running : PartState::Ended, stateB = stateA;
  while (stateA == PartState::Running && stateB == PartState::Running)
  {
    stateA = DecodeSymbol(a.copy, tables, scan, count, first, i);
    stateB = DecodeSymbol(b.copy, tables, scan, count, second, j);
  }
  while (stateA == PartState::Running)
  {
    stateA = DecodeSymbol(a.copy, tables, scan, count, first, i);
  }
  while (stateB == PartState::Running)
  {
    stateB = DecodeSymbol(b.copy, tables, scan, count, second, j);
  }
  firstOk = stateA == PartState::Ended;
  secondOk = stateB == PartState::Ended;
}

bool
RefinementIsEmpty(const std::int32_t * before, const std::int32_t * after, const Refinement & layer)
{
  const unsigned bits = layer.from - layer.to;
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    const std::uint16_t position = layer.scan[i].position;
    if (after[position] != before[position] * (std::int32_t(1) << bits))
    {
      return false;
    }
  }
  return true;
}

bool
Rescale(std::int32_t * block, const Refinement & layer)
{
  const unsigned bits = layer.from - layer.to;
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    if (std::abs(block[layer.scan[i].position]) >= (kLimit >> bits))
    {
      return false;
    }
  }
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    block[layer.scan[i].position] *= std::int32_t(1) << bits;
  }
  return true;
}

void
CountRefinement(const std::int32_t * refined, const Refinement & layer, ContextHistograms & histograms)
{
  const std::uint32_t low = (1u << (layer.from - layer.to)) - 1;
  WithRowLength(layer.rowLength, [&](auto w) {
    for (std::size_t row = 0; row < layer.count; row += w())
    {
      std::uint8_t contexts[w()];
      ContextsAt<w()>(refined, layer.scan + row, contexts);
      const std::int32_t * fines = refined + layer.scan[row].position; // a row lies side by side
      for (std::size_t x = 0; x < w(); ++x)
      {
        // Without a branch on whether the coefficient was zero (as random as the data): its
        // context is computed either way, and only a zero one adds its new value.
        const std::int32_t fine = fines[x];
        const bool         wasZero = static_cast<std::uint32_t>(std::abs(fine)) <= low;
        histograms[contexts[x]][wasZero ? unsigned(fine + kDirectMagnitude) : 0u] += wasZero;
      }
    }
  });
}

namespace
{
template <std::size_t... K>
std::array<rans::BackwardCoder, sizeof...(K)>
StartBackward(const LayerCoding * layers, std::size_t count, std::index_sequence<K...>)
{
  return { layers[K].out->StartBackward(count)... };
}

/** A context reads only neighbours before the coefficient in the scan, which the decoder has
 *  refined when it gets there: so with the block after the layer, the layer is coded last
 *  coefficient first, straight into the rANS state, and N layers in one loop. */
template <std::size_t N, std::size_t W>
void
EncodeBackward(const LayerCoding * layers)
{
  const ScanEntry *             scan = layers[0].layer.scan;
  const std::size_t             count = layers[0].layer.count;
  auto                          coders = StartBackward(layers, count, std::make_index_sequence<N>());
  std::array<unsigned, N>       bits;
  std::array<std::uint32_t, N>  low;
  for (std::size_t k = 0; k < N; ++k)
  {
    bits[k] = layers[k].layer.from - layers[k].layer.to;
    low[k] = (1u << bits[k]) - 1;
  }
  for (std::size_t row = count; row > 0;)
  {
    row -= W;
    std::uint8_t contexts[N][W];
    for (std::size_t k = 0; k < N; ++k)
    {
      ContextsAt<W>(layers[k].refined, scan + row, contexts[k]);
    }
    const std::uint16_t start = scan[row].position; // a row lies side by side
    for (std::size_t x = W; x-- > 0;)
    {
      for (std::size_t k = 0; k < N; ++k)
      {
        const std::int32_t  fine = layers[k].refined[start + x];
        const std::uint32_t magnitude = static_cast<std::uint32_t>(std::abs(fine));
        if (magnitude > low[k]) // non-zero before the layer: its new bits go in raw
        {
          coders[k].PutBits(magnitude & low[k], bits[k]);
        }
        else
        {
          coders[k].Put(layers[k].tables[contexts[k][x]], unsigned(fine + kDirectMagnitude));
        }
      }
    }
  }
  for (std::size_t k = 0; k < N; ++k)
  {
    layers[k].out->EndBackward(coders[k]);
  }
}
} // namespace

void
EncodeRefinements(const LayerCoding * layers, std::size_t count)
{
  if (count < 1 || count > kMaxLayersCodedTogether)
  {
    throw std::invalid_argument("1 to 2 refinement layers are coded together");
  }
  WithRowLength(layers[0].layer.rowLength, [&](auto w) {
    if (count == 1)
    {
      EncodeBackward<1, w()>(layers);
    }
    else
    {
      EncodeBackward<2, w()>(layers);
    }
  });
}

namespace
{
/** A coefficient of a refinement layer from its value before the layer (`coarse`): its new
 *  bits, raw, if it was non-zero, else its new value from `table`, its context's. `ok` turns
 *  false on a value that cannot occur. */
inline std::int32_t
Refine(rans::Decoder & in, const rans::FrequencyTable & table, std::int32_t coarse, unsigned bits, bool & ok)
{
  if (coarse != 0)
  {
    const std::uint32_t magnitude = static_cast<std::uint32_t>(std::abs(coarse));
    const auto          refined = static_cast<std::int32_t>((magnitude << bits) + in.Bits(bits));
    ok &= magnitude < std::uint32_t(kLimit >> bits);
    return coarse < 0 ? -refined : refined;
  }
  const std::int32_t limit = (std::int32_t(1) << bits) - 1; // |a new value|
  const std::int32_t fresh = static_cast<std::int32_t>(in.Symbol(table)) - kDirectMagnitude;
  ok &= (fresh >= -limit) & (fresh <= limit);
  return fresh;
}
} // namespace

bool
DecodeRefinement(rans::Decoder & decoder, const rans::FrequencyTable * tables, const Refinement & layer,
                 std::int32_t * block)
{
  LocalDecoder    local(decoder);
  rans::Decoder & in = local.copy;
  const unsigned  bits = layer.from - layer.to;
  bool            ok = true;
  WithRowLength(layer.rowLength, [&](auto w) {
    for (std::size_t row = 0; row < layer.count; row += w())
    {
      std::uint8_t contexts[w()];
      ContextsAt<w()>(block, layer.scan + row, contexts);
      std::int32_t * coefficients = block + layer.scan[row].position; // a row lies side by side
      for (std::size_t x = 0; x < w(); ++x)
      {
        coefficients[x] = Refine(in, tables[contexts[x]], coefficients[x], bits, ok);
      }
    }
  });
  return ok;
}

void
DecodeRefinements(rans::Decoder & firstDecoder, const rans::FrequencyTable * firstTables, const Refinement & first,
                  rans::Decoder & secondDecoder, const rans::FrequencyTable * secondTables, const Refinement & second,
                  std::int32_t * afterFirst, std::int32_t * block, bool & firstOk, bool & secondOk)
{
  LocalDecoder    firstLocal(firstDecoder), secondLocal(secondDecoder);
  rans::Decoder & firstIn = firstLocal.copy;
  rans::Decoder & secondIn = secondLocal.copy;
  const unsigned  firstBits = first.from - first.to, secondBits = second.from - second.to;
  firstOk = secondOk = true;
  WithRowLength(first.rowLength, [&](auto w) {
    for (std::size_t row = 0; row < first.count; row += w())
    {
      std::uint8_t firstContexts[w()], secondContexts[w()];
      ContextsAt<w()>(afterFirst, first.scan + row, firstContexts);
      ContextsAt<w()>(block, first.scan + row, secondContexts);
      const std::uint16_t start = first.scan[row].position; // a row lies side by side
      for (std::size_t x = 0; x < w(); ++x)
      {
        const std::size_t  position = start + x;
        const std::int32_t middle = Refine(firstIn, firstTables[firstContexts[x]], afterFirst[position], firstBits, firstOk);
        afterFirst[position] = middle;
        block[position] = Refine(secondIn, secondTables[secondContexts[x]], middle, secondBits, secondOk);
      }
    }
  });
}

} // namespace tfad::coefficients
