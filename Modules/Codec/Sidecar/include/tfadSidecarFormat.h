#ifndef tfadSidecarFormat_h
#define tfadSidecarFormat_h

#include "tfadSegments.h"
#include "tfadBlockMetadata.h"
#include "tfadImageGeometry.h"
#include "tfadStoredValueEncoding.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tfad
{
/** \brief The `.tfad` sidecar format, version 5: layout constants and (de)serialisation.
 *
 * docs/SidecarFormat.md specifies every byte; this header is its implementation.
 * All integers and floats are little endian.
 */
namespace sidecar
{
constexpr std::array<std::uint8_t, 8> kMagic{ 'T', 'F', 'A', 'D', '\r', '\n', 0x1A, '\n' };
constexpr std::uint32_t               kVersion = 5;
constexpr std::uint32_t               kOldestReadableVersion = 2; ///< version 2: no attributes, no flags
constexpr std::uint32_t               kFirstBoundVersion = 4;     ///< the first whose CRCs continue the binding
constexpr std::uint32_t               kFirstSegmentMajorVersion = 5; ///< the first storing the data segment by segment
constexpr std::size_t                 kHeaderSize = 416;
constexpr std::size_t                 kIndexRecordSize = 2 * kSegmentCount; ///< a u16 length per segment
constexpr std::size_t                 kMetadataRecordSize = 19;
constexpr std::size_t                 kMaxDimension = 65535;

enum Section : std::size_t
{
  Tables = 0,
  Index = 1,
  Metadata = 2,
  Data = 3,
  SectionCount = 4
};
const char * SectionName(std::size_t section);

struct SectionEntry
{
  std::uint64_t offset = 0;
  std::uint64_t storedLength = 0; ///< bytes in the file, its CRC included
  std::uint64_t rawLength = 0;    ///< bytes once inflated (index, metadata); else storedLength
};

/** Everything the header holds. */
struct Header
{
  std::uint32_t                      version = kVersion;
  ImageGeometry                      geometry;
  StoredValueEncoding                encoding;
  std::string                        modality;
  std::string                        seriesInstanceUID;
  std::uint32_t                      fingerprint = 0;               ///< CRC-32C of the source voxels
  std::array<std::uint16_t, kReadLevelCount>       quantization{ 1, 1, 1, 1, 1 }; ///< step per part; [0] (L1) always 1
  LayerShifts                        layerShifts = kNoLayerShifts;  ///< precision layers of L8 and L16
  std::uint64_t                      blockCount = 0;
  std::array<SectionEntry, SectionCount> sections{};
  /** The source series' DICOM attributes (zlib, CRC) between the metadata and the data;
   *  storedLength 0: none. Opaque to the codec: IO/DICOM writes and reads them. */
  SectionEntry                       attributes;
  bool                               resampled = false; ///< the voxels were resampled from the slices (tilt, spacing)
  /** What every CRC of the file but the header's own continues from (Binding; version 4 on):
   *  a header rewritten with a valid CRC no longer matches its sections and blocks. Versions 2
   *  and 3 start their CRCs afresh: 0. */
  std::uint32_t                      binding = 0;

  bool        IsLossless() const;
  /** The data section's groups (ForEachStoredSegment): from version 5 one group of every block,
   *  before it one a block. */
  std::size_t BlocksPerGroup() const;
};

/** \brief The data section's order: calls visit(block, segment) for each segment of the blocks
 *  [first, end) in the order the file stores them.
 *
 * The blocks, in order, form groups of `blocksPerGroup` (the last one shorter), each group stored
 * segment by segment: segment 0 of its blocks, then segment 1, ... With one block a group
 * (versions 2 to 4) each block's segments lie together. */
template <class Visit>
void
ForEachStoredSegment(std::size_t first, std::size_t end, std::size_t blocksPerGroup, Visit && visit)
{
  for (std::size_t group = first - first % blocksPerGroup; group < end; group += blocksPerGroup)
  {
    const std::size_t from = std::max(first, group), to = std::min(end, group + blocksPerGroup);
    for (std::size_t segment = 0; segment < kSegmentCount; ++segment)
      for (std::size_t block = from; block < to; ++block)
      {
        visit(block, segment);
      }
  }
}

/** The 416 header bytes, with their CRC. */
std::vector<std::uint8_t> SerializeHeader(const Header & header);
/** \brief The CRC-32C of the header's bytes 0-411 with the section table and the attributes'
 *  lengths (what the writer knows only after the blocks) read as zero: every field that says
 *  what the blocks decode to. For a version 2 or 3 header, 0. */
std::uint32_t Binding(const Header & header);
/** Parses and validates the header; throws CodecError naming `file` and the "header" section. */
Header ParseHeader(const std::uint8_t * bytes, std::size_t size, std::uint64_t fileSize, const std::string & file);

/** \brief The compact record of a block's meta-data; its segments must be EqualWidthHistogram's.
 *
 * Rounds what it stores: C_RMS and the layer errors to 8-bit codes on a log scale (steps of
 * 4.4%), the average to 1/255 of the range, each bin's count to a 4-bit code on a log scale
 * (steps of √2 down to 1/128 of the block's voxels).
 */
void          WriteMetadataRecord(const BlockMetadata & metadata, std::uint8_t * record);
/** \brief Parses one record of a block with `voxels` voxels inside the volume: the rounded values,
 *  bin counts scaled to sum to `voxels`. Throws CodecError if it cannot be a block's meta-data. */
BlockMetadata ReadMetadataRecord(const std::uint8_t * record, std::size_t block, std::size_t voxels,
                                 const std::string & file);

/** zlib deflate / inflate; Inflate throws CodecError unless exactly `rawLength` bytes come out. */
std::vector<std::uint8_t> Deflate(const std::vector<std::uint8_t> & raw);
std::vector<std::uint8_t> Inflate(const std::uint8_t * bytes, std::size_t size, std::size_t rawLength,
                                  const std::string & file, const std::string & section);

} // namespace sidecar
} // namespace tfad

#endif
