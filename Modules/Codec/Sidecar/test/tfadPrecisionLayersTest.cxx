// Precision layers: every (level, precision) a block can be read at decodes to the stated
// reconstruction, reads exactly its segments, and the coarse layers are the WQ quantiser.
#include "tfadBlockCoder.h"
#include "tfadCoefficientCoder.h"
#include "tfadCrc32c.h"
#include "tfadLifting53.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace
{
using tfad::test::Describe;
using tfad::test::FreshTestFolder;

/** The stated reconstruction of a block at (level, precision): the 5/3 coefficients, L8's and
 *  L16's shifted by the layer's shift and put back at the midpoint of the bits left out, zero
 *  beyond the level, inverse transform, clamped to int16. */
std::vector<std::int16_t>
Expected(const std::vector<std::int16_t> & voxels, const tfad::BlockGrid & grid, std::size_t block, tfad::Level level,
         std::size_t precision, const tfad::LayerShifts & shifts)
{
  std::int32_t coefficients[tfad::kBlockVoxels];
  grid.Extract(voxels.data(), block, coefficients);
  tfad::wavelet::Forward53(coefficients);
  for (std::size_t part = 3; part < tfad::kReadLevelCount; ++part)
  {
    const unsigned shift = tfad::ShiftAfter(shifts, part, precision);
    for (std::uint16_t position : tfad::wavelet::PartScan(part))
    {
      const std::int32_t kept = tfad::coefficients::Shifted(coefficients[position], shift);
      const std::int32_t middle = ((1 << shift) - 1) / 2;
      coefficients[position] = kept > 0 ? kept * (1 << shift) + middle : kept < 0 ? kept * (1 << shift) - middle : 0;
    }
  }
  tfad::wavelet::Inverse53(coefficients, level);
  std::vector<std::int16_t> out(tfad::kBlockVoxels);
  for (std::size_t n = 0; n < tfad::kBlockVoxels; ++n)
  {
    out[n] = static_cast<std::int16_t>(std::clamp(coefficients[n], -32768, 32767));
  }
  return out;
}

void
ExpectEveryStateDecodes(const std::vector<std::int16_t> & voxels, const std::array<std::size_t, 3> & size,
                        const tfad::LayerShifts & shifts, const std::string & name)
{
  const auto               path = (FreshTestFolder() / (name + ".tfad")).string();
  tfad::CompressionOptions options;
  options.layerShifts = shifts;
  tfad::CompressVolume(voxels.data(), Describe(size[0], size[1], size[2]), options, path);
  const tfad::SidecarReader reader(path);
  EXPECT_EQ(reader.Header().layerShifts, shifts);
  const std::size_t                 blocks = reader.Grid().BlockCount();
  std::vector<tfad::Level>          levels(blocks);
  std::vector<std::uint8_t>         precisions(blocks);
  std::vector<std::int16_t>         expectedVolume(voxels.size());
  for (std::size_t b = 0; b < blocks; ++b)
  {
    tfad::BlockStates states;
    reader.DecodeBlockStates(b, states);
    for (std::size_t n = 0; n < tfad::kReadStateCount; ++n)
    {
      const tfad::BlockState state = tfad::kReadStates[n];
      ASSERT_EQ(tfad::StateIndex(state), n);
      ASSERT_TRUE(std::equal(states[n].begin(), states[n].end(),
                             Expected(voxels, reader.Grid(), b, state.level, state.precision, shifts).begin()))
        << name << " block " << b << " state " << n;
    }
    // A volume with a different state in every block.
    const tfad::BlockState state = tfad::kReadStates[(b * 5 + 2) % tfad::kReadStateCount];
    levels[b] = state.level;
    precisions[b] = state.precision;
    reader.Grid().Insert(states[(b * 5 + 2) % tfad::kReadStateCount].data(), b, expectedVolume.data());
  }
  std::vector<std::int16_t> volume(voxels.size());
  reader.DecodeVolume(levels, precisions, volume.data(), 0);
  ASSERT_EQ(volume, expectedVolume) << name;
  for (std::size_t b = 0; b < blocks; ++b)
    for (const tfad::Level level : tfad::kReadLevels)
      for (std::size_t precision = 0; precision < tfad::kPrecisionCount; ++precision)
      {
        std::vector<std::int16_t> decoded(tfad::kBlockVoxels);
        const std::uint64_t       before = reader.BytesRead();
        reader.DecodeBlock(b, level, decoded.data(), precision);
        ASSERT_EQ(reader.BytesRead() - before, reader.PrefixLength(b, level, precision));
        ASSERT_EQ(decoded, Expected(voxels, reader.Grid(), b, level, precision, shifts))
          << name << " block " << b << " " << tfad::LevelName(level) << " precision " << precision;
      }
}
} // namespace

TEST(PrecisionLayers, EveryLevelAndPrecisionOfHardVolumesDecodesToItsStatedReconstruction)
{
  std::mt19937                                 random(5);
  std::uniform_int_distribution<std::int32_t> any(-32768, 32767);
  std::vector<std::int16_t>                    noise(19 * 17 * 18);
  for (auto & v : noise)
  {
    v = static_cast<std::int16_t>(any(random));
  }
  std::vector<std::int16_t> checkerboard(16 * 16 * 16), spikes(16 * 16 * 16, -1000);
  for (std::size_t n = 0; n < checkerboard.size(); ++n)
  {
    checkerboard[n] = ((n + n / 16 + n / 256) % 2) ? 32767 : -32768;
  }
  for (std::size_t n : { 0, 17, 273, 4095, 2000 })
  {
    spikes[n] = n % 2 ? 32767 : -32768;
  }
  std::vector<std::int16_t> range(16 * 16 * 16); // every stored value of a 12-bit range in one block
  for (std::size_t n = 0; n < range.size(); ++n)
  {
    range[n] = static_cast<std::int16_t>(n * 37 % 4096 - 1024);
  }
  for (const auto & shifts : { tfad::kDefaultLayerShifts, tfad::LayerShifts{ { { 4, 0, 0 }, { 8, 4, 0 } } } })
  {
    ExpectEveryStateDecodes(noise, { 19, 17, 18 }, shifts, "noise");
    ExpectEveryStateDecodes(checkerboard, { 16, 16, 16 }, shifts, "checkerboard");
    ExpectEveryStateDecodes(spikes, { 16, 16, 16 }, shifts, "spikes");
    ExpectEveryStateDecodes(range, { 16, 16, 16 }, shifts, "range");
    ExpectEveryStateDecodes(std::vector<std::int16_t>(20 * 3 * 5, 731), { 20, 3, 5 }, shifts, "constant");
    ExpectEveryStateDecodes(std::vector<std::int16_t>{ -32768 }, { 1, 1, 1 }, shifts, "voxel");
    ExpectEveryStateDecodes(tfad::test::SmoothWithNoise({ 33, 17, 9 }, 8), { 33, 17, 9 }, shifts, "smooth");
  }
}

TEST(PrecisionLayers, CoarseAndFineLayersReadAsTheWqFilesOfTheirSteps)
{
  // Layers drop 5, 2, 0 bits of L8 and 6, 3, 0 of L16 (the default): at precision 0 the
  // lossless file reads as a WQ file with steps 1, 1, 32, 64 (L2, L4, L8, L16), at precision 1
  // as one with 1, 1, 4, 8.
  ASSERT_EQ(tfad::kDefaultLayerShifts, (tfad::LayerShifts{ { { 5, 2, 0 }, { 6, 3, 0 } } }));
  const auto folder = FreshTestFolder();
  const auto voxels = tfad::test::SmoothWithNoise({ 40, 24, 20 }, 6);
  tfad::CompressVolume(voxels.data(), Describe(40, 24, 20), {}, (folder / "layers.tfad").string());
  const tfad::SidecarReader layers((folder / "layers.tfad").string());
  const std::array<std::array<std::uint16_t, 4>, 2> steps{ { { 1, 1, 32, 64 }, { 1, 1, 4, 8 } } };
  for (std::size_t precision = 0; precision < 2; ++precision)
  {
    tfad::CompressionOptions wq;
    wq.quantization = steps[precision];
    wq.layerShifts = tfad::kNoLayerShifts;
    const auto path = (folder / ("wq" + std::to_string(precision) + ".tfad")).string();
    tfad::CompressVolume(voxels.data(), Describe(40, 24, 20), wq, path);
    const tfad::SidecarReader quantized(path);
    for (std::size_t b = 0; b < layers.Grid().BlockCount(); ++b)
    {
      for (const tfad::Level level : { tfad::Level::L8, tfad::Level::L16 })
      {
        std::int16_t fromLayers[tfad::kBlockVoxels], fromWq[tfad::kBlockVoxels];
        layers.DecodeBlock(b, level, fromLayers, precision);
        quantized.DecodeBlock(b, level, fromWq);
        ASSERT_TRUE(std::equal(fromLayers, fromLayers + tfad::kBlockVoxels, fromWq))
          << "block " << b << " " << tfad::LevelName(level) << " precision " << precision;
      }
    }
  }
}

TEST(PrecisionLayers, ALowerPrecisionReadsFewerBytesAndL16IsOnePrefix)
{
  const auto path = (FreshTestFolder() / "bytes.tfad").string();
  const auto voxels = tfad::test::SmoothWithNoise({ 32, 32, 16 }, 9);
  const auto result = tfad::CompressVolume(voxels.data(), Describe(32, 32, 16), {}, path);
  const tfad::SidecarReader reader(path);
  std::uint64_t             total = 0;
  for (std::size_t b = 0; b < reader.Grid().BlockCount(); ++b)
  {
    EXPECT_LT(reader.PrefixLength(b, tfad::Level::L16, 0), reader.PrefixLength(b, tfad::Level::L16, 1));
    EXPECT_LT(reader.PrefixLength(b, tfad::Level::L16, 1), reader.PrefixLength(b, tfad::Level::L16, 2));
    EXPECT_LT(reader.PrefixLength(b, tfad::Level::L8, 0), reader.PrefixLength(b, tfad::Level::L8, 2));
    EXPECT_EQ(reader.PrefixLength(b, tfad::Level::L4, 0), reader.PrefixLength(b, tfad::Level::L4, 2));
    // (L16, p) is the segments before L8's layer p + 1: one contiguous range.
    std::uint64_t prefix = 0;
    for (std::size_t s = 0; s < 5 + 2 * 1; ++s)
    {
      prefix += reader.SegmentLength(b, s);
    }
    EXPECT_EQ(reader.PrefixLength(b, tfad::Level::L16, 1), prefix);
    total += reader.PrefixLength(b, tfad::Level::L16);
  }
  EXPECT_EQ(total, result.dataBytes);
  std::uint64_t segments = 0;
  for (std::uint64_t bytes : result.segmentBytes)
  {
    segments += bytes;
  }
  EXPECT_EQ(segments, result.dataBytes);
}

TEST(PrecisionLayers, InvalidShiftsAreRefused)
{
  const std::vector<std::int16_t> voxels(8, 0);
  tfad::CompressionOptions        options;
  options.layerShifts = { { { 3, 1, 1 }, { 4, 2, 0 } } };
  const auto path = (FreshTestFolder() / "refused.tfad").string();
  try
  {
    tfad::CompressVolume(voxels.data(), Describe(2, 2, 2), options, path);
    FAIL() << "accepted";
  }
  catch (const std::invalid_argument & e)
  {
    EXPECT_STREQ(e.what(), "precision layers: the last layer must restore every bit (shift 0)");
  }
  options.layerShifts = { { { 3, 1, 0 }, { 9, 4, 0 } } };
  EXPECT_THROW(tfad::CompressVolume(voxels.data(), Describe(2, 2, 2), options, path), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(PrecisionLayers, ACraftedCoefficientBeyondTheRangeIsCorruptionNotOverflow)
{
  // A coarse L16 layer holding 2^24 - 1 (legal symbols, a valid checksum), which no int16
  // volume gives: scaling it back by its shift, or by an empty refinement, would overflow.
  tfad::BlockCoefficients coarse{};
  coarse[tfad::kBlockVoxels - 1] = (1 << 24) - 1;
  const auto &                       scan = tfad::PartCodingScan(4);
  tfad::coefficients::ContextHistograms histograms{};
  tfad::coefficients::CountSymbols(coarse.data(), scan.data(), scan.size(), tfad::PartCodingRowLength(4), histograms);
  std::vector<std::vector<std::uint16_t>> frequencies(tfad::CodeBook::kTableCount,
                                                      std::vector<std::uint16_t>(tfad::coefficients::kSymbolCount));
  for (unsigned c = 0; c < tfad::coefficients::kContexts; ++c)
  {
    frequencies[tfad::CodeBook::Index(4, c)] = tfad::rans::FrequencyTable::Normalize(
      std::vector<std::uint64_t>(histograms[c].begin(), histograms[c].end()));
  }
  const tfad::CodeBook book(std::move(frequencies));
  tfad::rans::Encoder  encoder;
  tfad::coefficients::Encode(coarse.data(), scan.data(), scan.size(), tfad::PartCodingRowLength(4), book.Tables(4), encoder);
  std::vector<std::uint8_t> bytes;
  encoder.Finish(bytes);
  const std::uint32_t crc = tfad::Crc32c(bytes.data(), bytes.size());
  for (unsigned n = 0; n < 4; ++n)
  {
    bytes.push_back(static_cast<std::uint8_t>(crc >> (8 * n)));
  }
  tfad::StoredSegments stored;
  stored.segments[4] = bytes.data();
  stored.lengths[4] = static_cast<std::uint32_t>(bytes.size());
  for (std::size_t precision = 0; precision < tfad::kPrecisionCount; ++precision)
  {
    tfad::BlockCoefficients decoded;
    std::size_t             failed = 0;
    const tfad::PartProblem problem = tfad::DecodeSegments(stored, tfad::Level::L16, precision,
                                                           tfad::kDefaultLayerShifts, book, 0, decoded, &failed);
    EXPECT_EQ(problem.code, tfad::CodecErrorCode::Corrupt) << precision;
    EXPECT_EQ(problem.text, "a coefficient beyond the coder's range") << precision;
    EXPECT_EQ(tfad::kSegments[failed].part, 4u) << precision;
  }
  // The encoder refuses such coefficients instead of writing them.
  tfad::BlockCoefficients exact{};
  exact[tfad::kBlockVoxels - 1] = ((1 << 24) - 1) * 16;
  tfad::SegmentHistograms all{};
  EXPECT_THROW(tfad::CountBlock(exact, tfad::kDefaultLayerShifts, all), std::out_of_range);
}

TEST(PrecisionLayers, RowContextsAreTheContextsOfEachCoefficient)
{
  // The coding scans of L8 and L16 are row scans; every row's contexts, computed in vectors, are
  // what Context gives each coefficient, on random blocks from zero to the coder's range.
  EXPECT_EQ(tfad::PartCodingRowLength(3), 4u);
  EXPECT_EQ(tfad::PartCodingRowLength(4), 8u);
  EXPECT_EQ(tfad::PartCodingRowLength(2), 1u); // rows of 2: one context at a time
  std::mt19937 random(11);
  for (const int magnitudeBits : { 1, 4, 9, 12, 23 })
  {
    std::uniform_int_distribution<std::int32_t> value(-((1 << magnitudeBits) - 1), (1 << magnitudeBits) - 1);
    std::vector<std::int32_t>                   block(tfad::coefficients::kNoNeighbour + 1, 0);
    std::generate(block.begin(), block.end() - 1, [&] { return random() % 3 == 0 ? 0 : value(random); });
    for (const std::size_t part : { 3, 4 })
    {
      const auto &      scan = tfad::PartCodingScan(part);
      const std::size_t length = tfad::PartCodingRowLength(part);
      for (std::size_t row = 0; row < scan.size(); row += length)
      {
        std::uint8_t contexts[8];
        tfad::coefficients::RowContexts(block.data(), scan[row], length, contexts);
        for (std::size_t x = 0; x < length; ++x)
        {
          ASSERT_EQ(contexts[x], tfad::coefficients::Context(block.data(), scan[row + x]))
            << "part " << part << " entry " << row + x << " magnitudes below 2^" << magnitudeBits;
        }
      }
    }
  }
}

TEST(PrecisionLayers, AScanWhoseRowsAreNotSideBySideIsNoRowScan)
{
  const auto &                                 l16 = tfad::PartCodingScan(4);
  std::vector<tfad::coefficients::ScanEntry> scan(l16.begin(), l16.end());
  EXPECT_TRUE(tfad::coefficients::IsRowScan(scan.data(), scan.size(), 8));
  EXPECT_FALSE(tfad::coefficients::IsRowScan(scan.data(), scan.size(), 4)); // a row of 4 has an up-right neighbour
  EXPECT_FALSE(tfad::coefficients::IsRowScan(scan.data(), scan.size() - 1, 8));
  auto moved = scan;
  moved[13].parent += 1; // lane 5's parent is lane 4's
  EXPECT_FALSE(tfad::coefficients::IsRowScan(moved.data(), moved.size(), 8));
  moved = scan;
  moved[8 * 9].upLeft = moved[8 * 9].up - 1; // a row's first coefficient reads no up-left neighbour
  EXPECT_FALSE(tfad::coefficients::IsRowScan(moved.data(), moved.size(), 8));
  moved = scan;
  moved[8 * 70 + 3].contextBase += 12;
  EXPECT_FALSE(tfad::coefficients::IsRowScan(moved.data(), moved.size(), 8));
}
