#include "tfadRefinementLanes.h"

#include <algorithm>
#include <limits>

#if defined(__x86_64__)
#  include <immintrin.h>
#endif

namespace tfad::coefficients
{
#if defined(__x86_64__)
namespace
{
#  define TFAD_LANES_TARGET __attribute__((target("avx512f,avx512cd")))

constexpr std::size_t kVectorLanes = 16; ///< int32 lanes of a vector; kLanes is two vectors
constexpr std::size_t kSide = 16;        ///< of a block: position (z * kSide + y) * kSide + x

/** The lanes' rANS decoders: state, next and end as byte offsets from a common base. */
struct LaneDecoders
{
  const std::uint8_t * base = nullptr;
  alignas(64) std::uint32_t state[kLanes] = {};
  alignas(64) std::int32_t next[kLanes] = {};
  alignas(64) std::int32_t end[kLanes] = {};
  std::uint32_t active = 0; ///< lanes with a stream
  std::uint32_t failed = 0; ///< lanes whose stream cannot be valid (as rans::Decoder would find)
};

LaneDecoders
OpenLanes(const LaneStream * streams, std::size_t count)
{
  LaneDecoders   lanes;
  std::uintptr_t low = std::numeric_limits<std::uintptr_t>::max(), high = 0;
  for (std::size_t k = 0; k < count; ++k)
  {
    if (streams[k].size != 0)
    {
      low = std::min(low, reinterpret_cast<std::uintptr_t>(streams[k].bytes));
      high = std::max(high, reinterpret_cast<std::uintptr_t>(streams[k].bytes) + streams[k].size);
    }
  }
  lanes.base = reinterpret_cast<const std::uint8_t *>(low);
  const bool near = high - low <= std::uintptr_t(std::numeric_limits<std::int32_t>::max()); // offsets fit the lanes
  for (std::size_t k = 0; k < count; ++k)
  {
    const LaneStream & stream = streams[k];
    if (stream.size == 0)
    {
      continue;
    }
    lanes.active |= std::uint32_t(1) << k;
    // rans::Decoder: the state is the first two words; an odd size or no state is invalid.
    if (!near || stream.size < 4 || (stream.size & 1) != 0)
    {
      lanes.failed |= std::uint32_t(1) << k;
      continue;
    }
    const std::uint8_t * b = stream.bytes;
    lanes.state[k] = (std::uint32_t(b[0] | (b[1] << 8)) << 16) | std::uint32_t(b[2] | (b[3] << 8));
    lanes.next[k] = static_cast<std::int32_t>(b + 4 - lanes.base);
    lanes.end[k] = static_cast<std::int32_t>(b + stream.size - lanes.base);
  }
  return lanes;
}

/** |v| of a vector's lanes at a position (|v| < 2^23 for the coder's coefficients). */
TFAD_LANES_TARGET inline __m512i
LoadMagnitude(const std::int32_t * lanes, std::uint16_t position)
{
  return _mm512_abs_epi32(_mm512_loadu_si512(lanes + LaneIndex(position, 0)));
}

/** Each lane's table offset of the coefficient's context (Context, lane by lane). */
TFAD_LANES_TARGET inline __m512i
ContextTableOffsets(const std::int32_t * lanes, const ScanEntry & entry)
{
  const __m512i near = _mm512_add_epi32(LoadMagnitude(lanes, entry.up), LoadMagnitude(lanes, entry.back));
  const __m512i far = _mm512_add_epi32(_mm512_add_epi32(LoadMagnitude(lanes, entry.upLeft), LoadMagnitude(lanes, entry.upRight)),
                                       LoadMagnitude(lanes, entry.parent));
  const __m512i sum = _mm512_add_epi32(_mm512_slli_epi32(near, 1), far);
  const __m512i length = _mm512_sub_epi32(_mm512_set1_epi32(32), _mm512_lzcnt_epi32(sum));
  const __m512i context = _mm512_add_epi32(_mm512_min_epu32(length, _mm512_set1_epi32(kMagnitudeContexts - 1)),
                                           _mm512_set1_epi32(entry.contextBase));
  return _mm512_mullo_epi32(context, _mm512_set1_epi32(sizeof(rans::SlotTable)));
}

/** What every step of a layer uses. */
struct LayerConstants
{
  const rans::SlotTable * tables;
  const std::uint8_t *         base; ///< of the lanes' streams
  __m128i                      shift;      ///< the layer's bits
  __m512i                      lowBits;    ///< (1 << bits) - 1: the raw bits' mask, the largest new magnitude
  __m512i                      rangeLimit; ///< kLimit >> bits: a coefficient must stay below it
};

/** A vector of lanes' rANS chains through a layer. */
struct Chain
{
  __m512i   state, next, end;
  __mmask16 active, bad, overrun;
};

/** Coefficient `entry` of a layer in a vector of lanes (`lanes`: the first of them). */
TFAD_LANES_TARGET inline void
Step(Chain & chain, const ScanEntry & entry, const LayerConstants & layer, std::int32_t * lanes)
{
  const __m512i   zero = _mm512_setzero_si512(), two = _mm512_set1_epi32(2);
  std::int32_t *  at = lanes + LaneIndex(entry.position, 0);
  const __m512i   coarse = _mm512_loadu_si512(at);
  const __mmask16 nonZero = _mm512_test_epi32_mask(coarse, coarse);
  const __mmask16 symbolic = chain.active & ~nonZero, raw = chain.active & nonZero;
  // Still zero: a table symbol in the context's table (rans::Decoder::Symbol), one slot entry.
  using rans::SlotTable;
  const __m512i slot = _mm512_and_si512(chain.state, _mm512_set1_epi32(rans::kScale - 1));
  const __m512i entryAt = _mm512_add_epi32(_mm512_add_epi32(ContextTableOffsets(lanes, entry), _mm512_slli_epi32(slot, 2)),
                                           _mm512_set1_epi32(int(SlotTable::EntriesOffset())));
  const __m512i coding = _mm512_mask_i32gather_epi32(zero, symbolic, entryAt, layer.tables, 1);
  const __m512i fresh = _mm512_sub_epi32(_mm512_srli_epi32(coding, SlotTable::kSymbolShift), _mm512_set1_epi32(kDirectMagnitude));
  chain.bad |= _mm512_mask_cmpgt_epi32_mask(symbolic, _mm512_abs_epi32(fresh), layer.lowBits);
  const __m512i frequency = _mm512_and_si512(coding, _mm512_set1_epi32(SlotTable::kFrequencyMask));
  const __m512i offset =
    _mm512_and_si512(_mm512_srli_epi32(coding, SlotTable::kOffsetShift), _mm512_set1_epi32(SlotTable::kOffsetMask));
  const __m512i scaled = _mm512_mullo_epi32(frequency, _mm512_srli_epi32(chain.state, rans::kScaleBits));
  chain.state = _mm512_mask_add_epi32(chain.state, symbolic, scaled, offset);
  // Already non-zero: its new bits, raw (rans::Decoder::Bits); without a stream, none (Rescale).
  const __m512i magnitude = _mm512_abs_epi32(coarse);
  chain.bad |= _mm512_mask_cmpge_epu32_mask(nonZero, magnitude, layer.rangeLimit);
  const __m512i refined =
    _mm512_add_epi32(_mm512_sll_epi32(magnitude, layer.shift), _mm512_maskz_and_epi32(raw, chain.state, layer.lowBits));
  chain.state = _mm512_mask_srl_epi32(chain.state, raw, chain.state, layer.shift);
  const __m512i signedRefined = _mm512_mask_sub_epi32(refined, _mm512_cmplt_epi32_mask(coarse, zero), zero, refined);
  _mm512_storeu_si512(at, _mm512_mask_mov_epi32(_mm512_maskz_mov_epi32(symbolic, fresh), nonZero, signedRefined));
  // Renormalisation (rans::Decoder::Renormalize): a word where the state fell below kLow.
  const __mmask16 needs = _mm512_mask_cmplt_epu32_mask(chain.active, chain.state, _mm512_set1_epi32(int(rans::kLow)));
  const __mmask16 reads = _mm512_mask_cmplt_epi32_mask(needs, chain.next, chain.end);
  chain.overrun |= needs & ~reads;
  const __m512i wordAt = _mm512_sub_epi32(chain.next, two); // the word is the top half
  const __m512i word = _mm512_srli_epi32(_mm512_mask_i32gather_epi32(zero, reads, wordAt, layer.base, 1), 16);
  chain.state = _mm512_mask_or_epi32(chain.state, needs, _mm512_slli_epi32(chain.state, 16), word);
  chain.next = _mm512_mask_add_epi32(chain.next, reads, chain.next, two);
}

/** The layer through `Vectors` vectors of lanes (vectors[0..]), their chains side by side;
 *  returns the lanes that fail. */
template <std::size_t Vectors>
TFAD_LANES_TARGET std::uint32_t
DecodeLanes(const LaneDecoders & lanes, const std::size_t * vectors, const LayerConstants & layer,
            const Refinement & refinement, std::int32_t * blocks)
{
  const std::uint32_t live = lanes.active & ~lanes.failed;
  Chain               chains[Vectors];
  for (std::size_t v = 0; v < Vectors; ++v)
  {
    const std::size_t first = vectors[v] * kVectorLanes;
    const __m512i     next = _mm512_load_si512(lanes.next + first), end = _mm512_load_si512(lanes.end + first);
    chains[v] = { _mm512_load_si512(lanes.state + first), next, end, static_cast<__mmask16>(live >> first), 0, 0 };
  }
  for (std::size_t i = 0; i < refinement.count; ++i)
  {
    for (std::size_t v = 0; v < Vectors; ++v)
    {
      Step(chains[v], refinement.scan[i], layer, blocks + vectors[v] * kVectorLanes);
    }
  }
  std::uint32_t failed = 0;
  for (std::size_t v = 0; v < Vectors; ++v)
  {
    // rans::Decoder::Finished: the stream consumed exactly, the state back at its start.
    const Chain &   chain = chains[v];
    const __mmask16 finished = _mm512_cmpeq_epi32_mask(chain.next, chain.end) &
                               _mm512_cmpeq_epi32_mask(chain.state, _mm512_set1_epi32(int(rans::kLow)));
    failed |= std::uint32_t(chain.bad | chain.overrun | (chain.active & ~finished)) << (vectors[v] * kVectorLanes);
  }
  return failed;
}

/** A vector of lanes none of which has a stream: each lane as Rescale; returns the lanes that fail. */
TFAD_LANES_TARGET __mmask16
RescaleLanes(const LayerConstants & layer, const Refinement & refinement, std::int32_t * lanes)
{
  __mmask16 bad = 0;
  for (std::size_t i = 0; i < refinement.count; ++i)
  {
    std::int32_t * at = lanes + LaneIndex(refinement.scan[i].position, 0);
    const __m512i  value = _mm512_loadu_si512(at);
    bad |= _mm512_cmpge_epu32_mask(_mm512_abs_epi32(value), layer.rangeLimit);
    _mm512_storeu_si512(at, _mm512_sll_epi32(value, layer.shift));
  }
  return bad;
}

TFAD_LANES_TARGET std::uint32_t
DecodeLayer(const LaneDecoders & lanes, std::size_t count, const rans::SlotTable * tables,
            const Refinement & refinement, std::int32_t * blocks)
{
  const unsigned       bits = refinement.from - refinement.to;
  const LayerConstants layer{ tables, lanes.base, _mm_cvtsi32_si128(int(bits)), _mm512_set1_epi32((1 << bits) - 1),
                              _mm512_set1_epi32(kLimit >> bits) };
  // A vector without a stream (air, smooth blocks) only rescales; with two that have streams,
  // the second's chains hide the first's gathers (each step waits on three in a row).
  std::uint32_t failed = lanes.failed;
  std::size_t   withStreams[kLanes / kVectorLanes], streaming = 0;
  for (std::size_t v = 0; v * kVectorLanes < count; ++v)
  {
    if ((lanes.active >> (v * kVectorLanes) & 0xFFFF) != 0)
    {
      withStreams[streaming++] = v;
    }
    else
    {
      failed |= std::uint32_t(RescaleLanes(layer, refinement, blocks + v * kVectorLanes)) << (v * kVectorLanes);
    }
  }
  if (streaming == 2)
  {
    failed |= DecodeLanes<2>(lanes, withStreams, layer, refinement, blocks);
  }
  else if (streaming == 1)
  {
    failed |= DecodeLanes<1>(lanes, withStreams, layer, refinement, blocks);
  }
  return failed;
}

/** rows[0..15] transposed in place (16 x 16 int32): four stages, stage j swapping bit j of the
 *  row with bit j of the column. */
TFAD_LANES_TARGET inline void
Transpose(__m512i * rows)
{
  for (int bit = 1; bit < 16; bit <<= 1)
  {
    alignas(64) std::int32_t keep[16], swap[16];
    for (int c = 0; c < 16; ++c)
    {
      keep[c] = (c & bit) == 0 ? c : 16 + (c ^ bit);
      swap[c] = (c & bit) == 0 ? (c ^ bit) : 16 + c;
    }
    const __m512i toLow = _mm512_load_si512(keep), toHigh = _mm512_load_si512(swap);
    for (int r = 0; r < 16; ++r)
    {
      if ((r & bit) == 0)
      {
        const __m512i low = rows[r], high = rows[r | bit];
        rows[r] = _mm512_permutex2var_epi32(low, toLow, high);
        rows[r | bit] = _mm512_permutex2var_epi32(low, toHigh, high);
      }
    }
  }
}

TFAD_LANES_TARGET void
ToLanesAvx512(const std::int32_t * const * blocks, std::size_t count, std::int32_t * lanes)
{
  for (std::size_t v = 0; v * kVectorLanes < count; ++v)
  {
    for (std::size_t n = 0; n < kNoNeighbour; n += kVectorLanes)
    {
      __m512i rows[kVectorLanes];
      for (std::size_t k = 0; k < kVectorLanes; ++k)
      {
        const std::size_t block = v * kVectorLanes + k;
        rows[k] = block < count ? _mm512_loadu_si512(blocks[block] + n) : _mm512_setzero_si512();
      }
      Transpose(rows);
      for (std::size_t i = 0; i < kVectorLanes; ++i)
      {
        _mm512_storeu_si512(lanes + LaneIndex(n + i, v * kVectorLanes), rows[i]);
      }
    }
    _mm512_storeu_si512(lanes + LaneIndex(kNoNeighbour, v * kVectorLanes), _mm512_setzero_si512());
  }
}

/** The lanes in `which` out of a lane block set, 16 positions of 16 lanes at a time:
 *  store(lane, first position, its 16 values) for each. */
template <typename Store>
TFAD_LANES_TARGET void
FromLanesBy(const std::int32_t * lanes, std::uint32_t which, const Store & store)
{
  for (std::size_t v = 0; v < kLanes / kVectorLanes; ++v)
  {
    if ((which >> (v * kVectorLanes) & 0xFFFF) == 0)
    {
      continue;
    }
    for (std::size_t n = 0; n < kNoNeighbour; n += kVectorLanes)
    {
      __m512i rows[kVectorLanes];
      for (std::size_t i = 0; i < kVectorLanes; ++i)
      {
        rows[i] = _mm512_loadu_si512(lanes + LaneIndex(n + i, v * kVectorLanes));
      }
      Transpose(rows);
      for (std::size_t k = 0; k < kVectorLanes; ++k)
      {
        if (which >> (v * kVectorLanes + k) & 1)
        {
          store(v * kVectorLanes + k, n, rows[k]);
        }
      }
    }
  }
}

struct StoreToBlocks
{
  std::int32_t * const * blocks;
  TFAD_LANES_TARGET void operator()(std::size_t lane, std::size_t n, __m512i values) const
  {
    _mm512_storeu_si512(blocks[lane] + n, values);
  }
};

/** A block's row of 16 positions (x = 0..15 at y, z) into its destination, if the row lies in it. */
struct StoreClamped
{
  const LaneDestination * destinations;
  std::size_t             rowStride, planeStride;
  TFAD_LANES_TARGET void  operator()(std::size_t lane, std::size_t n, __m512i values) const
  {
    const LaneDestination & to = destinations[lane];
    const std::size_t       y = n / kSide % kSide, z = n / (kSide * kSide);
    if (y >= to.rows || z >= to.planes)
    {
      return;
    }
    std::int16_t * row = to.origin + z * planeStride + y * rowStride;
    if (to.columns == kSide) // the saturating pack to a register and a plain store: the masked
    {                        // store form of vpmovsdw is several times slower on AMD Zen
      _mm256_storeu_si256(reinterpret_cast<__m256i *>(row), _mm512_cvtsepi32_epi16(values));
    }
    else
    {
      _mm512_mask_cvtsepi32_storeu_epi16(row, static_cast<__mmask16>((std::uint32_t(1) << to.columns) - 1), values);
    }
  }
};

TFAD_LANES_TARGET void
FromLanesAvx512(const std::int32_t * lanes, std::uint32_t which, std::int32_t * const * blocks)
{
  FromLanesBy(lanes, which, StoreToBlocks{ blocks });
}

TFAD_LANES_TARGET void
FromLanesClampedAvx512(const std::int32_t * lanes, std::uint32_t which, const LaneDestination * destinations,
                       std::size_t rowStride, std::size_t planeStride)
{
  FromLanesBy(lanes, which, StoreClamped{ destinations, rowStride, planeStride });
}
} // namespace

bool
RefinementLanesAvailable()
{
  static const bool available = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd");
  return available;
}

void
ToLanes(const std::int32_t * const * blocks, std::size_t count, std::int32_t * lanes)
{
  ToLanesAvx512(blocks, count, lanes);
}

void
FromLanes(const std::int32_t * lanes, std::uint32_t which, std::int32_t * const * blocks)
{
  FromLanesAvx512(lanes, which, blocks);
}

void
FromLanesClamped(const std::int32_t * lanes, std::uint32_t which, const LaneDestination * destinations,
                 std::size_t rowStride, std::size_t planeStride)
{
  FromLanesClampedAvx512(lanes, which, destinations, rowStride, planeStride);
}

std::uint32_t
DecodeRefinementLanes(const LaneStream * streams, std::size_t count, const rans::SlotTable * tables,
                      const Refinement & layer, std::int32_t * blocks)
{
  const LaneDecoders lanes = OpenLanes(streams, count);
  if (layer.from <= layer.to)
  {
    return lanes.active; // no bits to add: a stored stream is invalid
  }
  return DecodeLayer(lanes, count, tables, layer, blocks);
}
#else
bool
RefinementLanesAvailable()
{
  return false;
}

void
ToLanes(const std::int32_t * const *, std::size_t, std::int32_t *)
{}

void
FromLanes(const std::int32_t *, std::uint32_t, std::int32_t * const *)
{}

void
FromLanesClamped(const std::int32_t *, std::uint32_t, const LaneDestination *, std::size_t, std::size_t)
{}

std::uint32_t
DecodeRefinementLanes(const LaneStream *, std::size_t, const rans::SlotTable *, const Refinement &, std::int32_t *)
{
  return ~std::uint32_t(0);
}
#endif

} // namespace tfad::coefficients
