// libFuzzer target: any bytes as a .tfad file. Opening and decoding must either succeed or
// throw CodecError; anything else (a crash, a sanitizer report, another exception) is a bug.
#include "tfadCodecError.h"
#include "tfadFuzzSupport.h"
#include "tfadSidecarReader.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  static tfad::fuzz::MemoryFile file;
  if (!file.Assign(data, size))
  {
    return 0;
  }
  try
  {
    const tfad::SidecarReader reader(file.Path());
    const auto &              s = reader.Header().geometry.size;
    if (s[0] * s[1] * s[2] > (std::size_t(1) << 24))
    {
      return 0; // a valid header for a huge volume: decoding it would only test memory
    }
    std::vector<std::int16_t> volume(s[0] * s[1] * s[2]);
    std::vector<tfad::Level> levels(reader.Grid().BlockCount());
    for (std::size_t b = 0; b < levels.size(); ++b)
    {
      levels[b] = tfad::kLevelsFinestFirst[(b + size) % tfad::kLevelsFinestFirst.size()];
    }
    reader.DecodeVolume(levels, volume.data(), 0);
  }
  catch (const tfad::CodecError &)
  {
  }
  return 0;
}
