#include "tfadBlockCoder.h"

#include "tfadCodecError.h"
#include "tfadCrc32c.h"
#include "tfadLifting53SideBySide.h"
#include "tfadRefinementLanes.h"

#include <algorithm>
#include <stdexcept>


namespace tfad
{
namespace
{
std::vector<coefficients::ScanEntry>
MakeCodingScan(std::size_t part)
{
  constexpr std::uint16_t              none = coefficients::kNoNeighbour;
  const std::size_t                    k = Side(LevelOfPart(part)) / 2; // subband side; 0 for L1
  std::vector<coefficients::ScanEntry> scan;
  for (std::uint16_t position : wavelet::PartScan(part))
  {
    const std::size_t x = position % kBlockSide, y = (position / kBlockSide) % kBlockSide, z = position / (kBlockSide * kBlockSide);
    if (k == 0)
    {
      scan.push_back({ position, none, none, none, none, none });
      continue;
    }
    // Offsets inside the subband, which starts at 0 or k along each axis.
    const std::size_t lx = x % k, ly = y % k, lz = z % k;
    const auto        at = [](std::size_t xx, std::size_t yy, std::size_t zz) {
      return std::uint16_t(zz * 256 + yy * 16 + xx);
    };
    coefficients::ScanEntry entry{ position, none, none, none, none, none };
    if (ly > 0)
    {
      entry.up = at(x, y - 1, z);
      entry.upLeft = lx > 0 ? at(x - 1, y - 1, z) : none;
      entry.upRight = lx + 1 < k ? at(x + 1, y - 1, z) : none;
    }
    entry.back = lz > 0 ? at(x, y, z - 1) : none;
    const unsigned highAxes = unsigned(x >= k) + unsigned(y >= k) + unsigned(z >= k);
    entry.contextBase = static_cast<std::uint8_t>((highAxes - 1) * coefficients::kMagnitudeContexts);
    if (k >= 2)
    {
      // The same subband one level coarser: origin halves, offsets halve.
      const std::size_t h = k / 2;
      entry.parent = at((x >= k ? h : 0) + lx / 2, (y >= k ? h : 0) + ly / 2, (z >= k ? h : 0) + lz / 2);
    }
    scan.push_back(entry);
  }
  return scan;
}
} // namespace

std::string
CheckLayerShifts(const LayerShifts & shifts)
{
  for (const auto & part : shifts)
  {
    if (part[kExactPrecision] != 0)
    {
      return "the last layer must restore every bit (shift 0)";
    }
    for (std::size_t layer = 1; layer < kPrecisionCount; ++layer)
    {
      if (part[layer] > part[layer - 1] || part[layer - 1] - part[layer] > int(coefficients::kMaxRefinementBits))
      {
        return "each layer must restore 0 to " + std::to_string(coefficients::kMaxRefinementBits) + " bits";
      }
    }
  }
  return {};
}

CodeBook::CodeBook(std::vector<std::vector<std::uint16_t>> frequencies, const std::string & file)
  : m_Frequencies(std::move(frequencies))
{
  if (m_Frequencies.size() != kTableCount)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, "tables", "wrong number of tables");
  }
  for (const auto & table : m_Frequencies)
  {
    if (table.size() != coefficients::kSymbolCount || !rans::FrequencyTable::IsValid(table))
    {
      throw CodecError(CodecErrorCode::Corrupt, file, "tables", "a table's frequencies do not sum to the scale");
    }
  }
  for (std::size_t t = 0; t < kTableCount; ++t)
  {
    for (unsigned copies = (t == 0 ? coefficients::kContexts : 1); copies > 0; --copies)
    {
      m_Tables.emplace_back(m_Frequencies[t], coefficients::kEndOfPart);
    }
  }
  m_SlotTables.reserve(m_Tables.size());
  for (const rans::FrequencyTable & table : m_Tables)
  {
    m_SlotTables.emplace_back(table);
  }
}

std::vector<std::uint8_t>
CodeBook::Serialize() const
{
  std::vector<std::uint8_t> bytes;
  for (const auto & table : m_Frequencies)
  {
    for (std::uint16_t f : table)
    {
      bytes.push_back(static_cast<std::uint8_t>(f));
      bytes.push_back(static_cast<std::uint8_t>(f >> 8));
    }
  }
  return bytes;
}

CodeBook
CodeBook::Parse(const std::uint8_t * bytes, std::size_t size, const std::string & file)
{
  constexpr std::size_t tableBytes = 2 * coefficients::kSymbolCount;
  if (size != kTableCount * tableBytes)
  {
    throw CodecError(CodecErrorCode::Corrupt, file, "tables", "section length does not match the table count");
  }
  std::vector<std::vector<std::uint16_t>> frequencies(kTableCount, std::vector<std::uint16_t>(coefficients::kSymbolCount));
  for (std::size_t t = 0; t < kTableCount; ++t)
  {
    for (std::size_t s = 0; s < coefficients::kSymbolCount; ++s)
    {
      const std::uint8_t * at = bytes + t * tableBytes + 2 * s;
      frequencies[t][s] = static_cast<std::uint16_t>(at[0] | (at[1] << 8));
    }
  }
  return CodeBook(std::move(frequencies), file);
}

const std::vector<coefficients::ScanEntry> &
PartCodingScan(std::size_t part)
{
  static const std::array<std::vector<coefficients::ScanEntry>, kReadLevelCount> scans{
    MakeCodingScan(0), MakeCodingScan(1), MakeCodingScan(2), MakeCodingScan(3), MakeCodingScan(4)
  };
  return scans.at(part);
}

std::size_t
PartCodingRowLength(std::size_t part)
{
  static const std::array<std::size_t, kReadLevelCount> lengths = [] {
    std::array<std::size_t, kReadLevelCount> rowLengths{};
    for (std::size_t p = 0; p < kReadLevelCount; ++p)
    {
      const std::size_t subbandSide = Side(LevelOfPart(p)) / 2;
      const auto &      scan = PartCodingScan(p);
      rowLengths[p] = coefficients::IsRowScan(scan.data(), scan.size(), subbandSide) ? subbandSide : 1;
    }
    return rowLengths;
  }();
  return lengths.at(part);
}

bool
PartIsZero(const BlockCoefficients & block, std::size_t part)
{
  for (std::uint16_t position : wavelet::PartScan(part))
  {
    if (block[position] != 0)
    {
      return false;
    }
  }
  return true;
}

void
Quantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps)
{
  for (std::size_t part = 1; part < kReadLevelCount; ++part)
  {
    const std::int32_t step = steps[part];
    if (step == 1)
    {
      continue;
    }
    for (std::uint16_t position : wavelet::PartScan(part))
    {
      block[position] /= step; // truncation towards zero: a dead zone around 0
    }
  }
}

bool
Dequantize(BlockCoefficients & block, const std::array<std::uint16_t, kReadLevelCount> & steps, std::size_t lastPart)
{
  for (std::size_t part = 1; part <= lastPart; ++part)
  {
    const std::int32_t step = steps[part];
    if (step == 1)
    {
      continue;
    }
    const std::int32_t middle = (step - 1) / 2;
    const std::int32_t largest = coefficients::kLimit / step;
    for (std::uint16_t position : wavelet::PartScan(part))
    {
      const std::int32_t q = block[position];
      if (std::abs(q) > largest)
      {
        return false;
      }
      block[position] = q > 0 ? q * step + middle : q < 0 ? q * step - middle : 0;
    }
  }
  return true;
}

void
ApplyPrecision(BlockCoefficients & block, const LayerShifts & shifts, Level level, std::size_t precision)
{
  for (std::size_t part = 3; part < PartCount(level); ++part)
  {
    const unsigned shift = ShiftAfter(shifts, part, precision);
    if (shift == 0)
    {
      continue; // held exactly: nothing to take away
    }
    ForEachRunOfPart(part, [&](std::size_t first, std::size_t end) {
      for (std::size_t n = first; n < end; ++n)
      {
        block[n] = FromLayer(coefficients::Shifted(block[n], shift), shift);
      }
    });
  }
}

bool
ReconstructState(const BlockCoefficients & quantized, const std::array<std::uint16_t, kReadLevelCount> & steps,
                 const LayerShifts & shifts, BlockState state, std::int16_t * out)
{
  // Only the side^3 corner is copied: nothing after reads beyond it.
  BlockCoefficients coefficients;
  const std::size_t side = Side(state.level);
  for (std::size_t z = 0; z < side; ++z)
    for (std::size_t y = 0; y < side; ++y)
    {
      const std::size_t row = (z * kBlockSide + y) * kBlockSide;
      for (std::size_t x = 0; x < side; ++x) // short rows: a loop, not a call of memmove
      {
        coefficients[row + x] = quantized[row + x];
      }
    }
  ApplyPrecision(coefficients, shifts, state.level, state.precision);
  const bool inRange = Dequantize(coefficients, steps, PartIndex(state.level));
  wavelet::Inverse53(coefficients.data(), state.level);
  for (std::size_t n = 0; n < kBlockVoxels; ++n)
  {
    out[n] = static_cast<std::int16_t>(std::clamp(coefficients[n], -32768, 32767));
  }
  return inRange;
}

namespace
{
/** The refinement that segment s (layer >= 1) makes. */
coefficients::Refinement
RefinementOf(std::size_t s, const LayerShifts & shifts)
{
  const Segment & segment = kSegments[s];
  const auto &    scan = PartCodingScan(segment.part);
  return { scan.data(), scan.size(), ShiftAfter(shifts, segment.part, segment.layer - 1),
           ShiftAfter(shifts, segment.part, segment.layer), PartCodingRowLength(segment.part) };
}

/** \brief The block as the decoder holds it after each precision layer: L8's and L16's
 *  coefficients at that layer's shift, the other parts exact. The last layer restores every bit
 *  (shift 0), so after it the block is `exact`. Throws if a coefficient is beyond the coder's range. */
class LayerStates
{
public:
  LayerStates(const BlockCoefficients & exact, const LayerShifts & shifts)
    : m_Exact(exact)
  {
    for (std::int32_t c : exact)
    {
      if (c >= coefficients::kLimit || c <= -coefficients::kLimit)
      {
        throw std::out_of_range("a wavelet coefficient is beyond the coder's range");
      }
    }
    for (std::size_t layer = 0; layer < kExactPrecision; ++layer)
    {
      m_Coarser[layer][kBlockVoxels] = 0;
      for (std::size_t part = 0; part < kReadLevelCount; ++part) // shift 0 below L8: a copy
      {
        const unsigned shift = ShiftAfter(shifts, part, layer);
        ForEachRunOfPart(part, [&](std::size_t first, std::size_t end) {
          for (std::size_t n = first; n < end; ++n)
          {
            m_Coarser[layer][n] = coefficients::Shifted(exact[n], shift);
          }
        });
      }
    }
  }
  const BlockCoefficients & After(std::size_t layer) const { return layer < kExactPrecision ? m_Coarser[layer] : m_Exact; }

private:
  const BlockCoefficients &                        m_Exact;
  std::array<BlockCoefficients, kExactPrecision> m_Coarser;
};

/** \brief Walks a block's segments in order: visit.Values(s, block) for a non-empty layer-0
 *  segment, visit.Refine(s, layer, refined) for a non-empty refinement (`refined`: the block after
 *  it); empty ones are noted with visit.Empty(s). */
template <typename TVisitor>
void
WalkSegments(const LayerStates & states, const LayerShifts & shifts, TVisitor && visit)
{
  for (std::size_t s = 0; s < kSegmentCount; ++s)
  {
    const Segment & segment = kSegments[s];
    if (segment.layer == 0)
    {
      if (PartIsZero(states.After(0), segment.part))
      {
        visit.Empty(s);
      }
      else
      {
        visit.Values(s, states.After(0));
      }
      continue;
    }
    const coefficients::Refinement layer = RefinementOf(s, shifts);
    const BlockCoefficients &      refined = states.After(segment.layer);
    if (layer.from == layer.to ||
        coefficients::RefinementIsEmpty(states.After(segment.layer - 1).data(), refined.data(), layer))
    {
      visit.Empty(s);
    }
    else
    {
      visit.Refine(s, layer, refined);
    }
  }
}

void
AppendCrc(std::vector<std::uint8_t> & out, std::size_t start, std::uint32_t binding)
{
  const std::uint32_t crc = Crc32c(out.data() + start, out.size() - start, binding);
  for (unsigned byte = 0; byte < 4; ++byte)
  {
    out.push_back(static_cast<std::uint8_t>(crc >> (8 * byte)));
  }
}
} // namespace

void
CountBlock(const BlockCoefficients & block, const LayerShifts & shifts, SegmentHistograms & histograms)
{
  struct Counter
  {
    SegmentHistograms & histograms;
    void                Empty(std::size_t) {}
    void                Values(std::size_t s, const BlockCoefficients & coarse)
    {
      const auto & scan = PartCodingScan(kSegments[s].part);
      coefficients::CountSymbols(coarse.data(), scan.data(), scan.size(), PartCodingRowLength(kSegments[s].part),
                                 histograms[s]);
    }
    void Refine(std::size_t s, const coefficients::Refinement & layer, const BlockCoefficients & refined)
    {
      coefficients::CountRefinement(refined.data(), layer, histograms[s]);
    }
  };
  WalkSegments(LayerStates(block, shifts), shifts, Counter{ histograms });
}

void
EncodeBlock(const BlockCoefficients & block, const LayerShifts & shifts, const CodeBook & book, std::uint32_t binding,
            std::vector<std::uint8_t> & out, std::array<std::uint16_t, kSegmentCount> & lengths)
{
  /** Codes the values segments at once and gathers each part's refinements, to code together. */
  struct Coder
  {
    const CodeBook &                                  book;
    std::array<rans::Encoder, kSegmentCount> &        encoders;
    std::array<bool, kSegmentCount>                   coded{};
    std::array<std::array<coefficients::LayerCoding, coefficients::kMaxLayersCodedTogether>, kReadLevelCount>
                                                      refinements{};
    std::array<std::size_t, kReadLevelCount>          refinementCount{};

    void Empty(std::size_t) {}
    void Values(std::size_t s, const BlockCoefficients & coarse)
    {
      const auto & scan = PartCodingScan(kSegments[s].part);
      coefficients::Encode(coarse.data(), scan.data(), scan.size(), PartCodingRowLength(kSegments[s].part),
                           book.Tables(s), encoders[s]);
      coded[s] = true;
    }
    void Refine(std::size_t s, const coefficients::Refinement & layer, const BlockCoefficients & refined)
    {
      const std::size_t part = kSegments[s].part;
      refinements[part][refinementCount[part]++] = { layer, refined.data(), book.Tables(s), &encoders[s] };
      coded[s] = true;
    }
  };
  thread_local std::array<rans::Encoder, kSegmentCount> encoders; // their buffers outlive the block
  const LayerStates                                     states(block, shifts);
  Coder                                                 coder{ book, encoders };
  WalkSegments(states, shifts, coder);
  for (std::size_t part = 0; part < kReadLevelCount; ++part)
  {
    if (coder.refinementCount[part] > 0)
    {
      coefficients::EncodeRefinements(coder.refinements[part].data(), coder.refinementCount[part]);
    }
  }
  for (std::size_t s = 0; s < kSegmentCount; ++s)
  {
    lengths[s] = 0;
    if (coder.coded[s])
    {
      const std::size_t start = out.size();
      encoders[s].Finish(out);
      AppendCrc(out, start, binding);
      lengths[s] = static_cast<std::uint16_t>(out.size() - start);
    }
  }
}

namespace
{
/** The rANS stream of a stored segment once its length and CRC are checked; a problem if not. */
PartProblem
OpenSegment(const std::uint8_t * bytes, std::uint32_t length, std::uint32_t binding, rans::Decoder & stream)
{
  if (length < 8) // a rANS stream is at least its 4-byte state
  {
    return { CodecErrorCode::Corrupt, "too short" };
  }
  const std::uint32_t stored = std::uint32_t(bytes[length - 4]) | (std::uint32_t(bytes[length - 3]) << 8) |
                               (std::uint32_t(bytes[length - 2]) << 16) | (std::uint32_t(bytes[length - 1]) << 24);
  if (Crc32c(bytes, length - 4, binding) != stored)
  {
    return { CodecErrorCode::Checksum, "checksum mismatch" };
  }
  stream = rans::Decoder(bytes, length - 4);
  return {};
}

const PartProblem kInvalidData{ CodecErrorCode::Corrupt, "invalid entropy-coded data" };

/** The segment of a part's layer in kSegments. */
constexpr std::size_t
SegmentOf(std::size_t part, std::size_t layer)
{
  std::size_t s = 0;
  while (kSegments[s].part != part || kSegments[s].layer != layer)
  {
    ++s;
  }
  return s;
}

/** True if a read at (level, precision) takes both refinements of L8 (and of L16 at L16) and
 *  none is empty: DecodeRefinementPairs can then decode each part's two in one loop. */
bool
TakesRefinementPairs(const StoredSegments & stored, Level level, std::size_t precision, const LayerShifts & shifts)
{
  static_assert(kPrecisionCount == 3, "a pair is a part's two refinement layers");
  if (precision != kExactPrecision || PartCount(level) <= 3)
  {
    return false;
  }
  for (std::size_t s = 0; s < kSegmentCount; ++s)
  {
    if (kSegments[s].layer == 0 || !Reads(kSegments[s], level, precision))
    {
      continue;
    }
    const coefficients::Refinement layer = RefinementOf(s, shifts);
    if (stored.lengths[s] == 0 || layer.from == layer.to)
    {
      return false;
    }
  }
  return true;
}

/** The refinements of L8 (and L16), each part's two decoded in one loop (DecodeRefinements). */
PartProblem
DecodeRefinementPairs(const StoredSegments & stored, Level level, const LayerShifts & shifts, const CodeBook & book,
                      std::uint32_t binding, BlockCoefficients & block, std::size_t * failedSegment)
{
  BlockCoefficients afterFirst = block; // the block as the first layers leave it, for their contexts
  for (std::size_t part = 3; part < PartCount(level); ++part)
  {
    const std::size_t first = SegmentOf(part, 1), second = SegmentOf(part, 2);
    rans::Decoder     firstIn(nullptr, 0), secondIn(nullptr, 0);
    const auto        open = [&](std::size_t s, rans::Decoder & stream) {
      *failedSegment = s;
      return OpenSegment(stored.segments[s], stored.lengths[s], binding, stream);
    };
    if (PartProblem problem = open(first, firstIn); !problem.text.empty())
    {
      return problem;
    }
    if (PartProblem problem = open(second, secondIn); !problem.text.empty())
    {
      return problem;
    }
    bool firstOk, secondOk;
    coefficients::DecodeRefinements(firstIn, book.Tables(first), RefinementOf(first, shifts), secondIn,
                                    book.Tables(second), RefinementOf(second, shifts), afterFirst.data(), block.data(),
                                    firstOk, secondOk);
    *failedSegment = !firstOk || !firstIn.Finished() ? first : second;
    if (!firstOk || !firstIn.Finished() || !secondOk || !secondIn.Finished())
    {
      return kInvalidData;
    }
  }
  return {};
}

const PartProblem kBeyondRange{ CodecErrorCode::Corrupt, "a coefficient beyond the coder's range" };

/** Decodes stored segment s (of a block whose earlier segments are decoded) into the block. */
PartProblem
DecodeSegment(const StoredSegments & stored, std::size_t s, const LayerShifts & shifts, const CodeBook & book,
              std::uint32_t binding, BlockCoefficients & block)
{
  const std::uint32_t length = stored.lengths[s];
  if (length == 0)
  {
    const bool inRange = kSegments[s].layer == 0 || coefficients::Rescale(block.data(), RefinementOf(s, shifts));
    return inRange ? PartProblem{ {}, {} } : kBeyondRange;
  }
  rans::Decoder decoder(nullptr, 0);
  if (PartProblem problem = OpenSegment(stored.segments[s], length, binding, decoder); !problem.text.empty())
  {
    return problem;
  }
  bool ok;
  if (kSegments[s].layer == 0)
  {
    const auto & scan = PartCodingScan(kSegments[s].part);
    ok = coefficients::Decode(decoder, book.Tables(s), scan.data(), scan.size(), block.data());
  }
  else
  {
    const coefficients::Refinement layer = RefinementOf(s, shifts);
    ok = layer.from != layer.to && coefficients::DecodeRefinement(decoder, book.Tables(s), layer, block.data());
  }
  return ok && decoder.Finished() ? PartProblem{ {}, {} } : kInvalidData;
}

/** What the layers left out, put back: the midpoint of the dropped bits (a dead zone at 0, as WQ). */
PartProblem
ToMidpoints(Level level, std::size_t precision, const LayerShifts & shifts, BlockCoefficients & block,
            std::size_t * failedSegment)
{
  for (std::size_t part = 3; part < PartCount(level); ++part)
  {
    const unsigned shift = ShiftAfter(shifts, part, precision);
    if (shift == 0)
    {
      continue;
    }
    for (std::uint16_t position : wavelet::PartScan(part))
    {
      const std::int32_t v = block[position];
      if (std::abs(v) >= (coefficients::kLimit >> shift))
      {
        *failedSegment = part; // the part's coarse segment: kSegments[part] is (part, 0) for L8 and L16
        return kBeyondRange;
      }
      block[position] = FromLayer(v, shift);
    }
  }
  return {};
}

/** True if a read at (level, precision) takes a refinement layer. */
bool
ReadsRefinements(Level level, std::size_t precision)
{
  return PartCount(level) > 3 && precision > 0;
}
} // namespace

PartProblem
DecodeSegments(const StoredSegments & stored, Level level, std::size_t precision, const LayerShifts & shifts,
               const CodeBook & book, std::uint32_t binding, BlockCoefficients & block, std::size_t * failedSegment)
{
  block.fill(0);
  const bool pairs = TakesRefinementPairs(stored, level, precision, shifts);
  for (std::size_t s = 0; s < kSegmentCount; ++s)
  {
    if (!Reads(kSegments[s], level, precision))
    {
      continue;
    }
    if (pairs && kSegments[s].layer > 0)
    {
      if (PartProblem problem = DecodeRefinementPairs(stored, level, shifts, book, binding, block, failedSegment);
          !problem.text.empty())
      {
        return problem;
      }
      break; // every refinement is decoded
    }
    *failedSegment = s;
    if (PartProblem problem = DecodeSegment(stored, s, shifts, book, binding, block); !problem.text.empty())
    {
      return problem;
    }
  }
  return ToMidpoints(level, precision, shifts, block, failedSegment);
}

namespace
{
using LaneMask = std::uint32_t;

/** Values segment s of the blocks in `live` (zero beforehand), two at a time where both have it
 *  stored (DecodeTwo); returns the blocks that fail. */
LaneMask
DecodeValuesInPairs(const StoredSegments * stored, std::size_t count, LaneMask live, std::size_t s,
                    const CodeBook & book, std::uint32_t binding, BlockCoefficients * blocks)
{
  const auto &  scan = PartCodingScan(kSegments[s].part);
  LaneMask      failed = 0;
  std::size_t   waiting = count; // a block whose stream waits for a second
  rans::Decoder waitingIn(nullptr, 0);
  for (std::size_t k = 0; k < count; ++k)
  {
    rans::Decoder in(nullptr, 0);
    if (!(live >> k & 1) || stored[k].lengths[s] == 0) // nothing stored: the part is zero
    {
      continue;
    }
    if (!OpenSegment(stored[k].segments[s], stored[k].lengths[s], binding, in).text.empty())
    {
      failed |= LaneMask(1) << k;
    }
    else if (waiting == count)
    {
      waiting = k;
      waitingIn = in;
    }
    else
    {
      bool waitingOk, ok;
      coefficients::DecodeTwo(waitingIn, blocks[waiting].data(), in, blocks[k].data(), book.Tables(s), scan.data(),
                              scan.size(), waitingOk, ok);
      failed |= LaneMask(!waitingOk || !waitingIn.Finished()) << waiting | LaneMask(!ok || !in.Finished()) << k;
      waiting = count;
    }
  }
  if (waiting != count &&
      !(coefficients::Decode(waitingIn, book.Tables(s), scan.data(), scan.size(), blocks[waiting].data()) &&
        waitingIn.Finished()))
  {
    failed |= LaneMask(1) << waiting;
  }
  return failed;
}

/** Refinement segment s of the blocks in `live`, side by side; returns the lanes that fail. */
LaneMask
RefineInLanes(const StoredSegments * stored, std::size_t count, LaneMask live, std::size_t s, const LayerShifts & shifts,
              const CodeBook & book, std::uint32_t binding, std::int32_t * lanes)
{
  std::array<coefficients::LaneStream, coefficients::kLanes> streams{};
  LaneMask                                                   failed = 0;
  for (std::size_t k = 0; k < count; ++k)
  {
    if ((live >> k & 1) && stored[k].lengths[s] != 0)
    {
      rans::Decoder unused(nullptr, 0);
      if (!OpenSegment(stored[k].segments[s], stored[k].lengths[s], binding, unused).text.empty())
      {
        failed |= LaneMask(1) << k;
        continue;
      }
      streams[k] = { stored[k].segments[s], stored[k].lengths[s] - 4u }; // the CRC cut off
    }
  }
  return failed | coefficients::DecodeRefinementLanes(streams.data(), count, book.SlotTables(s), RefinementOf(s, shifts), lanes);
}
} // namespace

void
DecodeSegmentsSideBySide(const StoredSegments * stored, std::size_t count, Level level, std::size_t precision,
                         const LayerShifts & shifts, const CodeBook & book, std::uint32_t binding,
                         const SampleDestinations * samples, BlockCoefficients * blocks, SegmentsDecoded * results)
{
  LaneMask live = 0;
  bool     inverted = false;
  if (count >= 2 && count <= coefficients::kLanes && ReadsRefinements(level, precision) &&
      coefficients::RefinementLanesAvailable())
  {
    live = static_cast<LaneMask>((std::uint64_t(1) << count) - 1);
    for (std::size_t k = 0; k < count; ++k)
    {
      blocks[k].fill(0);
    }
    for (std::size_t s = 0; s < kSegmentCount; ++s)
    {
      if (kSegments[s].layer == 0 && Reads(kSegments[s], level, precision))
      {
        live &= ~DecodeValuesInPairs(stored, count, live, s, book, binding, blocks);
      }
    }
    std::array<std::int32_t *, coefficients::kLanes> arrays{};
    for (std::size_t k = 0; k < count; ++k)
    {
      arrays[k] = blocks[k].data();
    }
    thread_local std::vector<std::int32_t> lanes(coefficients::kLaneBlockValues);
    coefficients::ToLanes(arrays.data(), count, lanes.data());
    for (std::size_t s = 0; s < kSegmentCount && live != 0; ++s)
    {
      if (kSegments[s].layer > 0 && Reads(kSegments[s], level, precision))
      {
        live &= ~RefineInLanes(stored, count, live, s, shifts, book, binding, lanes.data());
      }
    }
    // At the exact precision there are no midpoints to take (ToMidpoints has nothing to do).
    inverted = samples != nullptr && precision == kExactPrecision && wavelet::SideBySideInverseAvailable();
    if (inverted)
    {
      wavelet::Inverse53SideBySide(lanes.data(), coefficients::kLanes, level);
      coefficients::FromLanesClamped(lanes.data(), live, samples->blocks, samples->rowStride, samples->planeStride);
    }
    else
    {
      coefficients::FromLanes(lanes.data(), live, arrays.data());
    }
  }
  for (std::size_t k = 0; k < count; ++k)
  {
    results[k].failedSegment = 0;
    results[k].inverted = inverted && (live >> k & 1);
    // A block the lanes could not decode is decoded alone, which names what is wrong with it.
    results[k].problem = results[k].inverted ? PartProblem{}
                         : (live >> k & 1)   ? ToMidpoints(level, precision, shifts, blocks[k], &results[k].failedSegment)
                                             : DecodeSegments(stored[k], level, precision, shifts, book, binding,
                                                              blocks[k], &results[k].failedSegment);
  }
}

} // namespace tfad
