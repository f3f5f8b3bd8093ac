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
    samples += tfad::MultiresolutionVolume::HeldSamples(level);
    if (level == Level::Discarded)
    {
      EXPECT_EQ(volume.Samples(b), nullptr);
      EXPECT_EQ(volume.At(b).standIn, -7);
      EXPECT_EQ(volume.RangeOf(b).low, -7);
      EXPECT_EQ(volume.RangeOf(b).high, -7);
      continue;
    }
    std::vector<std::int16_t> expected(tfad::SampleCount(level)), held(expected.size());
    reader.DecodeBlockSamples(b, level, expected.data(), volume.At(b).precision);
    tfad::MultiresolutionVolume::Load(level, volume.Samples(b), held.data());
    ASSERT_EQ(held, expected) << "block " << b;
    // The range covers what the block holds: its samples and, at L16, its apron.
    const std::int16_t * all = volume.Samples(b);
    const auto [low, high] = std::minmax_element(all, all + tfad::MultiresolutionVolume::HeldSamples(level));
    ASSERT_EQ(volume.RangeOf(b).low, *low) << "block " << b;
    ASSERT_EQ(volume.RangeOf(b).high, *high) << "block " << b;
    ASSERT_LE(*low, *std::min_element(expected.begin(), expected.end())) << "block " << b;
    ASSERT_GE(*high, *std::max_element(expected.begin(), expected.end())) << "block " << b;
  }
  EXPECT_EQ(volume.ResidentSamples(), samples);
  EXPECT_EQ(volume.MemoryBytes(), 2 * samples + reader.Grid().BlockCount() * (sizeof(tfad::MultiresolutionVolume::Entry) +
                                                                              9 * sizeof(tfad::MultiresolutionVolume::ValueRange) + 1));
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
  EXPECT_EQ(volume.ResidentSamples(), 1u + 8u + 64u + 512u + 13u * 17u * 17u * 17u); // L16: 16^3 and the apron
  ExpectResidentIsDecoded(reader, volume);
}

TEST(MultiresolutionVolume, AnL16BlocksApronHoldsTheFirstVoxelsOfTheBlocksAfterIt)
{
  // 3 x 3 x 2 blocks. Block 0 sees, after it, block 1 (x) at L16, block 3 (y) at L1, block 4
  // (x and y) discarded, blocks 9, 10, 12, 13 (z) at L16: complete. Block 1 has block 5 (x and
  // y) at L8 after it: incomplete. Block 2, at the volume's x edge, repeats its last voxel there.
  const tfad::SidecarReader reader(Sidecar(tfad::test::FreshTestFolder()));
  std::vector<Level>        levels(18, Level::L16);
  levels[3] = Level::L1;
  levels[4] = Level::Discarded;
  levels[5] = Level::L8;
  tfad::MultiresolutionVolume volume;
  tfad::UpdateMultiresolutionVolume(reader, Selection(levels), volume);
  EXPECT_TRUE(volume.HasCompleteApron(0));
  EXPECT_FALSE(volume.HasCompleteApron(1));
  EXPECT_FALSE(volume.HasCompleteApron(3)); // an L1 block has no apron
  EXPECT_FALSE(volume.HasCompleteApron(5));
  const auto held = [&](std::size_t b, std::size_t i, std::size_t j, std::size_t k) {
    return volume.Samples(b)[(k * 17 + j) * 17 + i];
  };
  std::vector<std::int16_t> full(4096);
  const auto voxel = [&](std::size_t b, std::size_t i, std::size_t j, std::size_t k) {
    reader.DecodeBlockSamples(b, Level::L16, full.data());
    return full[(k * 16 + j) * 16 + i];
  };
  for (std::size_t j = 0; j < 16; j += 5)
    for (std::size_t k = 0; k < 16; k += 3)
    {
      EXPECT_EQ(held(0, 16, j, k), voxel(1, 0, j, k));
      EXPECT_EQ(held(0, j, 16, k), volume.Samples(3)[0]); // the L1 block's value
      EXPECT_EQ(held(0, j, k, 16), voxel(9, j, k, 0));
      EXPECT_EQ(held(2, 16, j, k), voxel(2, 15, j, k)); // past the volume's blocks
    }
  EXPECT_EQ(held(0, 16, 16, 4), -7);            // block 4, discarded: its stand-in
  EXPECT_EQ(held(0, 16, 3, 16), voxel(10, 0, 3, 0));
  EXPECT_EQ(held(0, 16, 16, 16), voxel(13, 0, 0, 0));
  // Block 1: block 4 (y) discarded, block 5 (x and y) at L8: its corner column repeats block 1's own voxel.
  EXPECT_EQ(held(1, 16, 16, 7), voxel(1, 15, 15, 7));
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
