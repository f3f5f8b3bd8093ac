#ifndef tfadSelectionDecoding_h
#define tfadSelectionDecoding_h

#include "tfadSidecarReader.h"

#include <cstdint>
#include <vector>

namespace tfad
{
/** \brief Decodes a volume (x fastest) with block b at levels[b], as a selection chose.
 *
 * Discarded blocks (level 0) are not read; they hold their average, the closest single value
 * to what they were. A discarded block has no TF content over its whole value range, so its
 * average is transparent too, and interpolation at its border moves between a neighbour's
 * values and a value the block really has. Returns the block bytes read.
 */
std::uint64_t DecodeSelection(const SidecarReader & reader, const std::vector<std::uint8_t> & levels,
                              std::int16_t * volume, unsigned threads);

} // namespace tfad

#endif
