#include "tfadSelectionDecoding.h"

#include <algorithm>
#include <cmath>

namespace tfad
{
std::uint64_t
DecodeSelection(const SidecarReader & reader, const std::vector<std::uint8_t> & levels, std::int16_t * volume,
                unsigned threads)
{
  const std::uint64_t       bytes = reader.DecodeVolume(levels, volume, 0, threads);
  const auto &              metadata = reader.Metadata();
  std::vector<std::int16_t> standIn(4096);
  for (std::size_t b = 0; b < metadata.size(); ++b)
  {
    if (levels[b] == 0)
    {
      std::fill(standIn.begin(), standIn.end(), static_cast<std::int16_t>(std::lround(metadata[b].average)));
      reader.Grid().Insert(standIn.data(), b, volume);
    }
  }
  return bytes;
}

} // namespace tfad
