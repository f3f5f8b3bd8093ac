#include "tfadSelectionDecoding.h"

#include <algorithm>
#include <stdexcept>

namespace tfad
{
std::uint64_t
DecodeSelection(const SidecarReader & reader, const LevelSelection & selection, std::int16_t * volume,
                const ProgressCallback & progress)
{
  const std::size_t blocks = selection.levels.size();
  const bool        discards =
    std::find(selection.levels.begin(), selection.levels.end(), Level::Discarded) != selection.levels.end();
  if (discards && selection.standIns.size() != blocks)
  {
    throw std::invalid_argument("a selection that discards blocks needs their stand-in values");
  }
  const std::uint64_t       bytes = reader.DecodeVolume(selection.levels, volume, 0, progress);
  std::vector<std::int16_t> standIn(kBlockVoxels);
  for (std::size_t b = 0; b < blocks && discards; ++b)
  {
    if (selection.levels[b] == Level::Discarded)
    {
      std::fill(standIn.begin(), standIn.end(), selection.standIns[b]);
      reader.Grid().Insert(standIn.data(), b, volume);
    }
  }
  return bytes;
}

} // namespace tfad
