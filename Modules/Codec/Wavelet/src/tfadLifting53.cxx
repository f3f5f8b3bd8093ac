#include "tfadLifting53.h"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

namespace tfad::wavelet
{
namespace
{
constexpr std::size_t kSide = kBlockSide;
constexpr std::size_t kHalf = kSide / 2;

// Every function below takes its sizes as template arguments: with fixed trip counts the
// loops vectorise whole, and a block's 16^3 level, most of a transform's work, has no remainders.

/** Forward lifting of `n` rows, `stride` apart, each `width` contiguous values (vectorisable). */
template <std::size_t n, std::size_t width>
void
ForwardRows(std::int32_t * p, std::size_t stride)
{
  std::int32_t      s[kHalf][kSide], d[kHalf][kSide];
  constexpr std::size_t half = n / 2;
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t * even = p + 2 * i * stride;
    const std::int32_t * odd = even + stride;
    const std::int32_t * next = (2 * i + 2 < n) ? odd + stride : even; // x[n] mirrors to x[n-2]
    for (std::size_t w = 0; w < width; ++w)
    {
      d[i][w] = odd[w] - ((even[w] + next[w]) >> 1);
    }
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t * even = p + 2 * i * stride;
    const std::int32_t * left = d[i > 0 ? i - 1 : 0]; // d[-1] mirrors to d[0]
    for (std::size_t w = 0; w < width; ++w)
    {
      s[i][w] = even[w] + ((left[w] + d[i][w] + 2) >> 2);
    }
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    std::copy(s[i], s[i] + width, p + i * stride);
    std::copy(d[i], d[i] + width, p + (half + i) * stride);
  }
}

/** Forward lifting of one contiguous line of n values (x): ForwardRows with stride 1 and width 1,
 *  over the line's even and odd samples so that its loops run in vector registers. */
template <std::size_t n>
void
ForwardLine(std::int32_t * line)
{
  std::int32_t      s[kHalf], d[kHalf];
  constexpr std::size_t half = n / 2;
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t next = line[2 * i + 2 < n ? 2 * i + 2 : 2 * i]; // x[n] mirrors to x[n-2]
    d[i] = line[2 * i + 1] - ((line[2 * i] + next) >> 1);
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    s[i] = line[2 * i] + ((d[i > 0 ? i - 1 : 0] + d[i] + 2) >> 2); // d[-1] mirrors to d[0]
  }
  std::copy(s, s + half, line);
  std::copy(d, d + half, line + half);
}

/** Two's complement addition that wraps: the inverse runs on whatever a file decodes to, and a
 *  crafted file (valid checksums, absurd coefficients) must give garbage, not undefined behaviour. */
inline std::int32_t
Wrap(std::uint32_t value)
{
  return static_cast<std::int32_t>(value);
}

/** Inverse of ForwardRows. */
template <std::size_t n, std::size_t width>
void
InverseRows(std::int32_t * p, std::size_t stride)
{
  std::int32_t      s[kHalf][kSide], d[kHalf][kSide];
  constexpr std::size_t half = n / 2;
  for (std::size_t i = 0; i < half; ++i)
  {
    std::copy(p + i * stride, p + i * stride + width, s[i]);
    std::copy(p + (half + i) * stride, p + (half + i) * stride + width, d[i]);
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t * left = d[i > 0 ? i - 1 : 0];
    std::int32_t *       even = p + 2 * i * stride;
    for (std::size_t w = 0; w < width; ++w)
    {
      even[w] = Wrap(std::uint32_t(s[i][w]) - std::uint32_t(Wrap(std::uint32_t(left[w]) + std::uint32_t(d[i][w]) + 2u) >> 2));
    }
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t * even = p + 2 * i * stride;
    const std::int32_t * next = (2 * i + 2 < n) ? even + 2 * stride : even;
    std::int32_t *       odd = p + (2 * i + 1) * stride;
    for (std::size_t w = 0; w < width; ++w)
    {
      odd[w] = Wrap(std::uint32_t(d[i][w]) + std::uint32_t(Wrap(std::uint32_t(even[w]) + std::uint32_t(next[w])) >> 1));
    }
  }
}

/** Inverse lifting of one contiguous line of n values (x): InverseRows with stride 1 and width 1,
 *  written over the line's even and odd halves so that its loops run in vector registers. */
template <std::size_t n>
void
InverseLine(std::int32_t * line)
{
  std::int32_t      even[kHalf], odd[kHalf];
  constexpr std::size_t half = n / 2;
  const std::int32_t * s = line;
  const std::int32_t * d = line + half;
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t left = d[i > 0 ? i - 1 : 0];
    even[i] = Wrap(std::uint32_t(s[i]) - std::uint32_t(Wrap(std::uint32_t(left) + std::uint32_t(d[i]) + 2u) >> 2));
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t next = even[2 * i + 2 < n ? i + 1 : i];
    odd[i] = Wrap(std::uint32_t(d[i]) + std::uint32_t(Wrap(std::uint32_t(even[i]) + std::uint32_t(next)) >> 1));
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    line[2 * i] = even[i];
    line[2 * i + 1] = odd[i];
  }
}

/** InverseRows where every detail is zero, from the n / 2 rows at the start: the lifting steps
 *  then leave the smooth samples as they are and make each odd sample the mean of its even
 *  neighbours, so that is all this computes. The details are not read. */
template <std::size_t n, std::size_t width>
void
UpsampleRows(std::int32_t * p, std::size_t stride)
{
  constexpr std::size_t half = n / 2;
  for (std::size_t i = half; i-- > 1;) // from the top: row 2i lies above the rows still to move
  {
    std::copy(p + i * stride, p + i * stride + width, p + 2 * i * stride);
  }
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t * even = p + 2 * i * stride;
    const std::int32_t * next = (2 * i + 2 < n) ? even + 2 * stride : even;
    std::int32_t *       odd = p + (2 * i + 1) * stride;
    for (std::size_t w = 0; w < width; ++w)
    {
      odd[w] = Wrap(std::uint32_t(even[w]) + std::uint32_t(next[w])) >> 1;
    }
  }
}

/** InverseLine where every detail is zero (UpsampleRows along x). */
template <std::size_t n>
void
UpsampleLine(std::int32_t * line)
{
  std::int32_t      even[kHalf];
  constexpr std::size_t half = n / 2;
  std::copy(line, line + half, even);
  for (std::size_t i = 0; i < half; ++i)
  {
    const std::int32_t next = even[2 * i + 2 < n ? i + 1 : i];
    line[2 * i] = even[i];
    line[2 * i + 1] = Wrap(std::uint32_t(even[i]) + std::uint32_t(next)) >> 1;
  }
}

constexpr std::size_t kRow = kSide, kPlane = kSide * kSide;

/** Calls f(std::integral_constant<std::size_t, n>) for a level's side n: 16, 8, 4 or 2. */
template <typename F>
void
WithSide(std::size_t n, F && f)
{
  switch (n)
  {
    case 16:
      return f(std::integral_constant<std::size_t, 16>());
    case 8:
      return f(std::integral_constant<std::size_t, 8>());
    case 4:
      return f(std::integral_constant<std::size_t, 4>());
    case 2:
      return f(std::integral_constant<std::size_t, 2>());
    default:
      throw std::invalid_argument("a level's side is 2, 4, 8 or 16");
  }
}

/** One decomposition level on the n^3 corner: x, then y, then z. */
void
ForwardLevel(std::int32_t * block, std::size_t side)
{
  WithSide(side, [block](auto n) {
    for (std::size_t z = 0; z < n; ++z)
    {
      for (std::size_t y = 0; y < n; ++y)
      {
        ForwardLine<n()>(block + z * kPlane + y * kRow);
      }
      ForwardRows<n(), n()>(block + z * kPlane, kRow);
    }
    for (std::size_t y = 0; y < n; ++y)
    {
      ForwardRows<n(), n()>(block + y * kRow, kPlane);
    }
  });
}

/** One inverse level to the n^3 corner: along z, then y (`rows`, over `extent` rows of `extent`
 *  values), then x (`line`). */
template <std::size_t n, std::size_t extent, void (*rows)(std::int32_t *, std::size_t), void (*line)(std::int32_t *)>
void
InverseLevelBy(std::int32_t * block)
{
  for (std::size_t y = 0; y < extent; ++y)
  {
    rows(block + y * kRow, kPlane);
  }
  for (std::size_t z = 0; z < n; ++z)
  {
    rows(block + z * kPlane, kRow);
    for (std::size_t y = 0; y < n; ++y)
    {
      line(block + z * kPlane + y * kRow);
    }
  }
}

void
InverseLevel(std::int32_t * block, std::size_t side)
{
  WithSide(side, [block](auto n) { InverseLevelBy<n(), n(), InverseRows<n(), n()>, InverseLine<n()>>(block); });
}

/** InverseLevel where every detail is zero: from the (n / 2)^3 corner to the n^3 corner, along
 *  each axis only where the smooth samples lie (the rest would be zeros). */
void
UpsampleLevel(std::int32_t * block, std::size_t side)
{
  WithSide(side, [block](auto n) {
    InverseLevelBy<n(), n() / 2, UpsampleRows<n(), n() / 2>, UpsampleLine<n()>>(block);
  });
}

std::vector<std::uint16_t>
MakePartScan(std::size_t part)
{
  if (part == 0)
  {
    return { 0 };
  }
  const std::size_t          k = Side(LevelOfPart(part)) / 2;
  std::vector<std::uint16_t> scan;
  for (std::size_t subband = 1; subband < 8; ++subband)
  {
    const std::size_t x0 = (subband & 1) ? k : 0, y0 = (subband & 2) ? k : 0, z0 = (subband & 4) ? k : 0;
    for (std::size_t z = z0; z < z0 + k; ++z)
    {
      for (std::size_t y = y0; y < y0 + k; ++y)
      {
        for (std::size_t x = x0; x < x0 + k; ++x)
        {
          scan.push_back(static_cast<std::uint16_t>(z * kPlane + y * kRow + x));
        }
      }
    }
  }
  return scan;
}
} // namespace

void
Forward53(std::int32_t * block)
{
  for (std::size_t n = kSide; n >= 2; n /= 2)
  {
    ForwardLevel(block, n);
  }
}

void
Inverse53(std::int32_t * block, Level level)
{
  if (level == Level::Discarded)
  {
    throw std::invalid_argument("a discarded block has no reconstruction");
  }
  InverseToSamples(block, level);
  for (std::size_t n = 2 * Side(level); n <= kSide; n *= 2)
  {
    UpsampleLevel(block, n);
  }
}

void
InverseToSamples(std::int32_t * block, Level level)
{
  if (level == Level::Discarded)
  {
    throw std::invalid_argument("a discarded block has no samples");
  }
  for (std::size_t n = 2; n <= Side(level); n *= 2)
  {
    InverseLevel(block, n);
  }
}

void
ForwardToSamples(std::int32_t * block, Level from, Level to)
{
  if (to == Level::Discarded || Side(to) > Side(from))
  {
    throw std::invalid_argument("a block is reduced from " + LevelName(from) + " to a coarser read level, not " +
                                LevelName(to));
  }
  for (std::size_t n = Side(from); n > Side(to); n /= 2)
  {
    ForwardLevel(block, n);
  }
}

const std::vector<std::uint16_t> &
PartScan(std::size_t part)
{
  static const std::array<std::vector<std::uint16_t>, kReadLevelCount> scans{ MakePartScan(0), MakePartScan(1),
                                                                         MakePartScan(2), MakePartScan(3),
                                                                         MakePartScan(4) };
  return scans.at(part);
}

} // namespace tfad::wavelet
