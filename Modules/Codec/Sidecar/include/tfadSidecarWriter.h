#ifndef tfadSidecarWriter_h
#define tfadSidecarWriter_h

#include "tfadSegments.h"
#include "tfadBlockMetadata.h"
#include "tfadImageGeometry.h"
#include "tfadLevel.h"
#include "tfadProgress.h"
#include "tfadStoredValueEncoding.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tfad
{
/** What a sidecar records about its source besides the voxels. */
struct VolumeDescription
{
  ImageGeometry       geometry;
  StoredValueEncoding encoding;
  std::string         modality = "CT";
  std::string         seriesInstanceUID;
  bool                resampled = false; ///< the voxels were resampled from the source's slices
  /** The source's DICOM attributes (patient, study, series, frame of reference, equipment) as
   *  IO/DICOM serialises them; stored as they are, empty for none. */
  std::vector<std::uint8_t> sourceAttributes;
};

struct CompressionOptions
{
  /** Quantisation steps for the parts L2, L4, L8, L16 (WQ); all 1 is lossless. */
  std::array<std::uint16_t, 4> quantization{ 1, 1, 1, 1 };
  /** Precision layers of L8 and L16 (applied after any quantisation); kNoLayerShifts: none. */
  LayerShifts                  layerShifts = kDefaultLayerShifts;
  ProgressCallback             progress;
};

/** Sizes of a written sidecar, in bytes. */
struct CompressionResult
{
  std::uint64_t                fileBytes = 0;      ///< the whole file
  std::uint64_t                dataBytes = 0;      ///< all block parts
  std::uint64_t                metadataBytes = 0;  ///< header, tables, index and block meta-data
  std::uint64_t                attributeBytes = 0; ///< the source's DICOM attributes, stored
  /** What the ratios count: meta-data and data, not the attributes (no render reads them). */
  std::uint64_t CodedBytes() const { return metadataBytes + dataBytes; }
  std::array<std::uint64_t, kReadLevelCount> partBytes{}; ///< summed over blocks, per part (L1, L2, ..., L16)
  std::array<std::uint64_t, kSegmentCount>   segmentBytes{}; ///< summed over blocks, per segment (kSegments)
  std::size_t                  blockCount = 0;
  std::size_t                  constantBlocks = 0;
};

/** \brief The meta-data of every block before a file rounds it: exact C_RMS, layer errors,
 *  average and bin counts, and what no format version holds yet, the bins' centroids and the
 *  state errors (BlockMetadata). For measuring what Fast gains from meta-data a file would
 *  store (the experiment's fast-exact, docs/Lod.md "Fast's meta-data"). */
std::vector<BlockMetadata> DescribeBlocksExactly(const std::int16_t * voxels, const VolumeDescription & volume,
                                                 const CompressionOptions & options);

/** \brief Compresses stored values (x fastest) into a `.tfad` sidecar, atomically.
 *
 * Throws std::invalid_argument for a volume the format cannot hold, CodecError (Io) when
 * the file cannot be written; either way no file is left at `path` (an existing one stays).
 */
CompressionResult CompressVolume(const std::int16_t * voxels, const VolumeDescription & volume,
                                 const CompressionOptions & options, const std::string & path);

/** The same file's bytes into `bytes` (read them with MakeMemorySource): for fuzzing and for
 *  callers that store sidecars elsewhere. */
CompressionResult CompressVolumeToMemory(const std::int16_t * voxels, const VolumeDescription & volume,
                                         const CompressionOptions & options, std::vector<std::uint8_t> & bytes);

} // namespace tfad

#endif
