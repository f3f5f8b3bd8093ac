#ifndef tfadSelectionDecoding_h
#define tfadSelectionDecoding_h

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

} // namespace tfad

#endif
