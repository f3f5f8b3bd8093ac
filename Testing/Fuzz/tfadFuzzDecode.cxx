// libFuzzer target: any bytes as a .tfad file, read from memory. Opening and decoding must
// either succeed or throw CodecError; anything else (a crash, a sanitizer report, another
// exception) is a bug. Blocks are decoded at every level and precision.
#include "tfadByteSource.h"
#include "tfadCodecError.h"
#include "tfadSidecarReader.h"

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  try
  {
    const tfad::SidecarReader reader(tfad::MakeMemorySource({ data, data + size }, "fuzz.tfad"));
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
    std::int16_t block[tfad::kBlockVoxels];
    for (std::size_t b = 0; b < levels.size(); ++b)
    {
      if (levels[b] != tfad::Level::Discarded)
      {
        reader.DecodeBlock(b, levels[b], block, (b + size) % tfad::kPrecisionCount);
      }
    }
  }
  catch (const tfad::CodecError &)
  {
  }
  return 0;
}
