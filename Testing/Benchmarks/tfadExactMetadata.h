#ifndef tfadExactMetadata_h
#define tfadExactMetadata_h

#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include <vector>

namespace tfad::bench
{
/** The meta-data of a lossless sidecar's whole decoded volume before a file rounds it, with the
 *  state errors no file holds yet (DescribeBlocksExactly; docs/Lod.md, "Fast's meta-data"). */
inline std::vector<BlockMetadata>
ExactMetadataOf(const SidecarReader & reader)
{
  const sidecar::Header &   header = reader.Header();
  std::vector<std::int16_t> voxels(header.geometry.size[0] * header.geometry.size[1] * header.geometry.size[2]);
  reader.DecodeVolume(Level::L16, voxels.data());
  const VolumeDescription volume{ header.geometry, header.encoding, header.modality, header.seriesInstanceUID, header.resampled, {} };
  CompressionOptions      options;
  options.layerShifts = header.layerShifts;
  return DescribeBlocksExactly(voxels.data(), volume, options);
}
} // namespace tfad::bench

#endif
