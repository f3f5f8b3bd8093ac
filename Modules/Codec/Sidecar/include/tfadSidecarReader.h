#ifndef tfadSidecarReader_h
#define tfadSidecarReader_h

#include "tfadSegments.h"
#include "tfadByteSource.h"
#include "tfadBlockGrid.h"
#include "tfadBlockMetadata.h"
#include "tfadLevel.h"
#include "tfadProgress.h"
#include "tfadSidecarFormat.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tfad
{
class CodeBook;
struct StoredSegments;
struct PartProblem;

/** \brief Random access to a `.tfad` sidecar.
 *
 * Opening reads and checks the header, the tables, the block index and the block
 * meta-data (nothing of the block data). Decoding reads only the segments a block needs at
 * the level and precision asked for, each checked against its CRC. Every byte read is counted. All failures
 * throw CodecError naming the file and the section. Decoding is thread-safe.
 */
class SidecarReader
{
  /** Where a block's segments lie in a buffer of read ranges. */
  struct SegmentPlacement
  {
    std::array<std::uint64_t, kSegmentCount> position{};
  };

public:
  /** Blocks read whole into memory (ReadBlocksWhole), to decode from there. */
  class HeldBlocks
  {
  public:
    std::size_t Count() const { return m_Blocks.size(); }

  private:
    friend class SidecarReader;
    std::vector<std::size_t>      m_Blocks;
    std::vector<SegmentPlacement> m_Placements;
    std::vector<std::uint8_t>     m_Bytes;
  };

  /** Opens a file. */
  explicit SidecarReader(const std::string & path);
  /** Reads from any byte source (memory, a server); errors name source->Name(). */
  explicit SidecarReader(std::unique_ptr<ByteSource> source);
  ~SidecarReader();
  SidecarReader(const SidecarReader &) = delete;
  SidecarReader & operator=(const SidecarReader &) = delete;

  const std::string &                Path() const { return m_Path; }
  const sidecar::Header &            Header() const { return m_Header; }
  const BlockGrid &                  Grid() const { return m_Grid; }
  const std::vector<BlockMetadata> & Metadata() const { return m_Metadata; }
  /** The source series' DICOM attributes as stored (empty: none; see VolumeDescription). */
  const std::vector<std::uint8_t> &  SourceAttributes() const { return m_SourceAttributes; }

  /** Stored bytes of one segment (kSegments; 0 = nothing stored: all zero, or no bits to add). */
  std::uint32_t SegmentLength(std::size_t block, std::size_t segment) const
  {
    return m_SegmentLengths[block * kSegmentCount + segment];
  }
  /** Stored bytes of one part, all its layers. */
  std::uint64_t PartLength(std::size_t block, std::size_t part) const;
  /** Bytes a block at (level, precision) reads; 0 when discarded. */
  std::uint64_t PrefixLength(std::size_t block, Level level, std::size_t precision = kExactPrecision) const;
  /** Header, tables, index and meta-data as stored: what any selection reads (not the source's
   *  DICOM attributes, which no render needs and ratios do not count). */
  std::uint64_t MetadataBytes() const
  {
    return m_Header.sections[sidecar::Data].offset - m_Header.attributes.storedLength;
  }
  std::uint64_t DataBytes() const { return m_Header.sections[sidecar::Data].storedLength; }
  /** The size of the file (or of what the source holds). */
  std::uint64_t FileBytes() const { return m_Source->Size(); }
  const ByteSource & Source() const { return *m_Source; }
  /** The header, the sections and the segments read so far (not the gaps between segments a
   *  local read reads through; ByteSource::ReadThroughGap). */
  std::uint64_t BytesRead() const { return m_BytesRead; }

  /** \brief Announces the block parts about to be read: block b at (levels[b], precisions[b]),
   *  none where Discarded, every precision exact when `precisions` is empty.
   *
   * A remote source fetches them all at once (coalesced, in parallel); the decodes that follow
   * then read from its cache. Every batch decode of this reader announces itself; a caller
   * decoding block by block (DecodeBlockSamples) calls this first. A no-op for local files. */
  void Prefetch(const std::vector<Level> & levels, const std::vector<std::uint8_t> & precisions = {}) const;

  /** One block at a read level and precision, expanded to 16^3 stored values (clamped to int16). */
  void DecodeBlock(std::size_t block, Level level, std::int16_t * out, std::size_t precision = kExactPrecision) const;
  /** One block at every read state (out[n] at kReadStates[n]), expanded to 16^3, reading its data once. */
  void DecodeBlockStates(std::size_t block, BlockStates & out) const;
  /** \brief Blocks (ascending) read at L16 exact in as few reads as the file's order allows:
   *  a block's segments lie apart (docs/SidecarFormat.md, "Data section"), but those of
   *  neighbouring blocks together. For decoding many blocks one at a time. */
  HeldBlocks ReadBlocksWhole(const std::vector<std::size_t> & blocks) const;
  /** Blocks decoded side by side at most (one a vector lane: docs/Codec.md, "Decoding blocks side by side"). */
  static constexpr std::size_t kBlocksDecodedTogether = 32;
  /** Blocks a work item of DecodeVolume takes at least (whole rows along x): a selection's blocks
   *  at one state, a few in a row, then fill the groups decoded side by side. */
  static constexpr std::size_t kBlocksPerWorkItem = 4 * kBlocksDecodedTogether;
  /** Held blocks first .. first + count - 1 (count <= kBlocksDecodedTogether) at every read state,
   *  out[i] as DecodeBlockStates(block, out[i]) gives it for held block first + i; decoded side by side. */
  void DecodeBlockStates(const HeldBlocks & held, std::size_t first, std::size_t count, BlockStates * out) const;

  /** One block's Side(level)^3 samples at a read level (x fastest; wavelet::InverseToSamples),
   *  clamped to int16. Returns the bytes read. */
  std::uint64_t DecodeBlockSamples(std::size_t block, Level level, std::int16_t * out,
                                   std::size_t precision = kExactPrecision) const;

  /** Samples per axis of the volume at a read level: ceil(size / (16 / side)). */
  std::array<std::size_t, 3> SizeAt(Level level) const;

  /** \brief A box of the volume at a read level, x fastest, into `out` (size[0] * size[1] * size[2]).
   *
   * At level L the volume has SizeAt(L) samples, sample (i, j, k) centred on voxel
   * (i, j, k) * 16 / side (the 5/3 low-pass values, wavelet::InverseToSamples); `start` and
   * `size` count those samples. Only the blocks the box touches are read, on the shared
   * thread pool. Returns the block bytes read; throws CodecError for a box outside the volume.
   */
  std::uint64_t DecodeRegion(Level level, const std::array<std::size_t, 3> & start,
                             const std::array<std::size_t, 3> & size, std::int16_t * out,
                             const ProgressCallback & progress = {}) const;

  /** \brief The whole volume (x fastest) with block b at (levels[b], precisions[b]), every
   *  precision exact when `precisions` is empty; discarded blocks are not read and their
   *  voxels get `fill`. Runs on the shared thread pool. Returns the bytes read for the blocks.
   *  Reading a lossless file whole (every block at L16, exact) checks the result against the
   *  header's fingerprint of the source voxels: CodecError (Corrupt) if they differ. */
  std::uint64_t DecodeVolume(const std::vector<Level> & levels, const std::vector<std::uint8_t> & precisions,
                             std::int16_t * volume, std::int16_t fill, const ProgressCallback & progress = {}) const;
  std::uint64_t DecodeVolume(const std::vector<Level> & levels, std::int16_t * volume, std::int16_t fill,
                             const ProgressCallback & progress = {}) const
  {
    return DecodeVolume(levels, {}, volume, fill, progress);
  }
  /** The whole volume with every block at one read level (L16: the stored volume). */
  std::uint64_t DecodeVolume(Level level, std::int16_t * volume, const ProgressCallback & progress = {}) const
  {
    return DecodeVolume(std::vector<Level>(m_Grid.BlockCount(), level), volume, 0, progress);
  }

private:
  class ReadPlan;

  // Opening, in the order of the file: refuses what the block count would take past the memory
  // limit, asks for every section before the data at once, then reads each.
  void RequireMemoryForBlocks() const;
  void PrefetchSections() const;
  void ReadTables();
  void ReadIndex();
  void ReadMetadata();
  /** A section's stored bytes, their checksum checked. */
  std::vector<std::uint8_t> ReadSection(const sidecar::SectionEntry & entry, const char * name) const;
  /** Reads from the source, CodecError naming `section` on failure; `counted`: adds to BytesRead. */
  void ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out, const char * section,
              bool counted = true) const;
  /** CodecError (InvalidArgument) unless the block exists and (level, precision) is a read state. */
  void CheckState(std::size_t block, Level level, std::size_t precision) const;
  /** Adds one segment to the plan if the block's state reads it and it stores something. */
  void PlanSegment(std::size_t block, std::size_t segment, Level level, std::size_t precision, ReadPlan & plan,
                   SegmentPlacement & placement) const;
  /** Checks the block and level, and adds the segments it reads to the plan. */
  SegmentPlacement Plan(std::size_t block, Level level, std::size_t precision, ReadPlan & plan) const;
  /** Checks the states of blocks first .. first + count - 1 (Discarded: not read) and adds the
   *  segments they read to the plan in the file's order; placements[i] for block first + i. */
  void PlanRows(std::size_t first, std::size_t count, const std::vector<Level> & levels,
                const std::vector<std::uint8_t> & precisions, ReadPlan & plan,
                std::vector<SegmentPlacement> & placements) const;
  /** Reads a plan's ranges into one buffer. */
  std::vector<std::uint8_t> Read(const ReadPlan & plan) const;
  /** The source's Prefetch; CodecError naming `section` on failure. */
  void Prefetch(const std::vector<ByteRange> & ranges, const char * section) const;
  /** A block's segments in a buffer of read ranges. */
  StoredSegments Stored(const std::uint8_t * buffer, const SegmentPlacement & placement, std::size_t block) const;
  /** CodecError for a block's segment that DecodeSegments found wrong. */
  [[noreturn]] void ThrowSegmentProblem(std::size_t block, const PartProblem & problem, std::size_t segment) const;
  /** Decodes a block's segments, already in memory, into quantised coefficients at full scale. */
  void DecodeQuantized(const std::uint8_t * buffer, const SegmentPlacement & placement, std::size_t block, Level level,
                       std::size_t precision, BlockCoefficients & coefficients) const;
  /** Undoes the file's quantisation up to a level; CodecError for a coefficient out of range. */
  void Dequantized(BlockCoefficients & coefficients, std::size_t block, Level level) const;
  [[noreturn]] void ThrowBeyondTheCodersRange(std::size_t block) const;
  /** Every read state of a block from its quantised coefficients at L16 exact. */
  void ReconstructStates(const BlockCoefficients & quantized, std::size_t block, BlockStates & out) const;
  /** Decodes a block's segments, already in memory, into (dequantised) coefficients. */
  void DecodeCoefficients(const std::uint8_t * buffer, const SegmentPlacement & placement, std::size_t block, Level level,
                          std::size_t precision, BlockCoefficients & coefficients) const;
  /** Decodes blocks first .. first + placements.size() - 1, read into `buffer` (placements[i]
   *  for block first + i), into the volume: blocks at one state side by side
   *  (DecodeSegmentsSideBySide), in groups of up to kBlocksDecodedTogether. */
  void DecodeRows(const std::uint8_t * buffer, const std::vector<SegmentPlacement> & placements, std::size_t first,
                 const std::vector<Level> & levels, const std::vector<std::uint8_t> & precisions, std::int16_t * volume,
                 std::int16_t fill) const;
  /** Reads and decodes one block's coefficients; returns the bytes read. */
  std::uint64_t ReadCoefficients(std::size_t block, Level level, std::size_t precision,
                                 BlockCoefficients & coefficients) const;
  /** Inverse transform at `level` (coefficients beyond it taken as zero) into clamped stored values. */
  static void Reconstruct(BlockCoefficients & coefficients, Level level, std::int16_t * out);

  std::unique_ptr<ByteSource>  m_Source;
  std::string                  m_Path;
  sidecar::Header              m_Header;
  BlockGrid                    m_Grid;
  std::unique_ptr<const CodeBook> m_Book; ///< private to the codec (src/tfadBlockCoder.h)
  std::vector<std::uint16_t>   m_SegmentLengths;
  std::vector<std::uint64_t>   m_SegmentOffsets; ///< per block and segment, from the start of the file
  std::vector<BlockMetadata>   m_Metadata;
  std::vector<std::uint8_t>    m_SourceAttributes;
  mutable std::atomic<std::uint64_t> m_BytesRead{ 0 };
};

} // namespace tfad

#endif
