#ifndef tfadBlockCoder_h
#define tfadBlockCoder_h

#include "tfadCodecError.h"
#include "tfadCoefficientCoder.h"
#include "tfadLifting53.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tfad
{
/** Coefficient buffer of one block: 16^3 values plus the always-zero neighbour slot. */
using BlockCoefficients = std::array<std::int32_t, kBlockVoxels + 1>;

/** \brief One stored piece of a block: a part (0..4, L1..L16) at a precision layer.
 *
 * Layer 0 of L8 and L16 is coarse, layers 1.. refine it; L1, L2 and L4 have layer 0 only.
 * A block stores its segments in the order of kSegments, which is also the decoding order:
 * every coarse part first, then layer by layer. So the contexts of a segment never depend on
 * which later segments a reader takes, and a block at (L16, precision p) is one prefix.
 */
struct Segment
{
  std::size_t part;
  std::size_t layer;
};
constexpr std::size_t                        kSegmentCount = 3 + 2 * kPrecisionCount;
constexpr std::array<Segment, kSegmentCount> kSegments{ { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 }, { 4, 0 },
                                                          { 3, 1 }, { 4, 1 }, { 3, 2 }, { 4, 2 } } };
/** True for the parts that have precision layers (L8 and L16). */
constexpr bool IsLayered(std::size_t part) { return part >= 3; }
/** True if a block read at (level, precision) reads the segment. */
constexpr bool
Reads(const Segment & segment, Level level, std::size_t precision)
{
  return segment.part < PartCount(level) && segment.layer <= precision;
}

/** \brief The shift (low bits dropped) of L8's and L16's coefficients after each layer:
 *  [0] for L8, [1] for L16, [.][layer]; non-increasing, ending at 0, steps of at most
 *  coefficients::kMaxRefinementBits. All zero: no layers (everything in the coarse one). */
using LayerShifts = std::array<std::array<std::uint8_t, kPrecisionCount>, 2>;
/** The writer's default: precision 0 reads L8's and L16's details at steps 32 and 64, precision 1
 *  at 4 and 8 (measured against 3,1,0 / 4,2,0 on real CT, docs/Lod.md). */
constexpr LayerShifts kDefaultLayerShifts{ { { 5, 2, 0 }, { 6, 3, 0 } } };
constexpr LayerShifts kNoLayerShifts{};
/** The shift of a part after a layer; 0 for the parts without layers. */
inline unsigned
ShiftAfter(const LayerShifts & shifts, std::size_t part, std::size_t layer)
{
  return IsLayered(part) ? shifts[part - 3][layer] : 0u;
}
/** A coefficient held at a layer's shift put back at full scale: the midpoint of the bits left
 *  out, 0 staying 0 (the dead-zone quantiser of WQ with step 2^shift). */
inline std::int32_t
FromLayer(std::int32_t v, unsigned shift)
{
  // Without branches on the sign (random for noise): +middle, -middle or 0 by masks.
  const std::int32_t middle = ((std::int32_t(1) << shift) - 1) / 2;
  const std::int32_t sign = v >> 31; // 0 or -1
  return v * (std::int32_t(1) << shift) + (((middle ^ sign) - sign) & -std::int32_t(v != 0));
}

/** Empty if the shifts are valid, else what is wrong. */
std::string CheckLayerShifts(const LayerShifts & shifts);

/** \brief The rANS tables of a file: one for the L1 segment, kContexts for every other segment. */
class CodeBook
{
public:
  static constexpr std::size_t kTableCount = 1 + (kSegmentCount - 1) * coefficients::kContexts;

  CodeBook() = default;
  /** frequencies[Index(segment, context)]; throws CodecError ("tables") unless each is a valid table. */
  explicit CodeBook(std::vector<std::vector<std::uint16_t>> frequencies, const std::string & file = "");

  static std::size_t Index(std::size_t segment, unsigned context)
  {
    return segment == 0 ? 0 : 1 + (segment - 1) * coefficients::kContexts + context;
  }
  /** The kContexts tables of a segment (segment 0: its single table, for every context). */
  const rans::FrequencyTable * Tables(std::size_t segment) const { return m_Tables.data() + segment * coefficients::kContexts; }

  /** Table section bytes before deflation: every table's frequencies as u16 (no CRC). */
  std::vector<std::uint8_t> Serialize() const;
  static CodeBook           Parse(const std::uint8_t * bytes, std::size_t size, const std::string & file);

private:
  std::vector<std::vector<std::uint16_t>> m_Frequencies;
  std::vector<rans::FrequencyTable>       m_Tables; ///< segment 0's table repeated kContexts times, then the rest
};

/** Symbol histograms of every segment. */
using SegmentHistograms = std::array<coefficients::ContextHistograms, kSegmentCount>;

/** The coding order of a part with each coefficient's causal neighbours in its subband. */
const std::vector<coefficients::ScanEntry> & PartCodingScan(std::size_t part);

/** True if every coefficient of the part is zero (the part is then stored as nothing). */
bool PartIsZero(const BlockCoefficients & block, std::size_t part);

/** Level-dependent uniform quantisation of the detail parts (steps[part], 1 = exact). */
void Quantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps);
/** Midpoint reconstruction of quantised detail parts up to `lastPart`; false, for corrupt data,
 *  if a coefficient would leave the coder's range. */
bool Dequantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps, std::size_t lastPart);

/** \brief What a block read at (level, precision) holds, made from its quantised coefficients
 *  held exactly or at a finer precision: L8's and L16's up to the level taken to the
 *  precision's shift, at the midpoint, as DecodeSegments gives them. */
void ApplyPrecision(BlockCoefficients & block, const LayerShifts & shifts, Level level, std::size_t precision);

/** Adds the symbols of a block's segments to the histograms (quantised coefficients in). */
void CountBlock(const BlockCoefficients & block, const LayerShifts & shifts, SegmentHistograms & histograms);

/** \brief Codes a block's segments, appending each non-empty one as [rANS stream][CRC-32C of it]
 *  to `out`; lengths[s] gets the stored bytes of segment s (0: empty, nothing stored). */
void EncodeBlock(const BlockCoefficients & block, const LayerShifts & shifts, const CodeBook & book,
                 std::vector<std::uint8_t> & out, std::array<std::uint16_t, kSegmentCount> & lengths);

/** What is wrong with a stored segment: its error code and a few words; no words, nothing. */
struct PartProblem
{
  CodecErrorCode code = CodecErrorCode::Corrupt;
  std::string    text;
};

/** \brief Decodes the segments a block at (level, precision) reads, given in kSegments order
 *  (segments[s] points at segment s's stored bytes, lengths[s] long; unread ones are ignored),
 *  into quantised coefficients at full scale: layers undone to the midpoint of what is left. */
PartProblem DecodeSegments(const std::array<const std::uint8_t *, kSegmentCount> & segments,
                        const std::array<std::uint32_t, kSegmentCount> & lengths, Level level, std::size_t precision,
                        const LayerShifts & shifts, const CodeBook & book, BlockCoefficients & block,
                        std::size_t * failedSegment);

} // namespace tfad

#endif
