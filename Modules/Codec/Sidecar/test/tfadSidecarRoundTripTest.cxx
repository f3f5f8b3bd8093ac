#include "tfadCodecError.h"
#include "tfadCrc32c.h"
#include "tfadLifting53.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarTestSupport.h"
#include "tfadThreadCountScope.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <fstream>
#include <limits>
#include <memory>

namespace
{
using tfad::test::Describe;
using tfad::test::FreshTestFolder;

std::vector<std::int16_t>
DecodeAll(const tfad::SidecarReader & reader, unsigned threads = 2)
{
  const tfad::test::ThreadCountScope scope(threads);
  const auto &                       size = reader.Header().geometry.size;
  std::vector<std::int16_t>          out(size[0] * size[1] * size[2], 12345);
  reader.DecodeVolume(tfad::Level::L16, out.data());
  return out;
}

void
ExpectLossless(const std::vector<std::int16_t> & voxels, const tfad::VolumeDescription & description,
               const std::string & path)
{
  tfad::CompressVolume(voxels.data(), description, {}, path);
  const tfad::SidecarReader reader(path);
  EXPECT_EQ(DecodeAll(reader), voxels);
  EXPECT_TRUE(reader.Header().IsLossless());
}

/** A file read through a given ReadThroughGap, counting its reads. */
class CountingSource final : public tfad::ByteSource
{
public:
  CountingSource(const std::string & path, std::uint64_t readThrough)
    : m_File(tfad::OpenFileSource(path))
    , m_ReadThrough(readThrough)
  {}
  const std::string & Name() const override { return m_File->Name(); }
  std::uint64_t       Size() const override { return m_File->Size(); }
  std::uint64_t       ReadThroughGap() const override { return m_ReadThrough; }
  Failure             ReadAt(std::uint64_t offset, std::size_t length, std::uint8_t * out) const override
  {
    ++reads;
    return m_File->ReadAt(offset, length, out);
  }
  mutable std::atomic<std::size_t> reads{ 0 };

private:
  std::unique_ptr<tfad::ByteSource> m_File;
  std::uint64_t                     m_ReadThrough;
};
} // namespace

TEST(SidecarRoundTrip, OddSizedVolumeIsBitExactWithItsGeometry)
{
  const auto path = (FreshTestFolder() / "odd.tfad").string();
  auto       description = Describe(17, 33, 5);
  description.geometry.axes = { glm::dvec3{ 0, 1, 0 }, glm::dvec3{ -1, 0, 0 }, glm::dvec3{ 0, 0, 1 } };
  description.encoding.paddingValue = -1024;
  const auto voxels = tfad::test::SmoothWithNoise({ 17, 33, 5 }, 1);
  ExpectLossless(voxels, description, path);
  const tfad::SidecarReader reader(path);
  const auto &              h = reader.Header();
  EXPECT_EQ(h.geometry.size, description.geometry.size);
  EXPECT_EQ(h.geometry.spacing, description.geometry.spacing);
  EXPECT_EQ(h.geometry.origin, description.geometry.origin);
  EXPECT_EQ(h.geometry.axes, description.geometry.axes);
  EXPECT_EQ(h.seriesInstanceUID, description.seriesInstanceUID);
  EXPECT_EQ(h.modality, "CT");
  EXPECT_EQ(h.encoding.bitsStored, 12);
  EXPECT_EQ(h.encoding.paddingValue, std::optional<int>(-1024));
  EXPECT_DOUBLE_EQ(h.encoding.rescaleIntercept, -1024);
  EXPECT_EQ(h.fingerprint, tfad::Crc32c(voxels.data(), voxels.size() * 2));
  EXPECT_EQ(reader.Grid().BlockCount(), 6u);
}

TEST(SidecarRoundTrip, HardVolumesAreBitExact)
{
  const auto folder = FreshTestFolder();
  ExpectLossless(std::vector<std::int16_t>(40 * 20 * 18, 731), Describe(40, 20, 18), (folder / "constant.tfad").string());

  std::mt19937                                 random(9);
  std::uniform_int_distribution<std::int32_t> any(-32768, 32767);
  std::vector<std::int16_t>                    noise(33 * 31 * 17);
  for (auto & v : noise)
  {
    v = static_cast<std::int16_t>(any(random));
  }
  ExpectLossless(noise, Describe(33, 31, 17), (folder / "noise.tfad").string());

  std::vector<std::int16_t> extremes(32 * 32 * 16);
  for (std::size_t n = 0; n < extremes.size(); ++n)
  {
    extremes[n] = ((n + n / 32 + n / 1024) % 2) ? 32767 : -32768;
  }
  ExpectLossless(extremes, Describe(32, 32, 16), (folder / "extremes.tfad").string());
  ExpectLossless(tfad::test::SmoothWithNoise({ 37, 29, 1 }, 4), Describe(37, 29, 1), (folder / "slice.tfad").string());
  ExpectLossless(std::vector<std::int16_t>{ -7 }, Describe(1, 1, 1), (folder / "voxel.tfad").string());
}

TEST(SidecarRoundTrip, EachLevelIsTheZeroDetailExpansion)
{
  const auto path = (FreshTestFolder() / "levels.tfad").string();
  const auto voxels = tfad::test::SmoothWithNoise({ 32, 16, 16 }, 2);
  tfad::CompressVolume(voxels.data(), Describe(32, 16, 16), {}, path);
  const tfad::SidecarReader reader(path);
  const tfad::BlockGrid &   grid = reader.Grid();
  for (const tfad::Level level : tfad::kReadLevels)
  {
    std::int32_t expected[tfad::kBlockVoxels];
    grid.Extract(voxels.data(), 1, expected);
    tfad::wavelet::Forward53(expected);
    tfad::wavelet::Inverse53(expected, level);
    std::int16_t decoded[tfad::kBlockVoxels];
    reader.DecodeBlock(1, level, decoded);
    tfad::BlockStates all;
    reader.DecodeBlockStates(1, all);
    for (std::size_t n = 0; n < tfad::kBlockVoxels; ++n)
    {
      ASSERT_EQ(decoded[n], expected[n]) << tfad::LevelName(level) << " voxel " << n;
      ASSERT_EQ(all[tfad::StateIndex({ level, tfad::kExactPrecision })][n], expected[n])
        << tfad::LevelName(level) << " voxel " << n;
    }
  }
}

TEST(SidecarRoundTrip, MetadataIsReadWithoutTouchingBlockData)
{
  const auto path = (FreshTestFolder() / "meta.tfad").string();
  const auto voxels = tfad::test::SmoothWithNoise({ 40, 35, 20 }, 3);
  tfad::CompressionOptions options;
  const auto result = tfad::CompressVolume(voxels.data(), Describe(40, 35, 20), options, path);
  const tfad::SidecarReader reader(path);
  EXPECT_EQ(reader.BytesRead(), reader.MetadataBytes());
  EXPECT_EQ(reader.MetadataBytes(), result.metadataBytes);
  EXPECT_EQ(reader.DataBytes(), result.dataBytes);
  EXPECT_EQ(result.fileBytes, std::filesystem::file_size(path));
  // Block 5 (x 2, y 1, z 0) covers x 32..39, y 16..31, z 0..15: statistics from there only.
  const tfad::BlockMetadata & m = reader.Metadata()[5];
  std::int16_t                low = std::numeric_limits<std::int16_t>::max(), high = std::numeric_limits<std::int16_t>::min();
  double                      sum = 0;
  std::size_t                 count = 0;
  for (std::size_t z = 0; z < 16; ++z)
    for (std::size_t y = 16; y < 32; ++y)
      for (std::size_t x = 32; x < 40; ++x)
      {
        const std::int16_t v = voxels[(z * 35 + y) * 40 + x];
        low = std::min(low, v);
        high = std::max(high, v);
        sum += v;
        ++count;
      }
  EXPECT_EQ(m.minimum, low);
  EXPECT_EQ(m.maximum, high);
  EXPECT_NEAR(m.average, sum / double(count), (high - low) / 510.0 + 1e-3); // 1/255 of the range, rounded
  std::uint32_t total = 0;
  for (std::size_t k = 0; k < m.segmentCount; ++k)
  {
    total += m.segments[k].count;
  }
  EXPECT_EQ(total, count); // padding never reaches the histogram
  EXPECT_GT(m.rms[4], 0.0f);
}

TEST(SidecarRoundTrip, LevelMapReadsExactlyTheSelectedPrefixes)
{
  const auto path = (FreshTestFolder() / "map.tfad").string();
  const auto voxels = tfad::test::SmoothWithNoise({ 64, 48, 32 }, 4);
  tfad::CompressVolume(voxels.data(), Describe(64, 48, 32), {}, path);
  const tfad::SidecarReader reader(path);
  const std::size_t         blocks = reader.Grid().BlockCount();
  std::vector<tfad::Level>  levels(blocks);
  const auto &              choices = tfad::kLevelsFinestFirst;
  std::uint64_t             expected = 0;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    levels[b] = choices[(b * 7) % 6];
    expected += reader.PrefixLength(b, levels[b]);
  }
  std::vector<std::int16_t> out(voxels.size(), 0);
  const std::uint64_t       before = reader.BytesRead();
  const tfad::test::ThreadCountScope two(2);
  EXPECT_EQ(reader.DecodeVolume(levels, out.data(), -999), expected);
  EXPECT_EQ(reader.BytesRead() - before, expected);
  // Discarded blocks get the fill value; full blocks are exact.
  for (std::size_t b = 0; b < blocks; ++b)
  {
    const auto c = reader.Grid().BlockCoordinates(b);
    const std::size_t n = ((c[2] * 16 + 3) * 48 + c[1] * 16 + 5) * 64 + c[0] * 16 + 7;
    if (levels[b] == tfad::Level::Discarded)
    {
      EXPECT_EQ(out[n], -999) << b;
    }
    if (levels[b] == tfad::Level::L16)
    {
      EXPECT_EQ(out[n], voxels[n]) << b;
    }
  }
  EXPECT_THROW(reader.DecodeVolume(std::vector<tfad::Level>(blocks, tfad::Level(3)), out.data(), 0), tfad::CodecError);
  EXPECT_THROW(reader.DecodeVolume(std::vector<tfad::Level>(blocks + 1, tfad::Level::L16), out.data(), 0),
               tfad::CodecError);
}

TEST(SidecarRoundTrip, ALocalDecodeReadsThroughSmallGapsAndCountsOnlyTheSegments)
{
  // Blocks at alternating levels: in the file's order (segment by segment across the blocks)
  // each segment of a row is many short runs; a file reads through the gaps between them.
  const auto path = (FreshTestFolder() / "gaps.tfad").string();
  const auto voxels = tfad::test::SmoothWithNoise({ 64, 48, 32 }, 4);
  tfad::CompressVolume(voxels.data(), Describe(64, 48, 32), {}, path);
  std::vector<tfad::Level> levels;
  std::vector<std::int16_t> expected;
  std::uint64_t            prefixes = 0;
  std::array<std::size_t, 2> reads{};
  for (const std::uint64_t readThrough : { 0u, 4096u })
  {
    auto                      counting = std::make_unique<CountingSource>(path, readThrough);
    const CountingSource &    source = *counting;
    const tfad::SidecarReader reader(std::move(counting));
    if (levels.empty())
    {
      for (std::size_t b = 0; b < reader.Grid().BlockCount(); ++b)
      {
        levels.push_back(b % 2 == 0 ? tfad::Level::L16 : tfad::Level::L2);
        prefixes += reader.PrefixLength(b, levels.back());
      }
    }
    std::vector<std::int16_t> out(voxels.size());
    const std::uint64_t       before = reader.BytesRead();
    const std::size_t         opened = source.reads;
    EXPECT_EQ(reader.DecodeVolume(levels, out.data(), 0), prefixes);
    EXPECT_EQ(reader.BytesRead() - before, prefixes);
    reads[readThrough > 0] = source.reads - opened;
    expected = expected.empty() ? out : expected;
    EXPECT_EQ(out, expected);
  }
  // 24 blocks, L16, L2, L16, L2, ..., every segment stored (noise), fewer than a work item of
  // DecodeVolume takes: without reading through, segments 0 and 1 of every block (every block
  // reads both) and block 0's segment 2 are one run, then each L16 block's segment 2 to 8 one
  // of its own; read through, at most one run per segment (an L2 block's segments between are
  // far below 4 KiB).
  ASSERT_LT(levels.size(), tfad::SidecarReader::kBlocksPerWorkItem);
  EXPECT_EQ(reads[0], 1u + 11u + 6u * 12u);
  EXPECT_LE(reads[1], tfad::kSegmentCount);
}

TEST(SidecarRoundTrip, HeldBlocksDecodeAsBlocksReadOneByOne)
{
  const auto path = (FreshTestFolder() / "held.tfad").string();
  const auto voxels = tfad::test::SmoothWithNoise({ 160, 128, 64 }, 6);
  tfad::CompressVolume(voxels.data(), Describe(160, 128, 64), {}, path);
  auto                      counting = std::make_unique<CountingSource>(path, 4096);
  const CountingSource &    source = *counting;
  const tfad::SidecarReader reader(std::move(counting));
  std::vector<std::size_t>  blocks;
  for (std::size_t b = 1; b < reader.Grid().BlockCount(); b += 2)
  {
    blocks.push_back(b);
  }
  const std::size_t                       opened = source.reads;
  const std::uint64_t                     before = reader.BytesRead();
  const tfad::SidecarReader::HeldBlocks   held = reader.ReadBlocksWhole(blocks);
  // Every other block of the volume, each segment of theirs a run through small gaps: one read a
  // segment at most, where one by one each block takes one a segment.
  EXPECT_LE(source.reads - opened, tfad::kSegmentCount);
  std::uint64_t whole = 0;
  for (const std::size_t b : blocks)
  {
    whole += reader.PrefixLength(b, tfad::Level::L16);
  }
  EXPECT_EQ(reader.BytesRead() - before, whole);
  ASSERT_EQ(held.Count(), blocks.size());
  // Decoded side by side in groups of every size up to the most, each block as read alone.
  constexpr std::size_t                most = tfad::SidecarReader::kBlocksDecodedTogether;
  ASSERT_GT(blocks.size(), 2 * most);
  auto                                 one = std::make_unique<tfad::BlockStates>();
  std::vector<tfad::BlockStates>       group(most);
  const std::size_t sizes[] = { most, 1, 17, 2, most - 1 };
  for (std::size_t first = 0, n = 0; first < blocks.size(); first += sizes[n++ % 5])
  {
    const std::size_t count = std::min(sizes[n % 5], blocks.size() - first);
    reader.DecodeBlockStates(held, first, count, group.data());
    for (std::size_t k = first; k < first + count; ++k)
    {
      reader.DecodeBlockStates(blocks[k], *one);
      ASSERT_EQ(group[k - first], *one) << "block " << blocks[k] << " in a group of " << count;
    }
  }
  EXPECT_THROW(reader.DecodeBlockStates(held, blocks.size(), 1, group.data()), tfad::CodecError);
  EXPECT_THROW(reader.DecodeBlockStates(held, 0, most + 1, group.data()), tfad::CodecError);
  EXPECT_THROW(reader.ReadBlocksWhole({ 3, 1 }), tfad::CodecError);
  EXPECT_THROW(reader.ReadBlocksWhole({ reader.Grid().BlockCount() }), tfad::CodecError);
  EXPECT_EQ(reader.ReadBlocksWhole({}).Count(), 0u);
}

TEST(SidecarRoundTrip, SameFileAndImageForAnyThreadCount)
{
  const auto folder = FreshTestFolder();
  const auto voxels = tfad::test::SmoothWithNoise({ 50, 40, 30 }, 5);
  {
    const tfad::test::ThreadCountScope one(1);
    tfad::CompressVolume(voxels.data(), Describe(50, 40, 30), {}, (folder / "1.tfad").string());
  }
  {
    const tfad::test::ThreadCountScope four(4);
    tfad::CompressVolume(voxels.data(), Describe(50, 40, 30), {}, (folder / "4.tfad").string());
  }
  std::ifstream a(folder / "1.tfad", std::ios::binary), b(folder / "4.tfad", std::ios::binary);
  EXPECT_TRUE(std::equal(std::istreambuf_iterator<char>(a), {}, std::istreambuf_iterator<char>(b)));
  const tfad::SidecarReader reader((folder / "4.tfad").string());
  EXPECT_EQ(DecodeAll(reader, 1), DecodeAll(reader, 4));
}

TEST(SidecarRoundTrip, QuantizedFileDecodesWithoutFlagsAndBoundedError)
{
  const auto path = (FreshTestFolder() / "wq.tfad").string();
  const auto voxels = tfad::test::SmoothWithNoise({ 48, 48, 32 }, 6);
  tfad::CompressionOptions lossless, wq;
  wq.quantization = { 2, 4, 8, 16 };
  const auto exact = tfad::CompressVolume(voxels.data(), Describe(48, 48, 32), lossless, path + ".exact");
  const auto lossy = tfad::CompressVolume(voxels.data(), Describe(48, 48, 32), wq, path);
  EXPECT_LT(lossy.dataBytes, exact.dataBytes / 2);
  const tfad::SidecarReader reader(path);
  EXPECT_FALSE(reader.Header().IsLossless());
  EXPECT_EQ(reader.Header().quantization, (std::array<std::uint16_t, 5>{ 1, 2, 4, 8, 16 }));
  const auto   decoded = DecodeAll(reader);
  double       squared = 0;
  for (std::size_t n = 0; n < voxels.size(); ++n)
  {
    squared += double(decoded[n] - voxels[n]) * double(decoded[n] - voxels[n]);
  }
  const double rmse = std::sqrt(squared / double(voxels.size()));
  EXPECT_GT(rmse, 0.5);
  EXPECT_LT(rmse, 12.0); // below the noise (sigma 12) that the coarse steps remove
}

TEST(SidecarRoundTrip, FailedCompressionLeavesNoFileAndKeepsAnOldOne)
{
  const auto folder = FreshTestFolder();
  const auto voxels = tfad::test::SmoothWithNoise({ 16, 16, 16 }, 7);
  EXPECT_THROW(tfad::CompressVolume(voxels.data(), Describe(16, 16, 16), {}, (folder / "no/such/x.tfad").string()),
               tfad::CodecError);
  const auto existing = folder / "old.tfad";
  std::ofstream(existing) << "previous";
  tfad::CompressionOptions bad;
  bad.quantization = { 1, 0, 1, 1 };
  EXPECT_THROW(tfad::CompressVolume(voxels.data(), Describe(16, 16, 16), bad, existing.string()), std::invalid_argument);
  EXPECT_EQ(std::filesystem::file_size(existing), 8u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()), 1);
}

TEST(SidecarRoundTrip, RegionsAtEveryLevelAreTheBlocksLowPassSamples)
{
  const auto path = (FreshTestFolder() / "region.tfad").string();
  const std::array<std::size_t, 3> size{ 37, 20, 18 }; // edge blocks partly padding on every axis
  const auto                       voxels = tfad::test::SmoothWithNoise(size, 6);
  tfad::CompressVolume(voxels.data(), Describe(size[0], size[1], size[2]), {}, path);
  const tfad::SidecarReader reader(path);

  // L16: any box is the box of the stored volume, exactly.
  const std::array<std::size_t, 3> start{ 13, 3, 15 }, box{ 21, 14, 3 };
  std::vector<std::int16_t>        region(box[0] * box[1] * box[2]);
  reader.DecodeRegion(tfad::Level::L16, start, box, region.data());
  for (std::size_t z = 0; z < box[2]; ++z)
    for (std::size_t y = 0; y < box[1]; ++y)
      for (std::size_t x = 0; x < box[0]; ++x)
        ASSERT_EQ(region[(z * box[1] + y) * box[0] + x],
                  voxels[((z + start[2]) * size[1] + y + start[1]) * size[0] + x + start[0]]);

  // L8, L4, L1: the whole volume is ceil(size / r) samples; block b's samples are the corner
  // of its coefficients after InverseToSamples.
  for (const tfad::Level level : { tfad::Level::L8, tfad::Level::L4, tfad::Level::L1 })
  {
    const auto        reduced = reader.SizeAt(level);
    const std::size_t r = tfad::kBlockSide / tfad::Side(level), side = tfad::Side(level);
    EXPECT_EQ(reduced, (std::array<std::size_t, 3>{ (37 + r - 1) / r, (20 + r - 1) / r, (18 + r - 1) / r }));
    std::vector<std::int16_t> all(reduced[0] * reduced[1] * reduced[2], 12345);
    const std::uint64_t       before = reader.BytesRead();
    const std::uint64_t       bytes = reader.DecodeRegion(level, { 0, 0, 0 }, reduced, all.data());
    EXPECT_EQ(reader.BytesRead() - before, bytes);
    std::uint64_t prefixes = 0;
    for (std::size_t b = 0; b < reader.Grid().BlockCount(); ++b)
    {
      prefixes += reader.PrefixLength(b, level);
      const auto   c = reader.Grid().BlockCoordinates(b);
      std::int32_t expected[tfad::kBlockVoxels];
      reader.Grid().Extract(voxels.data(), b, expected);
      tfad::wavelet::Forward53(expected);
      tfad::wavelet::InverseToSamples(expected, level);
      for (std::size_t z = 0; z < side && c[2] * side + z < reduced[2]; ++z)
        for (std::size_t y = 0; y < side && c[1] * side + y < reduced[1]; ++y)
          for (std::size_t x = 0; x < side && c[0] * side + x < reduced[0]; ++x)
            ASSERT_EQ(all[((c[2] * side + z) * reduced[1] + c[1] * side + y) * reduced[0] + c[0] * side + x],
                      expected[(z * 16 + y) * 16 + x])
              << tfad::LevelName(level) << " block " << b;
    }
    EXPECT_EQ(bytes, prefixes); // every block touched once, at its prefix for the level
  }
  // A block's L1 sample is the constant its zero-detail expansion to 16^3 holds.
  std::vector<std::int16_t> one(1);
  reader.DecodeRegion(tfad::Level::L1, { 1, 0, 1 }, { 1, 1, 1 }, one.data());
  std::int16_t expanded[tfad::kBlockVoxels];
  reader.DecodeBlock(reader.Grid().BlockCounts()[0] * reader.Grid().BlockCounts()[1] + 1, tfad::Level::L1, expanded);
  EXPECT_EQ(one[0], expanded[0]);
  EXPECT_EQ(one[0], expanded[tfad::kBlockVoxels - 1]);

  std::vector<std::int16_t> scratch(64);
  EXPECT_THROW(reader.DecodeRegion(tfad::Level::L8, { 18, 0, 0 }, { 2, 1, 1 }, scratch.data()), tfad::CodecError);
  EXPECT_THROW(reader.DecodeRegion(tfad::Level::L8, { 0, 0, 0 }, { 0, 1, 1 }, scratch.data()), tfad::CodecError);
}

TEST(SidecarRoundTrip, TheCompactMetadataRecordRoundsWithinItsStatedSteps)
{
  // A block: 3000 voxels of soft tissue, 60 of bone, 6 of metal (a bin below 1/128 of the voxels).
  std::vector<std::int16_t> values;
  std::mt19937              random(4);
  std::normal_distribution<double> tissue(40, 15);
  for (int n = 0; n < 3000; ++n)
  {
    values.push_back(static_cast<std::int16_t>(tissue(random)));
  }
  values.insert(values.end(), 60, 900);
  values.insert(values.end(), 6, 3000);
  tfad::BlockMetadata m = tfad::DescribeValues(values.data(), values.size());
  const auto          bins = tfad::EqualWidthHistogram(values.data(), values.size());
  m.segmentCount = static_cast<std::uint8_t>(bins.size());
  std::copy(bins.begin(), bins.end(), m.segments.begin());
  m.rms = { 0, 3.5f, 12.25f, 40, 0.4f };
  m.layerErrorRms = { { { 2.3f, 0.5f }, { 4.6f, 1.1f } } };
  std::uint8_t record[tfad::sidecar::kMetadataRecordSize];
  tfad::sidecar::WriteMetadataRecord(m, record);
  const tfad::BlockMetadata back = tfad::sidecar::ReadMetadataRecord(record, 0, values.size(), "x.tfad");
  EXPECT_EQ(back.minimum, m.minimum);
  EXPECT_EQ(back.maximum, m.maximum);
  EXPECT_NEAR(back.average, m.average, (m.maximum - m.minimum) / 510.0);
  for (std::size_t part = 1; part < tfad::kReadLevelCount; ++part) // 16 log2(1 + rms), rounded
  {
    EXPECT_NEAR(std::log2(1 + back.rms[part]), std::log2(1 + m.rms[part]), 1.0 / 32 + 1e-6) << part;
  }
  EXPECT_NEAR(std::log2(1 + back.layerErrorRms[1][0]), std::log2(1 + 4.6), 1.0 / 32 + 1e-6);
  ASSERT_EQ(back.segmentCount, m.segmentCount);
  std::uint32_t total = 0;
  for (std::size_t k = 0; k < back.segmentCount; ++k)
  {
    EXPECT_EQ(back.segments[k].low, m.segments[k].low);
    EXPECT_EQ(back.segments[k].high, m.segments[k].high);
    EXPECT_EQ(back.segments[k].count == 0, m.segments[k].count == 0) << k; // empty stays empty
    if (m.segments[k].count >= values.size() / 128)
    {
      EXPECT_LT(std::abs(std::log2(double(back.segments[k].count) / m.segments[k].count)), 0.5) << k;
    }
    total += back.segments[k].count;
  }
  EXPECT_EQ(total, values.size());
  EXPECT_GT(back.segments[back.segmentCount - 1].count, 0u); // the metal keeps a share
}

TEST(SidecarRoundTrip, ACorruptMetadataRecordIsRefused)
{
  std::uint8_t record[tfad::sidecar::kMetadataRecordSize] = {};
  const auto   refused = [&] {
    try
    {
      tfad::sidecar::ReadMetadataRecord(record, 7, 100, "x.tfad");
    }
    catch (const tfad::CodecError & e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused(), "x.tfad: metadata: block 7: the histogram is empty");
  record[13] = 0x0F; // one full bin: a constant block
  EXPECT_EQ(refused(), "accepted");
  record[14] = 0x01; // bin 2 of a range with one bin
  EXPECT_EQ(refused(), "x.tfad: metadata: block 7: a histogram bin beyond the range");
  record[14] = 0;
  record[0] = 0xFF; // minimum 32767 ...
  record[1] = 0x7F;
  record[2] = 1; // ... and a range of 1
  EXPECT_EQ(refused(), "x.tfad: metadata: block 7: maximum beyond the stored value range");
}

TEST(SidecarRoundTrip, InMemoryCompressionGivesTheFileBytes)
{
  const auto                    folder = FreshTestFolder();
  const auto                    voxels = tfad::test::SmoothWithNoise({ 37, 20, 18 }, 5);
  const tfad::VolumeDescription description = Describe(37, 20, 18);
  const std::string             path = (folder / "v.tfad").string();
  const auto                    onDisk = tfad::CompressVolume(voxels.data(), description, {}, path);
  std::vector<std::uint8_t>     bytes;
  const auto                    inMemory = tfad::CompressVolumeToMemory(voxels.data(), description, {}, bytes);
  std::ifstream                 in(path, std::ios::binary);
  const std::vector<std::uint8_t> file(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(bytes, file);
  EXPECT_EQ(inMemory.fileBytes, onDisk.fileBytes);
  const tfad::SidecarReader reader(tfad::MakeMemorySource(std::move(bytes), "memory"));
  EXPECT_EQ(DecodeAll(reader), voxels);
}
