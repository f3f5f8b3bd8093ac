#include "tfadCoefficientCoder.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

namespace c = tfad::coefficients;

namespace
{
std::vector<std::uint16_t>
Identity(std::size_t count)
{
  std::vector<std::uint16_t> scan(count);
  std::iota(scan.begin(), scan.end(), std::uint16_t{ 0 });
  return scan;
}

/** Codes the values with a code built from their own statistics and decodes them again. */
std::vector<std::int32_t>
RoundTrip(const std::vector<std::int32_t> & values, std::size_t * bytesOut = nullptr)
{
  c::Histogram histogram{};
  c::CountSymbols(values.data(), values.size(), histogram);
  const auto lengths = tfad::huffman::BuildLengths(std::vector<std::uint64_t>(histogram.begin(), histogram.end()));
  std::vector<std::uint8_t> bytes;
  tfad::BitWriter           writer(bytes);
  c::Encode(values.data(), values.size(), tfad::huffman::Encoder(lengths), writer);
  writer.Flush();
  if (bytesOut)
  {
    *bytesOut = bytes.size();
  }
  std::vector<std::int32_t> decoded(values.size(), 0);
  tfad::BitReader           reader(bytes.data(), bytes.size());
  const auto                scan = Identity(values.size());
  EXPECT_TRUE(c::Decode(reader, tfad::huffman::Decoder(lengths), scan.data(), values.size(), decoded.data()));
  EXPECT_FALSE(reader.Overrun());
  return decoded;
}
} // namespace

TEST(CoefficientCoder, RoundTripsEveryKindOfValue)
{
  std::vector<std::int32_t> values{ 0, 0, 5, -15, 15, 16, -16, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, (1 << 23) - 1,
                                    -((1 << 23) - 1), 0, 0, 0, 0, 31, -32, 1023, 0, 0, 0 };
  EXPECT_EQ(RoundTrip(values), values);
  std::mt19937                       random(3);
  std::normal_distribution<double>   noise(0, 40);
  std::bernoulli_distribution        zero(0.6);
  std::vector<std::int32_t>          mixed(3584);
  for (auto & v : mixed)
  {
    v = zero(random) ? 0 : static_cast<std::int32_t>(noise(random));
  }
  EXPECT_EQ(RoundTrip(mixed), mixed);
}

TEST(CoefficientCoder, AllZeroPartIsOneSymbolAndRunsCompress)
{
  std::size_t bytes = 0;
  EXPECT_EQ(RoundTrip(std::vector<std::int32_t>(3584, 0), &bytes), std::vector<std::int32_t>(3584, 0));
  EXPECT_EQ(bytes, 1u);
  c::Histogram histogram{};
  std::vector<std::int32_t> runs{ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3 }; // 14 zeros: two runs of 7
  EXPECT_EQ(c::CountSymbols(runs.data(), runs.size(), histogram), 0u);
  EXPECT_EQ(histogram[c::kZeroRun7], 2u);
  EXPECT_EQ(std::accumulate(histogram.begin(), histogram.end(), 0u), 3u);
}

TEST(CoefficientCoder, OutOfRangeCoefficientIsRefused)
{
  std::vector<std::int32_t> values{ 1 << 24 };
  c::Histogram              histogram{};
  EXPECT_THROW(c::CountSymbols(values.data(), values.size(), histogram), std::out_of_range);
}

TEST(CoefficientCoder, RunPastThePartIsCorruption)
{
  // A code where the only symbol is a run of 7, decoded into a part of 5 coefficients.
  std::vector<std::uint8_t> lengths(c::kSymbolCount, 0);
  lengths[c::kZeroRun7] = 1;
  std::vector<std::uint8_t> bytes{ 0x00 };
  tfad::BitReader           reader(bytes.data(), bytes.size());
  std::vector<std::int32_t> block(5, 0);
  const auto                scan = Identity(5);
  EXPECT_FALSE(c::Decode(reader, tfad::huffman::Decoder(lengths), scan.data(), 5, block.data()));
}
