#include "tfadLifting53SideBySide.h"

#include <stdexcept>

#if defined(__x86_64__)
#  include <immintrin.h>
#endif

namespace tfad::wavelet
{
#if defined(__x86_64__)
namespace
{
#  define TFAD_SIDE_BY_SIDE_TARGET __attribute__((target("avx512f")))

constexpr std::size_t kSide = kBlockSide, kRow = kSide, kPlane = kSide * kSide;
constexpr std::size_t kVector = 16; ///< int32 values of a vector

/** One inverse lifting step along an axis (Inverse53's InverseRows) of `n` values `stride` apart,
 *  for `width` contiguous columns from p (a multiple of 16): the smooth half at 0 .. n/2 - 1 and
 *  the details at n/2 .. n - 1 become the n samples. A column's n values stay in registers. */
template <std::size_t n>
TFAD_SIDE_BY_SIDE_TARGET void
InverseColumns(std::int32_t * p, std::size_t stride, std::size_t width)
{
  constexpr std::size_t half = n / 2;
  const __m512i         two = _mm512_set1_epi32(2);
  for (std::size_t w = 0; w < width; w += kVector)
  {
    __m512i s[half], d[half];
    for (std::size_t i = 0; i < half; ++i)
    {
      s[i] = _mm512_loadu_si512(p + i * stride + w);
      d[i] = _mm512_loadu_si512(p + (half + i) * stride + w);
    }
    __m512i even[half];
    for (std::size_t i = 0; i < half; ++i)
    {
      const __m512i left = d[i > 0 ? i - 1 : 0];
      even[i] = _mm512_sub_epi32(s[i], _mm512_srai_epi32(_mm512_add_epi32(_mm512_add_epi32(left, d[i]), two), 2));
    }
    for (std::size_t i = 0; i < half; ++i)
    {
      const __m512i next = even[i + 1 < half ? i + 1 : i];
      _mm512_storeu_si512(p + 2 * i * stride + w, even[i]);
      _mm512_storeu_si512(p + (2 * i + 1) * stride + w,
                          _mm512_add_epi32(d[i], _mm512_srai_epi32(_mm512_add_epi32(even[i], next), 1)));
    }
  }
}

/** InverseColumns where every detail is zero (Inverse53's UpsampleRows): from the n / 2 smooth
 *  values at the start, which it reads; the details are not read. */
template <std::size_t n>
TFAD_SIDE_BY_SIDE_TARGET void
UpsampleColumns(std::int32_t * p, std::size_t stride, std::size_t width)
{
  constexpr std::size_t half = n / 2;
  for (std::size_t w = 0; w < width; w += kVector)
  {
    __m512i even[half];
    for (std::size_t i = 0; i < half; ++i)
    {
      even[i] = _mm512_loadu_si512(p + i * stride + w);
    }
    for (std::size_t i = 0; i < half; ++i)
    {
      const __m512i next = even[i + 1 < half ? i + 1 : i];
      _mm512_storeu_si512(p + 2 * i * stride + w, even[i]);
      _mm512_storeu_si512(p + (2 * i + 1) * stride + w, _mm512_srai_epi32(_mm512_add_epi32(even[i], next), 1));
    }
  }
}

/** One level to the n^3 corner, as Inverse53's InverseLevelBy: along z over `extent` rows of
 *  `extent` positions, along y over n planes, along x over every row; `columns` is InverseColumns
 *  or UpsampleColumns. */
template <std::size_t n, std::size_t extent, void (*columns)(std::int32_t *, std::size_t, std::size_t)>
TFAD_SIDE_BY_SIDE_TARGET void
LevelSideBySide(std::int32_t * blocks, std::size_t count)
{
  for (std::size_t y = 0; y < extent; ++y)
  {
    columns(blocks + y * kRow * count, kPlane * count, extent * count);
  }
  for (std::size_t z = 0; z < n; ++z)
  {
    columns(blocks + z * kPlane * count, kRow * count, extent * count);
    for (std::size_t y = 0; y < n; ++y)
    {
      columns(blocks + (z * kPlane + y * kRow) * count, count, count);
    }
  }
}

template <std::size_t n>
TFAD_SIDE_BY_SIDE_TARGET void
InverseLevel(std::int32_t * blocks, std::size_t count)
{
  LevelSideBySide<n, n, InverseColumns<n>>(blocks, count);
}

template <std::size_t n>
TFAD_SIDE_BY_SIDE_TARGET void
UpsampleLevel(std::int32_t * blocks, std::size_t count)
{
  LevelSideBySide<n, n / 2, UpsampleColumns<n>>(blocks, count);
}

/** Levels 2 .. `side` (the read level's) inverted, 2 * side .. 16 upsampled: Inverse53's order. */
TFAD_SIDE_BY_SIDE_TARGET void
Inverse53Avx512(std::int32_t * blocks, std::size_t count, std::size_t side)
{
  using Step = void (*)(std::int32_t *, std::size_t);
  constexpr std::size_t sides[] = { 2, 4, 8, 16 };
  constexpr Step        inverse[] = { InverseLevel<2>, InverseLevel<4>, InverseLevel<8>, InverseLevel<16> };
  constexpr Step        upsample[] = { UpsampleLevel<2>, UpsampleLevel<4>, UpsampleLevel<8>, UpsampleLevel<16> };
  for (std::size_t i = 0; i < 4; ++i)
  {
    (sides[i] <= side ? inverse[i] : upsample[i])(blocks, count);
  }
}
} // namespace

bool
SideBySideInverseAvailable()
{
  static const bool available = __builtin_cpu_supports("avx512f");
  return available;
}

void
Inverse53SideBySide(std::int32_t * blocks, std::size_t count, Level level)
{
  if (level == Level::Discarded || count % kVector != 0)
  {
    throw std::invalid_argument("the side-by-side inverse takes a read level and a multiple of 16 blocks");
  }
  Inverse53Avx512(blocks, count, Side(level));
}
#else
bool
SideBySideInverseAvailable()
{
  return false;
}

void
Inverse53SideBySide(std::int32_t *, std::size_t, Level)
{
  throw std::logic_error("the side-by-side inverse needs AVX-512");
}
#endif

} // namespace tfad::wavelet
