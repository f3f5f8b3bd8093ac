#ifndef tfadSidecarReader_h
#define tfadSidecarReader_h

#include "tfadBlockCoder.h"
#include "tfadBlockGrid.h"
#include "tfadBlockMetadata.h"
#include "tfadLevel.h"
#include "tfadProgress.h"
#include "tfadSidecarFormat.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace tfad
{
/** \brief Random access to a `.tfad` sidecar.
 *
 * Opening reads and checks the header, the tables, the block index and the block
 * meta-data (nothing of the block data). Decoding reads only the prefixes of the blocks it
 * is asked for, each checked against its CRC. Every byte read is counted. All failures
 * throw CodecError naming the file and the section. Decoding is thread-safe.
 */
class SidecarReader
{
public:
  explicit SidecarReader(const std::string & path);
  ~SidecarReader();
  SidecarReader(const SidecarReader &) = delete;
  SidecarReader & operator=(const SidecarReader &) = delete;

  const std::string &                Path() const { return m_Path; }
  const sidecar::Header &            Header() const { return m_Header; }
  const BlockGrid &                  Grid() const { return m_Grid; }
  const std::vector<BlockMetadata> & Metadata() const { return m_Metadata; }

  /** Stored bytes of one part (0 = every coefficient of it is zero). */
  std::uint32_t PartLength(std::size_t block, std::size_t part) const { return m_PartLengths[block * kReadLevelCount + part]; }
  /** Bytes a block at `level` reads: its parts up to that level; 0 when discarded. */
  std::uint64_t PrefixLength(std::size_t block, Level level) const;
  /** Header, tables, index and meta-data as stored: what any selection reads. */
  std::uint64_t MetadataBytes() const { return m_Header.sections[sidecar::Data].offset; }
  std::uint64_t DataBytes() const { return m_Header.sections[sidecar::Data].storedLength; }
  std::uint64_t BytesRead() const { return m_BytesRead; }

  /** One block at a read level, expanded to 16^3 stored values (clamped to int16). */
  void DecodeBlock(std::size_t block, Level level, std::int16_t * out) const;
  /** One block at every read level (out[PartIndex(level)]), reading its data once. */
  void DecodeBlockLevels(std::size_t block, std::array<std::array<std::int16_t, kBlockVoxels>, kReadLevelCount> & out) const;

  /** One block's Side(level)^3 samples at a read level (x fastest; wavelet::InverseToSamples),
   *  clamped to int16. Returns the bytes read. */
  std::uint64_t DecodeBlockSamples(std::size_t block, Level level, std::int16_t * out) const;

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

  /** \brief The whole volume (x fastest) with block b at levels[b]; discarded blocks are not
   *  read and their voxels get `fill`. Runs on the shared thread pool. Returns the bytes read
   *  for the blocks. */
  std::uint64_t DecodeVolume(const std::vector<Level> & levels, std::int16_t * volume, std::int16_t fill,
                             const ProgressCallback & progress = {}) const;
  /** The whole volume with every block at one read level (L16: the stored volume). */
  std::uint64_t DecodeVolume(Level level, std::int16_t * volume, const ProgressCallback & progress = {}) const
  {
    return DecodeVolume(std::vector<Level>(m_Grid.BlockCount(), level), volume, 0, progress);
  }

private:
  void ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out, const char * section) const;
  /** The stored bytes of a block's parts up to `level`, after checking that the block exists. */
  std::vector<std::uint8_t> ReadPrefix(std::size_t block, Level level) const;
  /** Decodes a block's prefix, already in memory, into 16^3 values. */
  void DecodePrefix(const std::uint8_t * prefix, std::size_t block, Level level, std::int16_t * out) const;
  /** The (dequantised) coefficients of parts 0..lastPart of a prefix in memory. */
  void DecodeCoefficients(const std::uint8_t * prefix, std::size_t block, std::size_t lastPart,
                          BlockCoefficients & coefficients) const;
  /** Inverse transform at `level` (coefficients beyond it are zeroed) into clamped stored values. */
  static void Reconstruct(BlockCoefficients & coefficients, Level level, std::int16_t * out);

  std::string                  m_Path;
  int                          m_File = -1;
  sidecar::Header              m_Header;
  BlockGrid                    m_Grid;
  CodeBook                     m_Book;
  std::vector<std::uint32_t>   m_PartLengths;
  std::vector<std::uint64_t>   m_BlockOffsets; ///< from the start of the file
  std::vector<BlockMetadata>   m_Metadata;
  mutable std::atomic<std::uint64_t> m_BytesRead{ 0 };
};

} // namespace tfad

#endif
