// Refinement layers decoded in vector lanes, one block a lane: each lane gives exactly what its
// block decoded alone gives (DecodeRefinement, or Rescale for an empty layer), and fails exactly
// where that fails.
#include "tfadRefinementLanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace c = tfad::coefficients;

namespace
{
constexpr std::size_t kCount = 700;

/** A part whose coefficients have every kind of neighbour: above, behind, above-left,
 *  above-right and a parent, each earlier in the scan, and all three context bases. */
std::vector<c::ScanEntry>
RichScan()
{
  constexpr std::uint16_t   none = c::kNoNeighbour;
  std::vector<c::ScanEntry> scan(kCount);
  for (std::size_t i = 0; i < kCount; ++i)
  {
    const auto back = [&](std::size_t d) { return i >= d ? std::uint16_t(i - d) : none; };
    scan[i] = { std::uint16_t(i), back(8), back(64), back(9), back(7), i >= 2 ? std::uint16_t(i / 2) : none,
                std::uint8_t((i % 3) * c::kMagnitudeContexts) };
  }
  return scan;
}

/** One block a lane, each of its own scale (lane k: about 2^(k % 13)), some all zero. */
std::vector<std::vector<std::int32_t>>
ExactBlocks(unsigned seed)
{
  std::mt19937                           random(seed);
  std::normal_distribution<double>       noise(0.0, 1.0);
  std::vector<std::vector<std::int32_t>> blocks(c::kLanes, std::vector<std::int32_t>(c::kNoNeighbour + 1, 0));
  for (std::size_t k = 0; k < c::kLanes; ++k)
  {
    const double scale = k % 11 == 10 ? 0.0 : std::ldexp(1.0, int(k % 13));
    for (std::size_t i = 0; i < kCount; ++i)
    {
      blocks[k][i] = static_cast<std::int32_t>(std::lround(noise(random) * scale));
    }
  }
  return blocks;
}

std::vector<std::int32_t>
AtShift(const std::vector<std::int32_t> & exact, unsigned shift)
{
  std::vector<std::int32_t> shifted(exact.size());
  for (std::size_t i = 0; i < exact.size(); ++i)
  {
    shifted[i] = c::Shifted(exact[i], shift);
  }
  return shifted;
}

/** A layer of every lane's block coded as the writer codes it: an empty stream where it only rescales. */
struct CodedLayer
{
  std::vector<c::ScanEntry>                 scan = RichScan();
  c::Refinement                             layer;
  std::vector<std::vector<std::int32_t>>    before;
  std::vector<tfad::rans::FrequencyTable>   tables;
  std::vector<tfad::rans::SlotTable>        slotTables; ///< the same tables, for the lanes
  std::vector<std::vector<std::uint8_t>>    streams;
};

CodedLayer
Code(const std::vector<std::vector<std::int32_t>> & exact, unsigned from, unsigned to)
{
  CodedLayer coded;
  coded.layer = { coded.scan.data(), coded.scan.size(), from, to };
  std::vector<std::vector<std::int32_t>> after;
  c::ContextHistograms                   histograms{};
  for (const auto & block : exact)
  {
    coded.before.push_back(AtShift(block, from));
    after.push_back(AtShift(block, to));
    c::CountRefinement(after.back().data(), coded.layer, histograms);
  }
  for (const auto & histogram : histograms)
  {
    coded.tables.emplace_back(tfad::rans::FrequencyTable::Normalize({ histogram.begin(), histogram.end() }));
    coded.slotTables.emplace_back(coded.tables.back());
  }
  for (std::size_t k = 0; k < exact.size(); ++k)
  {
    coded.streams.emplace_back();
    if (!c::RefinementIsEmpty(coded.before[k].data(), after[k].data(), coded.layer))
    {
      tfad::rans::Encoder  encoder;
      const c::LayerCoding coding{ coded.layer, after[k].data(), coded.tables.data(), &encoder };
      c::EncodeRefinements(&coding, 1);
      encoder.Finish(coded.streams.back());
    }
  }
  return coded;
}

/** What each block decoded alone gives, and whether it fails. */
std::uint32_t
DecodeAlone(const CodedLayer & coded, std::vector<std::vector<std::int32_t>> & blocks)
{
  std::uint32_t failed = 0;
  blocks = coded.before;
  for (std::size_t k = 0; k < c::kLanes; ++k)
  {
    const auto & stream = coded.streams[k];
    bool         ok;
    if (stream.empty())
    {
      ok = c::Rescale(blocks[k].data(), coded.layer);
    }
    else
    {
      tfad::rans::Decoder decoder(stream.data(), stream.size());
      ok = c::DecodeRefinement(decoder, coded.tables.data(), coded.layer, blocks[k].data()) && decoder.Finished();
    }
    failed |= std::uint32_t(!ok) << k;
  }
  return failed;
}

/** The same in lanes, the streams in one buffer as a reader holds them; blocks of failed lanes
 *  are left as they were before the layer. */
std::uint32_t
DecodeInLanes(const CodedLayer & coded, std::vector<std::vector<std::int32_t>> & blocks)
{
  blocks = coded.before;
  std::vector<std::uint8_t> buffer;
  for (const auto & stream : coded.streams)
  {
    buffer.insert(buffer.end(), stream.begin(), stream.end());
  }
  std::array<std::int32_t *, c::kLanes> arrays{};
  std::array<c::LaneStream, c::kLanes>  streams{};
  for (std::size_t k = 0, at = 0; k < c::kLanes; at += coded.streams[k++].size())
  {
    arrays[k] = blocks[k].data();
    streams[k] = { buffer.data() + at, coded.streams[k].size() };
  }
  std::vector<std::int32_t> lanes(c::kLaneBlockValues, -1);
  c::ToLanes(arrays.data(), c::kLanes, lanes.data());
  const std::uint32_t failed =
    c::DecodeRefinementLanes(streams.data(), c::kLanes, coded.slotTables.data(), coded.layer, lanes.data());
  c::FromLanes(lanes.data(), ~failed, arrays.data());
  return failed;
}

void
ExpectLanesDecodeAsBlocksAlone(const CodedLayer & coded, std::uint32_t expectedFailures, const std::string & what)
{
  std::vector<std::vector<std::int32_t>> alone, inLanes;
  const std::uint32_t                    failedAlone = DecodeAlone(coded, alone);
  EXPECT_EQ(failedAlone, expectedFailures) << what;
  EXPECT_EQ(DecodeInLanes(coded, inLanes), failedAlone) << what;
  for (std::size_t k = 0; k < c::kLanes; ++k)
  {
    if (!(failedAlone >> k & 1))
    {
      EXPECT_EQ(inLanes[k], alone[k]) << what << ", lane " << k;
    }
  }
}
} // namespace

TEST(RefinementLanes, EachLaneDecodesAsItsBlockAloneAtEveryLayerWidth)
{
  if (!c::RefinementLanesAvailable())
  {
    GTEST_SKIP() << "this processor has no AVX-512 (F and CD)";
  }
  const auto exact = ExactBlocks(7);
  for (const auto & [from, to] : { std::pair<unsigned, unsigned>{ 3, 0 }, { 4, 0 }, { 6, 3 }, { 1, 0 } })
  {
    const CodedLayer coded = Code(exact, from, to);
    std::size_t      empty = 0;
    for (const auto & stream : coded.streams)
    {
      empty += stream.empty();
    }
    EXPECT_GE(empty, 2u) << "the all-zero blocks only rescale";
    ExpectLanesDecodeAsBlocksAlone(coded, 0, "shift " + std::to_string(from) + " to " + std::to_string(to));
  }
}

TEST(RefinementLanes, AVectorOfLanesWithoutAStreamStillRescales)
{
  if (!c::RefinementLanesAvailable())
  {
    GTEST_SKIP() << "this processor has no AVX-512 (F and CD)";
  }
  // The second vector's blocks (lanes 16..31) hold only multiples of 8: a layer from shift 3 to
  // 0 adds no bits to them and only rescales them, while the first vector's blocks have streams.
  auto exact = ExactBlocks(5);
  for (std::size_t k = c::kLanes / 2; k < c::kLanes; ++k)
  {
    for (std::size_t i = 0; i < kCount; ++i)
    {
      exact[k][i] = exact[k][i] / 8 * 8 + (i % 2 ? 8 : 0);
    }
  }
  const CodedLayer coded = Code(exact, 3, 0);
  for (std::size_t k = 0; k < c::kLanes; ++k)
  {
    EXPECT_EQ(coded.streams[k].empty(), k >= c::kLanes / 2 || k % 11 == 10) << "lane " << k;
  }
  ExpectLanesDecodeAsBlocksAlone(coded, 0, "a vector that only rescales");
}

TEST(RefinementLanes, DamagedStreamsFailInTheirLanesOnly)
{
  if (!c::RefinementLanesAvailable())
  {
    GTEST_SKIP() << "this processor has no AVX-512 (F and CD)";
  }
  CodedLayer coded = Code(ExactBlocks(11), 3, 0);
  ASSERT_GT(coded.streams[4].size(), 40u);
  coded.streams[3].resize(coded.streams[3].size() - 2);  // ends early: a word short
  coded.streams[4][coded.streams[4].size() / 2] ^= 0x5A; // a changed byte in the middle
  coded.streams[6].push_back(0);                          // three bytes too many: an odd size
  coded.streams[6].push_back(0);
  coded.streams[6].push_back(0);
  coded.streams[8].push_back(0x34);                      // a word too many: not consumed
  coded.streams[8].push_back(0x12);
  coded.streams[9].resize(2);                            // shorter than the state
  const std::uint32_t damaged = (1u << 3) | (1u << 6) | (1u << 8) | (1u << 9);
  std::vector<std::vector<std::int32_t>> alone;
  const std::uint32_t                    failed = DecodeAlone(coded, alone);
  EXPECT_EQ(failed & damaged, damaged);
  EXPECT_EQ(failed & ~(damaged | (1u << 4)), 0u) << "only the damaged lanes fail";
  ExpectLanesDecodeAsBlocksAlone(coded, failed, "damaged streams");
}

TEST(RefinementLanes, ACoefficientThatWouldLeaveTheRangeFailsItsLane)
{
  if (!c::RefinementLanesAvailable())
  {
    GTEST_SKIP() << "this processor has no AVX-512 (F and CD)";
  }
  CodedLayer coded = Code(ExactBlocks(3), 3, 0);
  // Lane 10 is all zero (an empty layer); lane 12 has a stream. Both get a coefficient that
  // three more bits would take to the coder's limit.
  ASSERT_TRUE(coded.streams[10].empty());
  ASSERT_FALSE(coded.streams[12].empty());
  for (std::size_t k : { 10, 12 })
  {
    coded.before[k][kCount - 1] = -(c::kLimit >> 3);
  }
  ExpectLanesDecodeAsBlocksAlone(coded, (1u << 10) | (1u << 12), "beyond the range");
}

TEST(RefinementLanes, ClampedOutOfTheLanesEachBlockFillsItsDestinationOnly)
{
  if (!c::RefinementLanesAvailable())
  {
    GTEST_SKIP() << "this processor has no AVX-512 (F and CD)";
  }
  // A volume 20 x 18 x 17 voxels with a block a lane at x = 0 (whole rows) and x = 16 (cut to
  // four columns), y and z cut differently; lanes 5 and 30 are not taken and write nothing.
  constexpr std::size_t nx = 20, ny = 18, nz = 17, side = 16;
  std::vector<std::int16_t> volume(nx * ny * nz, 7);
  std::vector<std::int32_t> lanes(c::kLaneBlockValues);
  for (std::size_t n = 0; n < lanes.size(); ++n)
  {
    lanes[n] = static_cast<std::int32_t>(n % 7 == 0 ? 40000 + n : n % 7 == 1 ? -50000 - n : n % 20000) - 9000;
  }
  std::array<c::LaneDestination, c::kLanes> destinations{};
  for (std::size_t k = 0; k < c::kLanes; ++k)
  {
    const std::size_t x0 = (k % 2) * side, columns = k % 2 ? nx - side : side;
    const std::size_t rows = 1 + k % ny % side, planes = 1 + (k * 5) % side;
    destinations[k] = { volume.data() + x0, columns, rows, planes };
  }
  const std::uint32_t which = ~((1u << 5) | (1u << 30));
  // The lanes overlap in the volume, so each is checked alone over a fresh volume.
  for (std::size_t k = 0; k < c::kLanes; ++k)
  {
    std::fill(volume.begin(), volume.end(), std::int16_t(7));
    c::FromLanesClamped(lanes.data(), which & (1u << k), destinations.data(), nx, nx * ny);
    const c::LaneDestination & to = destinations[k];
    const std::size_t          x0 = static_cast<std::size_t>(to.origin - volume.data());
    for (std::size_t z = 0; z < nz; ++z)
      for (std::size_t y = 0; y < ny; ++y)
        for (std::size_t x = 0; x < nx; ++x)
        {
          const bool         inside = (which >> k & 1) && x >= x0 && x < x0 + to.columns && y < to.rows && z < to.planes;
          const std::int16_t expected =
            inside ? static_cast<std::int16_t>(std::clamp(lanes[c::LaneIndex((z * side + y) * side + x - x0, k)], -32768, 32767))
                   : std::int16_t(7);
          ASSERT_EQ(volume[(z * ny + y) * nx + x], expected) << "lane " << k << " at " << x << ' ' << y << ' ' << z;
        }
  }
}
