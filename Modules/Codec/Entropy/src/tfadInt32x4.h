#ifndef tfadInt32x4_h
#define tfadInt32x4_h

// Four int32 lanes as a compiler vector (GCC and Clang): SSE2 on x86-64, NEON on arm64, with no
// run-time dispatch, for the few operations the coefficient contexts need.

#include <cstdint>
#include <cstring>

namespace tfad::simd
{
typedef std::int32_t Int32x4 __attribute__((vector_size(16)));
typedef float        Float32x4 __attribute__((vector_size(16)));

/** p[0..3], unaligned. */
inline Int32x4
Load(const std::int32_t * p)
{
  Int32x4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/** p[0], p[0], p[1], p[1]. */
inline Int32x4
LoadPairsTwice(const std::int32_t * p)
{
  const Int32x4 v{ p[0], p[1], 0, 0 };
  return __builtin_shufflevector(v, v, 0, 0, 1, 1);
}

inline Int32x4
Abs(Int32x4 v)
{
  const Int32x4 sign = v >> 31;
  return (v ^ sign) - sign;
}

/** v with lane `Lane` set to zero. */
template <int Lane>
inline Int32x4
ClearLane(Int32x4 v)
{
  Int32x4 keep{ -1, -1, -1, -1 };
  keep[Lane] = 0;
  return v & keep;
}

/** Each lane's bit length (0 for 0), capped at `cap` (< 24); lanes must be non-negative. From a
 *  float's exponent, exact because the capped value has fewer than 24 bits. */
inline Int32x4
CappedBitLength(Int32x4 v, unsigned cap)
{
  const std::int32_t largest = (std::int32_t(1) << cap) - 1;
  const Int32x4      limit{ largest, largest, largest, largest };
  const Int32x4      below = v < limit; // all ones where v < limit
  const Int32x4      capped = (v & below) | (limit & ~below);
  const Float32x4    asFloat = __builtin_convertvector(capped, Float32x4);
  Int32x4            bits;
  std::memcpy(&bits, &asFloat, sizeof bits);
  const Int32x4 length = (bits >> 23) - 126; // a zero has exponent 0: length -126
  return length & (length > 0);
}

} // namespace tfad::simd

#endif
