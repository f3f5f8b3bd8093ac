#include "tfadCoefficientCoder.h"

#include <stdexcept>

namespace tfad::coefficients
{
namespace
{
unsigned
BitLength(std::uint32_t magnitude)
{
  return 32u - static_cast<unsigned>(__builtin_clz(magnitude));
}

/** Calls emit(symbol, extraBits, extraCount) for the symbol stream of the values. */
template <typename TEmit>
void
Symbolize(const std::int32_t * values, std::size_t count, TEmit && emit)
{
  std::size_t last = count; // one past the last non-zero value
  while (last > 0 && values[last - 1] == 0)
  {
    --last;
  }
  std::size_t i = 0;
  while (i < last)
  {
    if (values[i] == 0)
    {
      std::size_t run = 1;
      while (values[i + run] == 0) // stops at a non-zero value before `last`
      {
        ++run;
      }
      i += run;
      for (; run >= 7; run -= 7)
      {
        emit(kZeroRun7, 0u, 0u);
      }
      if (run >= 4)
      {
        emit(kZeroRun4, 0u, 0u);
        run -= 4;
      }
      if (run >= 2)
      {
        emit(kZeroRun2, 0u, 0u);
        run -= 2;
      }
      if (run == 1)
      {
        emit(unsigned(kDirectMagnitude), 0u, 0u);
      }
      continue;
    }
    const std::int32_t v = values[i++];
    if (v >= -kDirectMagnitude && v <= kDirectMagnitude)
    {
      emit(unsigned(v + kDirectMagnitude), 0u, 0u);
      continue;
    }
    const std::uint32_t magnitude = static_cast<std::uint32_t>(v < 0 ? -std::int64_t(v) : v);
    if (magnitude >= std::uint32_t(kLimit))
    {
      throw std::out_of_range("wavelet coefficient " + std::to_string(v) + " is beyond the coder's range");
    }
    const unsigned category = BitLength(magnitude);
    const unsigned extra = category; // sign, then the bits below the leading one
    const std::uint32_t bits = (std::uint32_t(v < 0) << (category - 1)) | (magnitude & ((1u << (category - 1)) - 1));
    emit(kCategorySymbol + category - kFirstCategory, bits, extra);
  }
  if (last < count)
  {
    emit(kEndOfPart, 0u, 0u);
  }
}
} // namespace

std::uint64_t
CountSymbols(const std::int32_t * values, std::size_t count, Histogram & histogram)
{
  std::uint64_t extraBits = 0;
  Symbolize(values, count, [&](unsigned symbol, std::uint32_t, unsigned extra) {
    ++histogram[symbol];
    extraBits += extra;
  });
  return extraBits;
}

void
Encode(const std::int32_t * values, std::size_t count, const huffman::Encoder & code, BitWriter & out)
{
  Symbolize(values, count, [&](unsigned symbol, std::uint32_t bits, unsigned extra) {
    code.Write(out, symbol);
    if (extra > 0)
    {
      out.Write(bits, extra);
    }
  });
}

bool
Decode(BitReader & in, const huffman::Decoder & code, const std::uint16_t * scan, std::size_t count,
       std::int32_t * block)
{
  std::size_t i = 0;
  while (i < count)
  {
    in.Refill();
    const int symbol = code.Read(in);
    if (symbol < 0)
    {
      return false;
    }
    if (symbol < int(kCategorySymbol))
    {
      block[scan[i++]] = symbol - kDirectMagnitude;
    }
    else if (symbol < int(kZeroRun2))
    {
      const unsigned      category = unsigned(symbol) - kCategorySymbol + kFirstCategory;
      const std::uint32_t bits = in.Read(category);
      const std::uint32_t high = 1u << (category - 1);
      const auto          magnitude = static_cast<std::int32_t>(high | (bits & (high - 1)));
      block[scan[i++]] = (bits & high) ? -magnitude : magnitude;
    }
    else if (symbol == int(kEndOfPart))
    {
      return true;
    }
    else
    {
      i += symbol == int(kZeroRun2) ? 2 : symbol == int(kZeroRun4) ? 4 : 7;
      if (i > count)
      {
        return false;
      }
    }
  }
  return true;
}

} // namespace tfad::coefficients
