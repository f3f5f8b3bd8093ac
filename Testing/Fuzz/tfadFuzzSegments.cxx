// libFuzzer target, decode-only below the checksums: any bytes as a block's segments, with
// valid CRCs added, decoded with the tables of a golden file at the level and precision the
// first two bytes choose. DecodeSegments must return a result (ok or a problem) without a
// crash or a sanitizer report: this reaches the rANS and coefficient decoders, which the
// whole-file target rarely gets past the checksums to. The same block decoded in vector lanes
// beside a valid neighbour (DecodeSegmentsSideBySide) must give what DecodeSegments gives.
#include "tfadBlockCoder.h"
#include "tfadCrc32c.h"
#include "tfadLifting53.h"
#include "tfadSidecarFormat.h"

#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>

namespace
{
tfad::CodeBook
GoldenCodeBook()
{
  const std::string         path = std::string(TFAD_GOLDEN_DIR) + "/golden-lossless.tfad";
  std::ifstream             in(path, std::ios::binary);
  std::vector<std::uint8_t> file{ std::istreambuf_iterator<char>(in), {} };
  const auto header = tfad::sidecar::ParseHeader(file.data(), file.size(), file.size(), path);
  const auto & tables = header.sections[tfad::sidecar::Tables];
  const auto raw = tfad::sidecar::Inflate(file.data() + tables.offset, tables.storedLength - 4, tables.rawLength, path,
                                          "tables");
  return tfad::CodeBook::Parse(raw.data(), raw.size(), path);
}
} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  static const tfad::CodeBook book = GoldenCodeBook();
  if (size < 2 + tfad::kSegmentCount)
  {
    return 0;
  }
  const tfad::Level level = tfad::kReadLevels[data[0] % tfad::kReadLevelCount];
  const std::size_t precision = data[1] % tfad::kPrecisionCount;
  // Segment s takes data[2 + s] bytes (0: empty) of what follows, with its CRC appended.
  std::vector<std::vector<std::uint8_t>>                stored(tfad::kSegmentCount);
  tfad::StoredSegments                                  fuzzed;
  std::size_t                                           at = 2 + tfad::kSegmentCount;
  for (std::size_t s = 0; s < tfad::kSegmentCount; ++s)
  {
    const std::size_t take = std::min<std::size_t>(data[2 + s], size - at);
    if (take > 0)
    {
      stored[s].assign(data + at, data + at + take);
      const std::uint32_t crc = tfad::Crc32c(stored[s].data(), stored[s].size());
      for (unsigned n = 0; n < 4; ++n)
      {
        stored[s].push_back(static_cast<std::uint8_t>(crc >> (8 * n)));
      }
    }
    at += take;
    fuzzed.segments[s] = stored[s].data();
    fuzzed.lengths[s] = static_cast<std::uint32_t>(stored[s].size());
  }
  tfad::BlockCoefficients block;
  std::size_t             failed = 0;
  const tfad::PartProblem alone =
    tfad::DecodeSegments(fuzzed, level, precision, tfad::kDefaultLayerShifts, book, 0, block, &failed);
  // Lanes 0 and 2 an empty (all-zero) block, lane 1 the fuzzed one.
  const tfad::StoredSegments          blocks[3] = { {}, fuzzed, {} };
  tfad::BlockCoefficients             side[3];
  tfad::SegmentsDecoded               results[3];
  tfad::DecodeSegmentsSideBySide(blocks, 3, level, precision, tfad::kDefaultLayerShifts, book, 0, nullptr, side,
                                 results);
  if (results[1].problem.text != alone.text || (alone.text.empty() ? side[1] != block : results[1].failedSegment != failed) ||
      !results[0].problem.text.empty() || !results[2].problem.text.empty())
  {
    __builtin_trap();
  }
  // With the samples asked for, a block the lanes inverted holds Inverse53 of its coefficients,
  // clamped; one that they did not, its coefficients.
  std::array<std::int16_t, tfad::kBlockVoxels>     samples{};
  std::array<tfad::coefficients::LaneDestination, 3> destinations{};
  destinations[1] = { samples.data(), tfad::kBlockSide, tfad::kBlockSide, tfad::kBlockSide };
  const tfad::SampleDestinations into{ destinations.data(), tfad::kBlockSide, tfad::kBlockSide * tfad::kBlockSide };
  tfad::DecodeSegmentsSideBySide(blocks, 3, level, precision, tfad::kDefaultLayerShifts, book, 0, &into, side, results);
  bool same = results[1].problem.text == alone.text;
  if (same && alone.text.empty() && results[1].inverted)
  {
    tfad::wavelet::Inverse53(block.data(), level);
    for (std::size_t n = 0; n < tfad::kBlockVoxels; ++n)
    {
      same = same && samples[n] == std::clamp(block[n], -32768, 32767);
    }
  }
  else if (same && alone.text.empty())
  {
    same = side[1] == block;
  }
  if (!same)
  {
    __builtin_trap();
  }
  return 0;
}
