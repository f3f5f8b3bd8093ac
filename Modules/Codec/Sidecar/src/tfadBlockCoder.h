#ifndef tfadBlockCoder_h
#define tfadBlockCoder_h

// The block coder: rANS tables and the coding of a block's segments (private to the codec).

#include "tfadCodecError.h"
#include "tfadCoefficientCoder.h"
#include "tfadRefinementLanes.h"
#include "tfadSegments.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tfad
{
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
  /** The same tables as slot entries, for the refinements decoded side by side. */
  const rans::SlotTable * SlotTables(std::size_t segment) const
  {
    return m_SlotTables.data() + segment * coefficients::kContexts;
  }

  /** Table section bytes before deflation: every table's frequencies as u16 (no CRC). */
  std::vector<std::uint8_t> Serialize() const;
  static CodeBook           Parse(const std::uint8_t * bytes, std::size_t size, const std::string & file);

private:
  std::vector<std::vector<std::uint16_t>> m_Frequencies;
  std::vector<rans::FrequencyTable>       m_Tables; ///< segment 0's table repeated kContexts times, then the rest
  std::vector<rans::SlotTable>            m_SlotTables; ///< m_Tables' slot entries
};

/** Symbol histograms of every segment. */
using SegmentHistograms = std::array<coefficients::ContextHistograms, kSegmentCount>;

/** The coding order of a part with each coefficient's causal neighbours in its subband. */
const std::vector<coefficients::ScanEntry> & PartCodingScan(std::size_t part);
/** The row length of the part's coding scan if it is a row scan (coefficients::IsRowScan): the
 *  subband side for L8 and L16; else 1. */
std::size_t PartCodingRowLength(std::size_t part);

/** True if every coefficient of the part is zero (the part is then stored as nothing). */
bool PartIsZero(const BlockCoefficients & block, std::size_t part);

/** Level-dependent uniform quantisation of the detail parts (steps[part], 1 = exact). */
void Quantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps);
/** Midpoint reconstruction of quantised detail parts up to `lastPart`; false, for corrupt data,
 *  if a coefficient would leave the coder's range. */
bool Dequantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps, std::size_t lastPart);

/** \brief The stored values of a block at a read state, from its quantised coefficients at L16
 *  exact (as DecodeSegments gives them): the state's precision applied, dequantised, inverse
 *  transformed and clamped. Reads only the coefficients up to the state's level. False, for
 *  corrupt data, if Dequantize fails (`out` is then written all the same). */
bool ReconstructState(const BlockCoefficients & quantized, const std::array<std::uint16_t, kReadLevelCount> & steps,
                      const LayerShifts & shifts, BlockState state, std::int16_t * out);

/** Adds the symbols of a block's segments to the histograms (quantised coefficients in). */
void CountBlock(const BlockCoefficients & block, const LayerShifts & shifts, SegmentHistograms & histograms);

/** \brief Codes a block's segments, appending each non-empty one as [rANS stream][CRC-32C of it,
 *  continuing from `binding` (sidecar::Binding)] to `out`; lengths[s] gets the stored bytes of
 *  segment s (0: empty, nothing stored). */
void EncodeBlock(const BlockCoefficients & block, const LayerShifts & shifts, const CodeBook & book,
                 std::uint32_t binding, std::vector<std::uint8_t> & out,
                 std::array<std::uint16_t, kSegmentCount> & lengths);

/** What is wrong with a stored segment: its error code and a few words; no words, nothing. */
struct PartProblem
{
  CodecErrorCode code = CodecErrorCode::Corrupt;
  std::string    text;
};

/** A block's stored segments in kSegments order: segments[s] points at segment s's stored bytes,
 *  lengths[s] long (0: nothing stored). */
struct StoredSegments
{
  std::array<const std::uint8_t *, kSegmentCount> segments{};
  std::array<std::uint32_t, kSegmentCount>        lengths{};
};

/** \brief Decodes the segments a block at (level, precision) reads (unread ones are ignored)
 *  into quantised coefficients at full scale: layers undone to the midpoint of what is left.
 *  Each segment's CRC continues from `binding`, as EncodeBlock wrote it. */
PartProblem DecodeSegments(const StoredSegments & stored, Level level, std::size_t precision, const LayerShifts & shifts,
                           const CodeBook & book, std::uint32_t binding, BlockCoefficients & block,
                           std::size_t * failedSegment);

/** What DecodeSegments gives for a block. */
struct SegmentsDecoded
{
  PartProblem problem;
  std::size_t failedSegment = 0;
  bool        inverted = false; ///< its samples went to its SampleDestinations; not in the block
};
/** \brief Where DecodeSegmentsSideBySide may write blocks as samples: block k, inverse transformed
 *  (Inverse53) and clamped to int16, to blocks[k], in a volume of these strides. Only for a file
 *  whose quantisation steps are all 1 (nothing to dequantise). */
struct SampleDestinations
{
  const coefficients::LaneDestination * blocks;
  std::size_t                           rowStride, planeStride;
};
/** \brief DecodeSegments for `count` (up to coefficients::kLanes) blocks at one (level, precision):
 *  the same coefficients and problems, block by block, but the refinement layers of all of them
 *  decoded side by side, one block a vector lane (coefficients::DecodeRefinementLanes), where
 *  the processor has the lanes. Given `samples`, the blocks decoded in the lanes at the exact
 *  precision are also inverse transformed there (wavelet::Inverse53SideBySide) and go straight to
 *  their destinations (`inverted`). */
void DecodeSegmentsSideBySide(const StoredSegments * stored, std::size_t count, Level level, std::size_t precision,
                              const LayerShifts & shifts, const CodeBook & book, std::uint32_t binding,
                              const SampleDestinations * samples, BlockCoefficients * blocks,
                              SegmentsDecoded * results);

} // namespace tfad

#endif
