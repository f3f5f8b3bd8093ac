#include "tfadCoefficientCoder.h"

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
Encode(const std::int32_t * block, const ScanEntry * scan, std::size_t count, const huffman::Encoder * codes,
       BitWriter & out)
{
  Symbolize(block, scan, count, [&](unsigned context, unsigned symbol, std::uint32_t bits, unsigned extra) {
    codes[context].Write(out, symbol);
    if (extra > 0)
    {
      out.Write(bits, extra);
    }
  });
}

namespace
{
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
Decode(BitReader & reader, const huffman::Decoder * codes, const ScanEntry * scan, std::size_t count,
       std::int32_t * block)
{
  // A local copy keeps the bit buffer in registers: stores to the block (int32) could
  // otherwise alias the reader's unsigned members and force a reload after each one.
  BitReader in = reader;
  struct WriteBack
  {
    BitReader & target;
    BitReader & source;
    ~WriteBack() { target = source; }
  } writeBack{ reader, in };
  std::size_t i = 0;
  while (i < count)
  {
    in.Ensure(huffman::kMaxLength + kLastCategory); // a code and its extra bits
    const int symbol = codes[Context(block, scan[i])].Read(in);
    if (symbol < 0)
    {
      return false;
    }
    if (symbol < int(kCategorySymbol)) // the common case first: the branch predictor runs ahead on it
    {
      block[scan[i++].position] = symbol - kDirectMagnitude;
      continue;
    }
    const SymbolAction & action = kActions[std::size_t(symbol)];
    if (action.high != 0)
    {
      const std::uint32_t bits = in.Read(action.extra);
      const auto          magnitude = static_cast<std::int32_t>(action.high | (bits & (action.high - 1)));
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

} // namespace tfad::coefficients
