#include "tfadCoefficientCoder.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

namespace c = tfad::coefficients;

namespace
{
/** A 1D part: coefficient i at position i; "above" is two back (contexts vary with it). */
std::vector<c::ScanEntry>
Line(std::size_t count)
{
  constexpr std::uint16_t   none = c::kNoNeighbour;
  std::vector<c::ScanEntry> scan(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    scan[i] = { std::uint16_t(i), i > 1 ? std::uint16_t(i - 2) : none, none, none, none, none };
  }
  return scan;
}

/** A block array (with the zero slot) holding `values` at the front. */
std::vector<std::int32_t>
Block(const std::vector<std::int32_t> & values)
{
  std::vector<std::int32_t> block(c::kNoNeighbour + 1, 0);
  std::copy(values.begin(), values.end(), block.begin());
  return block;
}

/** Codes the values with codes built from their own statistics and decodes them again. */
std::vector<std::int32_t>
RoundTrip(const std::vector<std::int32_t> & values, std::size_t * bytesOut = nullptr)
{
  const auto             scan = Line(values.size());
  const auto             block = Block(values);
  c::ContextHistograms   histograms{};
  c::CountSymbols(block.data(), scan.data(), scan.size(), histograms);
  std::vector<tfad::huffman::Encoder> encoders;
  std::vector<tfad::huffman::Decoder> decoders;
  for (const auto & histogram : histograms)
  {
    const auto lengths = tfad::huffman::BuildLengths(std::vector<std::uint64_t>(histogram.begin(), histogram.end()));
    encoders.emplace_back(lengths);
    decoders.emplace_back(lengths);
  }
  std::vector<std::uint8_t> bytes;
  tfad::BitWriter           writer(bytes);
  c::Encode(block.data(), scan.data(), scan.size(), encoders.data(), writer);
  writer.Flush();
  if (bytesOut)
  {
    *bytesOut = bytes.size();
  }
  std::vector<std::int32_t> decoded(c::kNoNeighbour + 1, 0);
  tfad::BitReader           reader(bytes.data(), bytes.size());
  EXPECT_TRUE(c::Decode(reader, decoders.data(), scan.data(), scan.size(), decoded.data()));
  EXPECT_FALSE(reader.Overrun());
  decoded.resize(values.size());
  return decoded;
}
} // namespace

TEST(CoefficientCoder, RoundTripsEveryKindOfValue)
{
  std::vector<std::int32_t> values{ 0, 0, 5, -15, 15, 16, -16, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, (1 << 23) - 1,
                                    -((1 << 23) - 1), 0, 0, 0, 0, 31, -32, 1023, 0, 0, 0 };
  EXPECT_EQ(RoundTrip(values), values);
  std::mt19937                     random(3);
  std::normal_distribution<double> noise(0, 40);
  std::bernoulli_distribution      zero(0.6);
  std::vector<std::int32_t>        mixed(3584);
  for (auto & v : mixed)
  {
    v = zero(random) ? 0 : static_cast<std::int32_t>(noise(random));
  }
  EXPECT_EQ(RoundTrip(mixed), mixed);
}

TEST(CoefficientCoder, ContextIsTheBitLengthOfTheNeighbours)
{
  std::vector<std::int32_t> block(c::kNoNeighbour + 1, 0);
  block[1] = -3;
  block[2] = 4;
  block[3] = 100000;
  constexpr std::uint16_t none = c::kNoNeighbour;
  EXPECT_EQ(c::Context(block.data(), { 0, none, none, none, none, none }), 0u);
  EXPECT_EQ(c::Context(block.data(), { 0, none, none, 1, 2, none }), 3u); // |-3| + |4| = 7
  EXPECT_EQ(c::Context(block.data(), { 0, 1, none, none, none, 2 }), 4u); // 2 * 3 + 4 = 10
  EXPECT_EQ(c::Context(block.data(), { 0, none, none, none, none, 3 }), c::kContexts - 1); // capped
}

TEST(CoefficientCoder, AllZeroPartIsOneSymbolAndRunsCompress)
{
  std::size_t bytes = 0;
  EXPECT_EQ(RoundTrip(std::vector<std::int32_t>(3584, 0), &bytes), std::vector<std::int32_t>(3584, 0));
  EXPECT_EQ(bytes, 1u);
  c::ContextHistograms            histograms{};
  const std::vector<std::int32_t> runs{ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3 }; // 14 zeros: two runs of 7
  const auto                      block = Block(runs);
  const auto                      scan = Line(runs.size());
  c::CountSymbols(block.data(), scan.data(), scan.size(), histograms);
  EXPECT_EQ(histograms[0][c::kZeroRun7], 2u);
  EXPECT_EQ(histograms[0][3 + c::kDirectMagnitude], 1u);
  std::uint32_t total = 0;
  for (const auto & h : histograms)
  {
    total += std::accumulate(h.begin(), h.end(), 0u);
  }
  EXPECT_EQ(total, 3u);
}

TEST(CoefficientCoder, OutOfRangeCoefficientIsRefused)
{
  const auto           block = Block({ 1 << 24 });
  const auto           scan = Line(1);
  c::ContextHistograms histograms{};
  EXPECT_THROW(c::CountSymbols(block.data(), scan.data(), 1, histograms), std::out_of_range);
}

TEST(CoefficientCoder, RunPastThePartIsCorruption)
{
  // Codes where the only symbol is a run of 7, decoded into a part of 5 coefficients.
  std::vector<std::uint8_t> lengths(c::kSymbolCount, 0);
  lengths[c::kZeroRun7] = 1;
  const std::vector<tfad::huffman::Decoder> decoders(c::kContexts, tfad::huffman::Decoder(lengths));
  const std::vector<std::uint8_t>           bytes{ 0x00 };
  tfad::BitReader                           reader(bytes.data(), bytes.size());
  std::vector<std::int32_t>                 block(c::kNoNeighbour + 1, 0);
  const auto                                scan = Line(5);
  EXPECT_FALSE(c::Decode(reader, decoders.data(), scan.data(), 5, block.data()));
}
