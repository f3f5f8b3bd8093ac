#ifndef tfadPacketLanesAvx512_h
#define tfadPacketLanesAvx512_h
// Sixteen float or int32 lanes in AVX-512 registers: the operations of tfadPacketLanesAvx2.h,
// with masks in mask registers.
// GCC 12 warns of the undefined vectors its own AVX-512 intrinsics start from (GCC bug 105593);
// the same march compiled for AVX2 keeps these warnings.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

#include <cstdint>

#define TFAD_PACKET_LANES avx512
#define TFAD_PACKET_TARGET __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")))

namespace tfad::avx512
{
using Floats = __m512;
using Ints = __m512i;
/** A lane mask; a type of its own, as __mmask16 is an integer. */
struct Mask
{
  __mmask16 bits;
};
constexpr int      kLanes = 16;
constexpr unsigned kAllLanes = (1u << kLanes) - 1;

// clang-format off
TFAD_PACKET_TARGET inline Floats Set(float v) { return _mm512_set1_ps(v); }
TFAD_PACKET_TARGET inline Ints   SetInts(int v) { return _mm512_set1_epi32(v); }
TFAD_PACKET_TARGET inline Floats Zero() { return _mm512_setzero_ps(); }
TFAD_PACKET_TARGET inline Ints   ZeroInts() { return _mm512_setzero_si512(); }
TFAD_PACKET_TARGET inline Floats Load(const float * p) { return _mm512_load_ps(p); }
TFAD_PACKET_TARGET inline Ints   LoadInts(const int * p) { return _mm512_load_si512(p); }
TFAD_PACKET_TARGET inline void   Store(Floats v, float * p) { _mm512_store_ps(p, v); }
TFAD_PACKET_TARGET inline void   Store(Ints v, int * p) { _mm512_store_si512(p, v); }

TFAD_PACKET_TARGET inline Floats Add(Floats a, Floats b) { return _mm512_add_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Sub(Floats a, Floats b) { return _mm512_sub_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Mul(Floats a, Floats b) { return _mm512_mul_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Div(Floats a, Floats b) { return _mm512_div_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Min(Floats a, Floats b) { return _mm512_min_ps(a, b); }
TFAD_PACKET_TARGET inline Floats Max(Floats a, Floats b) { return _mm512_max_ps(a, b); }
TFAD_PACKET_TARGET inline Floats MulAdd(Floats a, Floats b, Floats c) { return _mm512_fmadd_ps(a, b, c); }
TFAD_PACKET_TARGET inline Floats NegMulAdd(Floats a, Floats b, Floats c) { return _mm512_fnmadd_ps(a, b, c); }
TFAD_PACKET_TARGET inline Floats Sqrt(Floats a) { return _mm512_sqrt_ps(a); }
TFAD_PACKET_TARGET inline Floats Abs(Floats a) { return _mm512_abs_ps(a); }
TFAD_PACKET_TARGET inline Floats Round(Floats a) { return _mm512_roundscale_ps(a, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
TFAD_PACKET_TARGET inline Floats Ceil(Floats a) { return _mm512_roundscale_ps(a, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC); }

TFAD_PACKET_TARGET inline Ints Add(Ints a, Ints b) { return _mm512_add_epi32(a, b); }
TFAD_PACKET_TARGET inline Ints Sub(Ints a, Ints b) { return _mm512_sub_epi32(a, b); }
TFAD_PACKET_TARGET inline Ints Mul(Ints a, Ints b) { return _mm512_mullo_epi32(a, b); }
TFAD_PACKET_TARGET inline Ints Min(Ints a, Ints b) { return _mm512_min_epi32(a, b); }
TFAD_PACKET_TARGET inline Ints Max(Ints a, Ints b) { return _mm512_max_epi32(a, b); }
template <int n> TFAD_PACKET_TARGET inline Ints ShiftLeft(Ints a) { return _mm512_slli_epi32(a, n); }
template <int n> TFAD_PACKET_TARGET inline Ints ShiftRight(Ints a) { return _mm512_srli_epi32(a, n); }
template <int n> TFAD_PACKET_TARGET inline Ints ShiftRightArithmetic(Ints a) { return _mm512_srai_epi32(a, n); }

TFAD_PACKET_TARGET inline Floats ToFloats(Ints a) { return _mm512_cvtepi32_ps(a); }
TFAD_PACKET_TARGET inline Ints   Truncate(Floats a) { return _mm512_cvttps_epi32(a); }
TFAD_PACKET_TARGET inline Ints   RoundToInts(Floats a) { return _mm512_cvtps_epi32(a); }
TFAD_PACKET_TARGET inline Floats BitsAsFloats(Ints a) { return _mm512_castsi512_ps(a); }

TFAD_PACKET_TARGET inline Mask Lt(Floats a, Floats b) { return { _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ) }; }
TFAD_PACKET_TARGET inline Mask Le(Floats a, Floats b) { return { _mm512_cmp_ps_mask(a, b, _CMP_LE_OQ) }; }
TFAD_PACKET_TARGET inline Mask Gt(Floats a, Floats b) { return { _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ) }; }
TFAD_PACKET_TARGET inline Mask Ge(Floats a, Floats b) { return { _mm512_cmp_ps_mask(a, b, _CMP_GE_OQ) }; }
TFAD_PACKET_TARGET inline Mask Eq(Floats a, Floats b) { return { _mm512_cmp_ps_mask(a, b, _CMP_EQ_OQ) }; }
TFAD_PACKET_TARGET inline Mask Eq(Ints a, Ints b) { return { _mm512_cmpeq_epi32_mask(a, b) }; }
TFAD_PACKET_TARGET inline Mask Gt(Ints a, Ints b) { return { _mm512_cmpgt_epi32_mask(a, b) }; }
TFAD_PACKET_TARGET inline Mask NonZero(Ints a) { return { _mm512_test_epi32_mask(a, a) }; }
TFAD_PACKET_TARGET inline Mask AllTrue() { return { __mmask16(kAllLanes) }; }
TFAD_PACKET_TARGET inline Mask NoneTrue() { return { 0 }; }

TFAD_PACKET_TARGET inline Mask     And(Mask a, Mask b) { return { __mmask16(a.bits & b.bits) }; }
TFAD_PACKET_TARGET inline Mask     Or(Mask a, Mask b) { return { __mmask16(a.bits | b.bits) }; }
TFAD_PACKET_TARGET inline Mask     AndNot(Mask a, Mask b) { return { __mmask16(~a.bits & b.bits) }; }
TFAD_PACKET_TARGET inline unsigned Bits(Mask m) { return m.bits; }
TFAD_PACKET_TARGET inline unsigned Count(Mask m) { return unsigned(__builtin_popcount(m.bits)); }
/** The mask whose lane n is bit n. */
TFAD_PACKET_TARGET inline Mask FromBits(unsigned bits) { return { __mmask16(bits) }; }
TFAD_PACKET_TARGET inline Floats   IfThenElse(Mask m, Floats yes, Floats no) { return _mm512_mask_blend_ps(m.bits, no, yes); }
TFAD_PACKET_TARGET inline Ints     IfThenElse(Mask m, Ints yes, Ints no) { return _mm512_mask_blend_epi32(m.bits, no, yes); }
TFAD_PACKET_TARGET inline Floats   IfThenElseZero(Mask m, Floats yes) { return _mm512_maskz_mov_ps(m.bits, yes); }
TFAD_PACKET_TARGET inline Ints     IfThenElseZero(Mask m, Ints yes) { return _mm512_maskz_mov_epi32(m.bits, yes); }

TFAD_PACKET_TARGET inline Floats Gather(const float * base, Ints index) { return _mm512_i32gather_ps(index, base, 4); }
TFAD_PACKET_TARGET inline Ints   Gather(const int * base, Ints index) { return _mm512_i32gather_epi32(index, base, 4); }
TFAD_PACKET_TARGET inline Ints GatherPairs(const std::int16_t * voxels, Ints index)
{
  return _mm512_i32gather_epi32(index, voxels, 2);
}
TFAD_PACKET_TARGET inline Ints GatherPairs(Mask m, const std::int16_t * voxels, Ints index)
{
  return _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), m.bits, index, voxels, 2);
}
TFAD_PACKET_TARGET inline float MinOfLanes(Floats v) { return _mm512_reduce_min_ps(v); }
// clang-format on

} // namespace tfad::avx512

#endif
