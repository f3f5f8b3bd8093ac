#include "tfadCoefficientCoder.h"

#include <algorithm>
#include <stdexcept>
#include <string>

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

namespace
{
/** \brief Walks a layer in its two passes and refines `block`: first every coefficient already
 *  non-zero, raw(new bits); then, in the contexts of the block as it now is, every other one,
 *  symbol(context, symbol). */
template <typename TRaw, typename TSymbol>
void
SymbolizeRefinement(std::int32_t * block, const std::int32_t * exact, const Refinement & layer, TRaw && raw,
                    TSymbol && symbol)
{
  const unsigned bits = layer.from - layer.to;
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    const std::uint16_t position = layer.scan[i].position;
    const std::int32_t  coarse = block[position];
    if (coarse != 0)
    {
      const std::int32_t fine = Shifted(exact[position], layer.to);
      raw(std::uint32_t(std::abs(fine) - (std::abs(coarse) << bits)));
      block[position] = fine;
    }
  }
  // A coefficient non-zero before this layer is non-zero after pass 1, one that was zero is
  // still zero until pass 2 reaches it.
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    const std::uint16_t position = layer.scan[i].position;
    if (block[position] == 0)
    {
      const std::int32_t fine = Shifted(exact[position], layer.to);
      symbol(Context(block, layer.scan[i]), unsigned(fine + kDirectMagnitude));
      block[position] = fine;
    }
  }
}

/** Bits packed from the lowest of each byte up; reads past the end give zeros and are noted. */
class RawBitReader
{
public:
  RawBitReader(const std::uint8_t * bytes, std::size_t size)
    : m_Next(bytes)
    , m_End(bytes + size)
  {}
  /** The next `count` (<= 16) bits without taking them. */
  std::uint32_t Peek(unsigned count)
  {
    while (m_Count <= 48)
    {
      const std::uint64_t byte = m_Next < m_End ? *m_Next : 0u;
      m_Buffer |= byte << m_Count;
      m_Count += 8;
      ++m_Next;
    }
    return static_cast<std::uint32_t>(m_Buffer & ((std::uint64_t(1) << count) - 1));
  }
  void Skip(unsigned count)
  {
    m_Buffer >>= count;
    m_Count -= count;
    m_Taken += count;
  }
  std::size_t BitsTaken() const { return m_Taken; }

private:
  const std::uint8_t * m_Next;
  const std::uint8_t * m_End;
  std::uint64_t        m_Buffer = 0;
  unsigned             m_Count = 0;
  std::size_t          m_Taken = 0;
};
} // namespace

bool
RefinementIsEmpty(const std::int32_t * block, const std::int32_t * exact, const Refinement & layer)
{
  const unsigned bits = layer.from - layer.to;
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    const std::uint16_t position = layer.scan[i].position;
    if (std::abs(Shifted(exact[position], layer.to)) != (std::abs(block[position]) << bits))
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
CountRefinement(std::int32_t * block, const std::int32_t * exact, const Refinement & layer,
                ContextHistograms & histograms)
{
  SymbolizeRefinement(
    block, exact, layer, [](std::uint32_t) {}, [&](unsigned context, unsigned symbol) { ++histograms[context][symbol]; });
}

void
EncodeRefinement(std::int32_t * block, const std::int32_t * exact, const Refinement & layer,
                 const rans::FrequencyTable * tables, std::vector<std::uint8_t> & out)
{
  const unsigned bits = layer.from - layer.to;
  std::uint64_t  buffer = 0;
  unsigned       count = 0;
  rans::Encoder  encoder;
  SymbolizeRefinement(
    block, exact, layer,
    [&](std::uint32_t added) {
      buffer |= std::uint64_t(added) << count;
      count += bits;
      for (; count >= 8; count -= 8, buffer >>= 8)
      {
        out.push_back(static_cast<std::uint8_t>(buffer));
      }
    },
    [&](unsigned context, unsigned symbol) { encoder.Put(tables[context], symbol); });
  if (count > 0)
  {
    out.push_back(static_cast<std::uint8_t>(buffer));
  }
  encoder.Finish(out);
}

bool
DecodeRefinement(const std::uint8_t * bytes, std::size_t size, const rans::FrequencyTable * tables,
                 const Refinement & layer, std::int32_t * block)
{
  const unsigned bits = layer.from - layer.to;
  // Pass 1, without a branch per coefficient: every coefficient takes `bits` raw bits if it is
  // non-zero and none if not; the zero ones are listed for pass 2.
  RawBitReader  raw(bytes, size);
  std::uint16_t zeros[kNoNeighbour];
  std::size_t   zeroCount = 0;
  bool          ok = true;
  for (std::size_t i = 0; i < layer.count; ++i)
  {
    const std::uint16_t position = layer.scan[i].position;
    const std::int32_t  coarse = block[position];
    const std::uint32_t magnitude = static_cast<std::uint32_t>(std::abs(coarse));
    const std::uint32_t added = raw.Peek(bits);
    const bool          nonZero = coarse != 0;
    raw.Skip(nonZero ? bits : 0u);
    const auto refined = static_cast<std::int32_t>((magnitude << bits) + added);
    block[position] = coarse < 0 ? -refined : nonZero ? refined : 0;
    ok &= magnitude < std::uint32_t(kLimit >> bits);
    zeros[zeroCount] = static_cast<std::uint16_t>(i);
    zeroCount += nonZero ? 0 : 1;
  }
  const std::size_t rawBytes = (raw.BitsTaken() + 7) / 8;
  if (rawBytes > size)
  {
    return false;
  }
  // Pass 2: the rANS stream after the raw bytes.
  rans::Decoder      in(bytes + rawBytes, size - rawBytes);
  const std::int32_t limit = (std::int32_t(1) << bits) - 1; // |a new value|
  for (std::size_t z = 0; z < zeroCount; ++z)
  {
    const ScanEntry &  entry = layer.scan[zeros[z]];
    const std::int32_t fresh = static_cast<std::int32_t>(in.Symbol(tables[Context(block, entry)])) - kDirectMagnitude;
    block[entry.position] = fresh;
    ok &= (fresh >= -limit) & (fresh <= limit);
  }
  return ok && in.Finished();
}

} // namespace tfad::coefficients
