#ifndef tfadPacketLanesAvx2_h
#define tfadPacketLanesAvx2_h
// Eight float or int32 lanes in AVX2 registers, with the operations the packet march uses
// (tfadPacketMarch.hxx); tfadPacketLanesAvx512.h has the same for sixteen. A mask is a
// Floats of all-ones or all-zero lanes.
#include <immintrin.h>

#include <cstdint>

#define TFAD_PACKET_LANES avx2
#define TFAD_PACKET_TARGET __attribute__((target("avx2,fma")))

namespace tfad::avx2
{
using Floats = __m256;
using Ints = __m256i;
using Mask = __m256;
constexpr int      kLanes = 8;
constexpr unsigned kAllLanes = (1u << kLanes) - 1;

// clang-format off
TFAD_PACKET_TARGET inline Floats Set(float v) { return _mm256_set1_ps(v); }
TFAD_PACKET_TARGET inline Ints   SetInts(int v) { return _mm256_set1_epi32(v); }
TFAD_PACKET_TARGET inline Floats Zero() { return _mm256_setzero_ps(); }
TFAD_PACKET_TARGET inline Ints   ZeroInts() { return _mm256_setzero_si256(); }
TFAD_PACKET_TARGET inline Floats Load(const float * p) { return _mm256_load_ps(p); }
TFAD_PACKET_TARGET inline Ints   LoadInts(const int * p) { return _mm256_load_si256(reinterpret_cast<const Ints *>(p)); }
TFAD_PACKET_TARGET inline void   Store(Floats v, float * p) { _mm256_store_ps(p, v); }
TFAD_PACKET_TARGET inline void   Store(Ints v, int * p) { _mm256_store_si256(reinterpret_cast<Ints *>(p), v); }

TFAD_PACKET_TARGET inline Floats Add(Floats a, Floats b) { return _mm256_add_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Sub(Floats a, Floats b) { return _mm256_sub_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Mul(Floats a, Floats b) { return _mm256_mul_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Div(Floats a, Floats b) { return _mm256_div_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Min(Floats a, Floats b) { return _mm256_min_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Max(Floats a, Floats b) { return _mm256_max_ps(a, b); }
/** a b + c */
TFAD_PACKET_TARGET inline Floats MulAdd(Floats a, Floats b, Floats c) { return _mm256_fmadd_ps(a, b, c); }
/** c - a b */
TFAD_PACKET_TARGET inline Floats NegMulAdd(Floats a, Floats b, Floats c) { return _mm256_fnmadd_ps(a, b, c); }
TFAD_PACKET_TARGET inline Floats Sqrt(Floats a) { return _mm256_sqrt_ps(a); }
TFAD_PACKET_TARGET inline Floats Abs(Floats a) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a); }
TFAD_PACKET_TARGET inline Floats Round(Floats a) { return _mm256_round_ps(a, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
TFAD_PACKET_TARGET inline Floats Ceil(Floats a) { return _mm256_ceil_ps(a); }

TFAD_PACKET_TARGET inline Ints Add(Ints a, Ints b) { return _mm256_add_epi32(a, b); }
TFAD_PACKET_TARGET inline Ints Sub(Ints a, Ints b) { return _mm256_sub_epi32(a, b); }
TFAD_PACKET_TARGET inline Ints Mul(Ints a, Ints b) { return _mm256_mullo_epi32(a, b); }
TFAD_PACKET_TARGET inline Ints Min(Ints a, Ints b) { return _mm256_min_epi32(a, b); }
TFAD_PACKET_TARGET inline Ints Max(Ints a, Ints b) { return _mm256_max_epi32(a, b); }
template <int n> TFAD_PACKET_TARGET inline Ints ShiftLeft(Ints a) { return _mm256_slli_epi32(a, n); }
template <int n> TFAD_PACKET_TARGET inline Ints ShiftRight(Ints a) { return _mm256_srli_epi32(a, n); }
template <int n> TFAD_PACKET_TARGET inline Ints ShiftRightArithmetic(Ints a) { return _mm256_srai_epi32(a, n); }

TFAD_PACKET_TARGET inline Floats ToFloats(Ints a) { return _mm256_cvtepi32_ps(a); }
TFAD_PACKET_TARGET inline Ints   Truncate(Floats a) { return _mm256_cvttps_epi32(a); }
TFAD_PACKET_TARGET inline Ints   RoundToInts(Floats a) { return _mm256_cvtps_epi32(a); }
TFAD_PACKET_TARGET inline Floats BitsAsFloats(Ints a) { return _mm256_castsi256_ps(a); }

TFAD_PACKET_TARGET inline Mask Lt(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
TFAD_PACKET_TARGET inline Mask Le(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
TFAD_PACKET_TARGET inline Mask Gt(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
TFAD_PACKET_TARGET inline Mask Ge(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_GE_OQ); }
TFAD_PACKET_TARGET inline Mask Eq(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
TFAD_PACKET_TARGET inline Mask Eq(Ints a, Ints b) { return _mm256_castsi256_ps(_mm256_cmpeq_epi32(a, b)); }
TFAD_PACKET_TARGET inline Mask Gt(Ints a, Ints b) { return _mm256_castsi256_ps(_mm256_cmpgt_epi32(a, b)); }
TFAD_PACKET_TARGET inline Mask NonZero(Ints a) { return _mm256_xor_ps(Eq(a, ZeroInts()), _mm256_castsi256_ps(_mm256_set1_epi32(-1))); }
TFAD_PACKET_TARGET inline Mask AllTrue() { return _mm256_castsi256_ps(_mm256_set1_epi32(-1)); }
TFAD_PACKET_TARGET inline Mask NoneTrue() { return _mm256_setzero_ps(); }

TFAD_PACKET_TARGET inline Mask     And(Mask a, Mask b) { return _mm256_and_ps(a, b); }
TFAD_PACKET_TARGET inline Mask     Or(Mask a, Mask b) { return _mm256_or_ps(a, b); }
/** Not a, and b. */
TFAD_PACKET_TARGET inline Mask     AndNot(Mask a, Mask b) { return _mm256_andnot_ps(a, b); }
/** Lane n's mask in bit n. */
TFAD_PACKET_TARGET inline unsigned Bits(Mask m) { return unsigned(_mm256_movemask_ps(m)); }
TFAD_PACKET_TARGET inline unsigned Count(Mask m) { return unsigned(__builtin_popcount(Bits(m))); }
/** The mask whose lane n is bit n. */
TFAD_PACKET_TARGET inline Mask FromBits(unsigned bits)
{
  const Ints lane = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int(bits)), lane), lane));
}
TFAD_PACKET_TARGET inline Floats   IfThenElse(Mask m, Floats yes, Floats no) { return _mm256_blendv_ps(no, yes, m); }
TFAD_PACKET_TARGET inline Ints     IfThenElse(Mask m, Ints yes, Ints no) { return _mm256_blendv_epi8(no, yes, _mm256_castps_si256(m)); }
TFAD_PACKET_TARGET inline Floats   IfThenElseZero(Mask m, Floats yes) { return _mm256_and_ps(m, yes); }
TFAD_PACKET_TARGET inline Ints     IfThenElseZero(Mask m, Ints yes) { return _mm256_and_si256(_mm256_castps_si256(m), yes); }

TFAD_PACKET_TARGET inline Floats Gather(const float * base, Ints index) { return _mm256_i32gather_ps(base, index, 4); }
TFAD_PACKET_TARGET inline Ints   Gather(const int * base, Ints index) { return _mm256_i32gather_epi32(base, index, 4); }
/** The 32 bits at voxels[index] and voxels[index + 1] (little endian: the first in the low half). */
TFAD_PACKET_TARGET inline Ints GatherPairs(const std::int16_t * voxels, Ints index)
{
  return _mm256_i32gather_epi32(reinterpret_cast<const int *>(voxels), index, 2);
}
/** GatherPairs in the lanes of `m`, zero in the others (which read nothing). */
TFAD_PACKET_TARGET inline Ints GatherPairs(Mask m, const std::int16_t * voxels, Ints index)
{
  return _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), reinterpret_cast<const int *>(voxels), index,
                                     _mm256_castps_si256(m), 2);
}
TFAD_PACKET_TARGET inline float MinOfLanes(Floats v)
{
  v = _mm256_min_ps(v, _mm256_permute2f128_ps(v, v, 1));
  v = _mm256_min_ps(v, _mm256_shuffle_ps(v, v, _MM_SHUFFLE(1, 0, 3, 2)));
  v = _mm256_min_ps(v, _mm256_shuffle_ps(v, v, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm256_cvtss_f32(v);
}
// clang-format on

} // namespace tfad::avx2

#endif
