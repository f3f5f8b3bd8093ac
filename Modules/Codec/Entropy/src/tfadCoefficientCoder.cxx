#include "tfadCoefficientCoder.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace tfad::coefficients
{
namespace
{
unsigned
BitLength(std::uint32_t magnitude)
{
  return 32u - static_cast<unsigned>(__builtin_clz(magnitude));
}

/** Calls emit(context, symbol, extraBits, extraCount) for the symbol stream of a part. */
template <typename TEmit>
void
Symbolize(const std::int32_t * block, const ScanEntry * scan, std::size_t count, TEmit && emit)
{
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
        const unsigned here = Context(block, scan[i]);
        const unsigned step = run >= 7 ? 7 : run >= 4 ? 4 : run >= 2 ? 2 : 1;
        emit(here, step == 7 ? kZeroRun7 : step == 4 ? kZeroRun4 : step == 2 ? kZeroRun2 : unsigned(kDirectMagnitude),
             0u, 0u);
        i += step;
        run -= step;
      }
      continue;
    }
    const unsigned     context = Context(block, scan[i]);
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
    emit(Context(block, scan[last]), kEndOfPart, 0u, 0u);
  }
}
} // namespace

void
CountSymbols(const std::int32_t * block, const ScanEntry * scan, std::size_t count, ContextHistograms & histograms)
{
  Symbolize(block, scan, count,
            [&](unsigned context, unsigned symbol, std::uint32_t, unsigned) { ++histograms[context][symbol]; });
}

void
Encode(const std::int32_t * block, const ScanEntry * scan, std::size_t count, const rans::FrequencyTable * tables,
       rans::Encoder & out)
{
  Symbolize(block, scan, count, [&](unsigned context, unsigned symbol, std::uint32_t bits, unsigned extra) {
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
} // namespace

bool
Decode(rans::Decoder & decoder, const rans::FrequencyTable * tables, const ScanEntry * scan, std::size_t count,
       std::int32_t * block)
{
  LocalDecoder local(decoder);
  rans::Decoder & in = local.copy;
  std::size_t i = 0;
  while (i < count)
  {
    const unsigned symbol = in.Symbol(tables[Context(block, scan[i])]);
    if (symbol < kCategorySymbol) // the common case first: the branch predictor runs ahead on it
    {
      block[scan[i++].position] = std::int32_t(symbol) - kDirectMagnitude;
      continue;
    }
    if (symbol >= kSymbolCount)
    {
      return false;
    }
    const SymbolAction & action = kActions[symbol];
    if (action.high != 0)
    {
      std::uint32_t bits = action.extra > rans::kMaxRawBits
                             ? in.Bits(action.extra - rans::kMaxRawBits) << rans::kMaxRawBits
                             : 0u;
      bits |= in.Bits(std::min<unsigned>(action.extra, rans::kMaxRawBits));
      const auto magnitude = static_cast<std::int32_t>(action.high | (bits & (action.high - 1)));
      block[scan[i++].position] = (bits & action.high) ? -magnitude : magnitude;
      continue;
    }
    if (action.advance == 0)
    {
      return true; // end of part: the rest is zero
    }
    i += action.advance;
  }
  return i == count;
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
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    // Without a branch on whether the coefficient was zero (as random as the data): its
    // context is computed either way, and only a zero one adds its new value.
    const ScanEntry &  entry = layer.scan[i];
    const std::int32_t fine = refined[entry.position];
    const bool         wasZero = static_cast<std::uint32_t>(std::abs(fine)) <= low;
    histograms[Context(refined, entry)][wasZero ? unsigned(fine + kDirectMagnitude) : 0u] += wasZero;
  }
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
template <std::size_t N>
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
  for (std::size_t i = count; i-- > 0;)
  {
    for (std::size_t k = 0; k < N; ++k)
    {
      const std::int32_t  fine = layers[k].refined[scan[i].position];
      const std::uint32_t magnitude = static_cast<std::uint32_t>(std::abs(fine));
      if (magnitude > low[k]) // non-zero before the layer: its new bits go in raw
      {
        coders[k].PutBits(magnitude & low[k], bits[k]);
      }
      else
      {
        coders[k].Put(layers[k].tables[Context(layers[k].refined, scan[i])], unsigned(fine + kDirectMagnitude));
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
  if (count == 1)
  {
    EncodeBackward<1>(layers);
  }
  else if (count == 2)
  {
    EncodeBackward<2>(layers);
  }
  else
  {
    throw std::invalid_argument("1 to 2 refinement layers are coded together");
  }
}

namespace
{
/** A coefficient of a refinement layer from its value before the layer (`coarse`): its new
 *  bits, raw, if it was non-zero, else its new value in the context `block` gives it. `ok`
 *  turns false on a value that cannot occur. */
inline std::int32_t
Refine(rans::Decoder & in, const rans::FrequencyTable * tables, const std::int32_t * block, const ScanEntry & entry,
       std::int32_t coarse, unsigned bits, bool & ok)
{
  if (coarse != 0)
  {
    const std::uint32_t magnitude = static_cast<std::uint32_t>(std::abs(coarse));
    const auto          refined = static_cast<std::int32_t>((magnitude << bits) + in.Bits(bits));
    ok &= magnitude < std::uint32_t(kLimit >> bits);
    return coarse < 0 ? -refined : refined;
  }
  const std::int32_t limit = (std::int32_t(1) << bits) - 1; // |a new value|
  const std::int32_t fresh = static_cast<std::int32_t>(in.Symbol(tables[Context(block, entry)])) - kDirectMagnitude;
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
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    const ScanEntry & entry = layer.scan[i];
    block[entry.position] = Refine(in, tables, block, entry, block[entry.position], bits, ok);
  }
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
  for (std::size_t i = 0; i < first.count; ++i)
  {
    const ScanEntry &  entry = first.scan[i];
    const std::int32_t middle = Refine(firstIn, firstTables, afterFirst, entry, afterFirst[entry.position], firstBits, firstOk);
    afterFirst[entry.position] = middle;
    block[entry.position] = Refine(secondIn, secondTables, block, entry, middle, secondBits, secondOk);
  }
}

} // namespace tfad::coefficients
