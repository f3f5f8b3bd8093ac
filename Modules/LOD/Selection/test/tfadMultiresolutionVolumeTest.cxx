#include "tfadSelectionDecoding.h"
#include "tfadSidecarWriter.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
using tfad::Level;

/** A 40 x 36 x 20 volume (3 x 3 x 2 blocks, edge blocks partly padding), smooth plus a hash. */
std::string
Sidecar(const std::filesystem::path & folder, const std::array<std::uint16_t, 4> & steps = { 1, 1, 1, 1 })
{
  tfad::VolumeDescription volume;
  volume.geometry.size = { 40, 36, 20 };
  std::vector<std::int16_t> voxels;
  std::uint32_t             hash = 7;
  for (std::size_t z = 0; z < 20; ++z)
    for (std::size_t y = 0; y < 36; ++y)
      for (std::size_t x = 0; x < 40; ++x)
      {
        hash = hash * 1664525u + 1013904223u;
        voxels.push_back(static_cast<std::int16_t>(900 + 300 * std::sin(0.2 * double(x) + 0.1 * double(y * z)) +
                                                   double(hash >> 27)));
      }
  tfad::CompressionOptions options;
  options.quantization = steps;
  const auto path = (folder / (steps[3] == 1 ? "lossless.tfad" : "wq.tfad")).string();
  tfad::CompressVolume(voxels.data(), volume, options, path);
  return path;
}

tfad::LevelSelection
Selection(const std::vector<Level> & levels, const std::vector<std::uint8_t> & precisions = {})
{
  tfad::LevelSelection selection;
  selection.levels = levels;
  selection.precisions = precisions;
  selection.standIns.assign(levels.size(), -7);
  selection.Count();
  return selection;
}

/** Every resident block equals what decoding its samples at its level gives. */
void
ExpectResidentIsDecoded(const tfad::SidecarReader & reader, const tfad::MultiresolutionVolume & volume)
{
  std::size_t samples = 0;
  for (std::size_t b = 0; b < reader.Grid().BlockCount(); ++b)
  {
    const Level level = volume.LevelOf(b);
    samples += tfad::SampleCount(level);
    if (level == Level::Discarded)
    {
      EXPECT_EQ(volume.Samples(b), nullptr);
      EXPECT_EQ(volume.At(b).standIn, -7);
      EXPECT_EQ(volume.RangeOf(b).low, -7);
      EXPECT_EQ(volume.RangeOf(b).high, -7);
      continue;
    }
    std::vector<std::int16_t> expected(tfad::SampleCount(level));
    reader.DecodeBlockSamples(b, level, expected.data(), volume.At(b).precision);
    ASSERT_TRUE(std::equal(expected.begin(), expected.end(), volume.Samples(b))) << "block " << b;
    const auto [low, high] = std::minmax_element(expected.begin(), expected.end());
    ASSERT_EQ(volume.RangeOf(b).low, *low) << "block " << b;
    ASSERT_EQ(volume.RangeOf(b).high, *high) << "block " << b;
  }
  EXPECT_EQ(volume.ResidentSamples(), samples);
  EXPECT_EQ(volume.MemoryBytes(), 2 * samples + reader.Grid().BlockCount() * (sizeof(tfad::MultiresolutionVolume::Entry) + sizeof(tfad::MultiresolutionVolume::ValueRange)));
}
} // namespace

TEST(MultiresolutionVolume, FilledWithTheSelectedSamplesOnly)
{
  const tfad::SidecarReader reader(Sidecar(tfad::test::FreshTestFolder()));
  ASSERT_EQ(reader.Grid().BlockCount(), 18u);
  std::vector<Level> levels(18, Level::L16);
  levels[0] = Level::Discarded;
  levels[1] = Level::L1;
  levels[2] = Level::L2;
  levels[3] = Level::L4;
  levels[4] = Level::L8;
  tfad::MultiresolutionVolume volume;
  const std::uint64_t         before = reader.BytesRead();
  const tfad::ResidentUpdate  update = tfad::UpdateMultiresolutionVolume(reader, Selection(levels), volume);
  EXPECT_EQ(update.decoded, 17u);
  EXPECT_EQ(update.kept, 1u); // the discarded block was discarded before too
  EXPECT_EQ(update.reduced + update.dropped, 0u);
  std::uint64_t prefixes = 0;
  for (std::size_t b = 0; b < 18; ++b)
  {
    prefixes += reader.PrefixLength(b, levels[b]);
  }
  EXPECT_EQ(update.bytesRead, prefixes);
  EXPECT_EQ(reader.BytesRead() - before, prefixes);
  EXPECT_EQ(volume.ResidentSamples(), 1u + 8u + 64u + 512u + 13u * 4096u);
  ExpectResidentIsDecoded(reader, volume);
}

TEST(MultiresolutionVolume, AnUpdateDecodesWhatWentUpAndReducesWhatWentDown)
{
  const tfad::SidecarReader   reader(Sidecar(tfad::test::FreshTestFolder()));
  tfad::MultiresolutionVolume volume;
  std::vector<Level>          first(18, Level::L8), second(18, Level::L8);
  first[0] = Level::L16;
  first[1] = Level::L16;
  first[2] = Level::L4;
  first[3] = Level::L1;
  first[4] = Level::Discarded;
  tfad::UpdateMultiresolutionVolume(reader, Selection(first), volume);

  second[0] = Level::L2;        // 16 -> 2: reduced
  second[1] = Level::Discarded; // dropped
  second[2] = Level::L16;       // 4 -> 16: decoded
  second[3] = Level::L1;        // kept
  second[4] = Level::L4;        // from nothing: decoded
  second[5] = Level::L1;        // 8 -> 1: reduced
  const std::uint64_t        before = reader.BytesRead();
  const tfad::ResidentUpdate update = tfad::UpdateMultiresolutionVolume(reader, Selection(second), volume);
  EXPECT_EQ(update.decoded, 2u);
  EXPECT_EQ(update.reduced, 2u);
  EXPECT_EQ(update.dropped, 1u);
  EXPECT_EQ(update.kept, 13u);
  EXPECT_EQ(update.bytesRead, reader.PrefixLength(2, Level::L16) + reader.PrefixLength(4, Level::L4));
  EXPECT_EQ(reader.BytesRead() - before, update.bytesRead);
  ExpectResidentIsDecoded(reader, volume); // reducing gives exactly the decoded level

  // The same selection again changes nothing and reads nothing.
  const tfad::ResidentUpdate again = tfad::UpdateMultiresolutionVolume(reader, Selection(second), volume);
  EXPECT_EQ(again.kept, 18u);
  EXPECT_EQ(again.bytesRead, 0u);
}

TEST(MultiresolutionVolume, AQuantisedFileIsDecodedAgainRatherThanReduced)
{
  const tfad::SidecarReader   reader(Sidecar(tfad::test::FreshTestFolder(), { 2, 4, 8, 16 }));
  tfad::MultiresolutionVolume volume;
  tfad::UpdateMultiresolutionVolume(reader, Selection(std::vector<Level>(18, Level::L16)), volume);
  const tfad::ResidentUpdate update =
    tfad::UpdateMultiresolutionVolume(reader, Selection(std::vector<Level>(18, Level::L4)), volume);
  EXPECT_EQ(update.reduced, 0u);
  EXPECT_EQ(update.decoded, 18u);
  ExpectResidentIsDecoded(reader, volume);
}

TEST(MultiresolutionVolume, PrecisionsAreReducedWhereTheResidentSamplesHoldThemAndDecodedElsewhere)
{
  const tfad::SidecarReader   reader(Sidecar(tfad::test::FreshTestFolder()));
  tfad::MultiresolutionVolume volume;
  std::vector<Level>          levels(18, Level::L16);
  std::vector<std::uint8_t>   precisions(18, 2);
  precisions[0] = 1;
  precisions[1] = 0;
  levels[2] = Level::L8;
  precisions[2] = 0;
  tfad::UpdateMultiresolutionVolume(reader, Selection(levels, precisions), volume);
  ExpectResidentIsDecoded(reader, volume);

  std::vector<Level>        next = levels;
  std::vector<std::uint8_t> finer = precisions;
  finer[0] = 0;                         // (16, 1) -> (16, 0): reduced, the layer dropped again
  finer[1] = 2;                         // (16, 0) -> (16, 2): decoded, the layers were never read
  next[2] = Level::L16;                 // (8, 0) -> (16, 0): decoded
  next[3] = Level::L8;                  // (16, 2) -> (8, 1): reduced
  finer[3] = 1;
  next[4] = Level::L4;                  // (16, 2) -> L4: reduced
  const tfad::ResidentUpdate update = tfad::UpdateMultiresolutionVolume(reader, Selection(next, finer), volume);
  EXPECT_EQ(update.reduced, 3u);
  EXPECT_EQ(update.decoded, 2u);
  EXPECT_EQ(update.kept, 13u);
  EXPECT_EQ(update.bytesRead, reader.PrefixLength(1, Level::L16, 2) + reader.PrefixLength(2, Level::L16, 0));
  ExpectResidentIsDecoded(reader, volume); // every reduction is exactly the decoded state
}
