#ifndef tfadSelectionDecoding_h
#define tfadSelectionDecoding_h

#include "tfadMultiresolutionVolume.h"
#include "tfadPriorityScheme.h"
#include "tfadSidecarReader.h"

#include <cstdint>
#include <vector>

namespace tfad
{
/** \brief Decodes a volume (x fastest) with each block at the level a selection chose.
 *
 * Discarded blocks (level 0) are not read; they are filled with their stand-in value
 * (TransferFunctionContent::StandIn), transparent like every value of theirs. Throws
 * std::invalid_argument for a selection that discards blocks without stand-ins. Returns the
 * block bytes read.
 */
std::uint64_t DecodeSelection(const SidecarReader & reader, const LevelSelection & selection, std::int16_t * volume,
                              const ProgressCallback & progress = {});

/** What bringing a multiresolution volume to a selection did, in blocks, and the bytes it read. */
struct ResidentUpdate
{
  std::size_t   decoded = 0; ///< read at a level finer than what was resident (or nothing was)
  std::size_t   reduced = 0; ///< made coarser from the resident samples, nothing read
  std::size_t   dropped = 0; ///< discarded now, resident before
  std::size_t   kept = 0;    ///< at the level they were (discarded ones included)
  std::uint64_t bytesRead = 0;
};

/** \brief Brings a multiresolution volume to a selection's levels from what is resident.
 *
 * A block whose level went up (or that held nothing) is decoded at its new level, only its
 * samples (SidecarReader::DecodeBlockSamples); one whose level went down is reduced from its
 * resident samples by forward lifting (wavelet::ForwardToSamples), which is exactly the
 * decoded level for a lossless file (a quantised file's blocks are decoded again); a
 * discarded one is dropped and keeps its stand-in value. An empty volume is filled; a volume
 * filled from another sidecar must start empty. The pool is rebuilt compactly; blocks run on
 * the shared thread pool.
 */
ResidentUpdate UpdateMultiresolutionVolume(const SidecarReader & reader, const LevelSelection & selection,
                                           MultiresolutionVolume & volume, const ProgressCallback & progress = {});

} // namespace tfad

#endif
