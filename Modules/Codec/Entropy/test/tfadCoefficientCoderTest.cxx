#include "tfadCoefficientCoder.h"

#include <gtest/gtest.h>

#include <array>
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

/** rANS tables of every context from histograms. */
std::vector<tfad::rans::FrequencyTable>
Tables(const c::ContextHistograms & histograms)
{
  std::vector<tfad::rans::FrequencyTable> tables;
  for (const auto & histogram : histograms)
  {
    tables.emplace_back(
      tfad::rans::FrequencyTable::Normalize(std::vector<std::uint64_t>(histogram.begin(), histogram.end())));
  }
  return tables;
}

/** Codes the values with tables built from their own statistics and decodes them again. */
std::vector<std::int32_t>
RoundTrip(const std::vector<std::int32_t> & values, std::size_t * bytesOut = nullptr)
{
  const auto           scan = Line(values.size());
  const auto           block = Block(values);
  c::ContextHistograms histograms{};
  c::CountSymbols(block.data(), scan.data(), scan.size(), 1, histograms);
  const auto                tables = Tables(histograms);
  std::vector<std::uint8_t> bytes;
  tfad::rans::Encoder       encoder;
  c::Encode(block.data(), scan.data(), scan.size(), 1, tables.data(), encoder);
  encoder.Finish(bytes);
  if (bytesOut)
  {
    *bytesOut = bytes.size();
  }
  std::vector<std::int32_t> decoded(c::kNoNeighbour + 1, 0);
  tfad::rans::Decoder       decoder(bytes.data(), bytes.size());
  EXPECT_TRUE(c::Decode(decoder, tables.data(), scan.data(), scan.size(), decoded.data()));
  EXPECT_TRUE(decoder.Finished());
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
  EXPECT_EQ(c::Context(block.data(), { 0, none, none, none, none, 3 }), c::kMagnitudeContexts - 1); // capped
  c::ScanEntry inHighHighHigh{ 0, 1, none, none, none, none };
  inHighHighHigh.contextBase = 2 * c::kMagnitudeContexts;
  EXPECT_EQ(c::Context(block.data(), inHighHighHigh), 2 * c::kMagnitudeContexts + 3u); // 2 * 3 = 6
}

TEST(CoefficientCoder, AllZeroPartIsOneSymbolAndRunsCompress)
{
  std::size_t bytes = 0;
  EXPECT_EQ(RoundTrip(std::vector<std::int32_t>(3584, 0), &bytes), std::vector<std::int32_t>(3584, 0));
  EXPECT_EQ(bytes, 4u); // one end-of-part symbol at probability 1 costs nothing: the state alone
  c::ContextHistograms            histograms{};
  const std::vector<std::int32_t> runs{ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3 }; // 14 zeros: two runs of 7
  const auto                      block = Block(runs);
  const auto                      scan = Line(runs.size());
  c::CountSymbols(block.data(), scan.data(), scan.size(), 1, histograms);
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
  EXPECT_THROW(c::CountSymbols(block.data(), scan.data(), 1, 1, histograms), std::out_of_range);
}

TEST(CoefficientCoder, RunPastThePartIsCorruption)
{
  // Tables where the only symbol is a run of 7, decoded into a part of 5 coefficients.
  std::vector<std::uint16_t> frequencies(c::kSymbolCount, 0);
  frequencies[c::kZeroRun7] = tfad::rans::kScale;
  const std::vector<tfad::rans::FrequencyTable> tables(c::kContexts, tfad::rans::FrequencyTable(frequencies));
  const std::vector<std::uint8_t>               bytes{ 0x01, 0x00, 0x00, 0x00 };
  tfad::rans::Decoder                           decoder(bytes.data(), bytes.size());
  std::vector<std::int32_t>                     block(c::kNoNeighbour + 1, 0);
  const auto                                    scan = Line(5);
  EXPECT_FALSE(c::Decode(decoder, tables.data(), scan.data(), 5, block.data()));
}

namespace
{
/** Codes `exact` coarse at shift layers[0], refines through the other shifts, decodes each prefix of layers. */
void
CheckLayers(const std::vector<std::int32_t> & exact, const std::vector<unsigned> & shifts)
{
  const auto                scan = Line(exact.size());
  const auto                full = Block(exact);
  std::vector<std::int32_t> coarse = full;
  for (std::size_t i = 0; i < exact.size(); ++i)
  {
    coarse[i] = c::Shifted(exact[i], shifts[0]);
  }
  // Encoder: count, then code each layer with tables of its own statistics.
  std::vector<std::vector<std::uint8_t>> streams;
  std::vector<std::vector<tfad::rans::FrequencyTable>> tables;
  {
    c::ContextHistograms histograms{};
    c::CountSymbols(coarse.data(), scan.data(), scan.size(), 1, histograms);
    tables.push_back(Tables(histograms));
    tfad::rans::Encoder encoder;
    c::Encode(coarse.data(), scan.data(), scan.size(), 1, tables.back().data(), encoder);
    streams.emplace_back();
    encoder.Finish(streams.back());
  }
  std::vector<std::vector<std::int32_t>> refined{ coarse }; // the block after each layer
  std::vector<c::Refinement>             refinements{ {} };
  for (std::size_t layer = 1; layer < shifts.size(); ++layer)
  {
    refined.push_back(full);
    for (std::size_t i = 0; i < exact.size(); ++i)
    {
      refined.back()[i] = c::Shifted(exact[i], shifts[layer]);
    }
    refinements.push_back({ scan.data(), scan.size(), shifts[layer - 1], shifts[layer] });
    c::ContextHistograms histograms{};
    c::CountRefinement(refined.back().data(), refinements.back(), histograms);
    tables.push_back(Tables(histograms));
    tfad::rans::Encoder     encoder;
    const c::LayerCoding coding{ refinements.back(), refined.back().data(), tables.back().data(), &encoder };
    c::EncodeRefinements(&coding, 1);
    streams.emplace_back();
    encoder.Finish(streams.back());
  }
  // Two layers coded in one loop give the bytes of each coded alone.
  for (std::size_t layer = 1; layer + 1 < shifts.size(); ++layer)
  {
    std::array<tfad::rans::Encoder, 2>        encoders;
    const std::array<c::LayerCoding, 2>       pair{ { { refinements[layer], refined[layer].data(), tables[layer].data(), &encoders[0] },
                                                      { refinements[layer + 1], refined[layer + 1].data(), tables[layer + 1].data(), &encoders[1] } } };
    c::EncodeRefinements(pair.data(), 2);
    std::array<std::vector<std::uint8_t>, 2> bytes;
    encoders[0].Finish(bytes[0]);
    encoders[1].Finish(bytes[1]);
    EXPECT_EQ(bytes[0], streams[layer]) << "layer " << layer;
    EXPECT_EQ(bytes[1], streams[layer + 1]) << "layer " << layer + 1;
  }
  // Decoder: every prefix of the layers gives the coefficients at that layer's shift.
  std::vector<std::int32_t> decoded(c::kNoNeighbour + 1, 0);
  tfad::rans::Decoder       first(streams[0].data(), streams[0].size());
  ASSERT_TRUE(c::Decode(first, tables[0].data(), scan.data(), scan.size(), decoded.data()));
  EXPECT_TRUE(first.Finished());
  for (std::size_t layer = 0; layer < shifts.size(); ++layer)
  {
    if (layer > 0)
    {
      const c::Refinement refinement{ scan.data(), scan.size(), shifts[layer - 1], shifts[layer] };
      tfad::rans::Decoder decoder(streams[layer].data(), streams[layer].size());
      ASSERT_TRUE(c::DecodeRefinement(decoder, tables[layer].data(), refinement, decoded.data()));
      EXPECT_TRUE(decoder.Finished());
    }
    for (std::size_t i = 0; i < exact.size(); ++i)
    {
      ASSERT_EQ(decoded[i], c::Shifted(exact[i], shifts[layer])) << "coefficient " << i << " layer " << layer;
    }
  }
  // Two layers decoded in one loop, from the block before them, give each layer's coefficients.
  for (std::size_t layer = 1; layer + 1 < shifts.size(); ++layer)
  {
    std::vector<std::int32_t> before = refined[layer - 1], afterFirst = before;
    tfad::rans::Decoder       firstIn(streams[layer].data(), streams[layer].size());
    tfad::rans::Decoder       secondIn(streams[layer + 1].data(), streams[layer + 1].size());
    bool                      firstOk = false, secondOk = false;
    c::DecodeRefinements(firstIn, tables[layer].data(), refinements[layer], secondIn, tables[layer + 1].data(),
                         refinements[layer + 1], afterFirst.data(), before.data(), firstOk, secondOk);
    EXPECT_TRUE(firstOk && secondOk && firstIn.Finished() && secondIn.Finished()) << "layer " << layer;
    EXPECT_EQ(afterFirst, refined[layer]) << "layer " << layer;
    EXPECT_EQ(before, refined[layer + 1]) << "layer " << layer + 1;
  }
}
} // namespace

TEST(CoefficientCoder, PrecisionLayersRestoreEachShiftAndFinallyEveryBit)
{
  std::mt19937                     random(7);
  std::normal_distribution<double> noise(0, 60);
  std::vector<std::int32_t>        values(3584);
  for (auto & v : values)
  {
    v = static_cast<std::int32_t>(noise(random));
  }
  values[5] = (1 << 23) - 1; // the extremes of the coder's range
  values[6] = -((1 << 23) - 1);
  values[7] = -1;
  values[8] = 15;
  CheckLayers(values, { 4, 2, 0 });
  CheckLayers(values, { 8, 4, 0 });
  CheckLayers(values, { 3, 2, 1, 0 });
  CheckLayers(std::vector<std::int32_t>(64, -3), { 2, 0 });
}

TEST(CoefficientCoder, ShiftedTruncatesTheMagnitude)
{
  EXPECT_EQ(c::Shifted(37, 4), 2);
  EXPECT_EQ(c::Shifted(-37, 4), -2);
  EXPECT_EQ(c::Shifted(-15, 4), 0);
  EXPECT_EQ(c::Shifted(-32768, 15), -1);
}

TEST(CoefficientCoder, AnEmptyRefinementOnlyRescales)
{
  const std::vector<std::int32_t> exact{ 16, -32, 0, 48 }; // no bit below 4 is set
  const auto                      scan = Line(exact.size());
  const auto                      full = Block(exact);
  std::vector<std::int32_t>       work = Block({ 1, -2, 0, 3 });
  const c::Refinement             refinement{ scan.data(), scan.size(), 4, 0 };
  EXPECT_TRUE(c::RefinementIsEmpty(work.data(), full.data(), refinement));
  c::Rescale(work.data(), refinement);
  EXPECT_EQ(std::vector<std::int32_t>(work.begin(), work.begin() + 4), exact);
  work = Block({ 1, -2, 0, 3 });
  EXPECT_FALSE(c::RefinementIsEmpty(work.data(), Block({ 16, -33, 0, 48 }).data(), refinement));
}

TEST(CoefficientCoder, ARefinedValueBeyondTheLayerIsCorruption)
{
  // Every symbol decodes as the value 15: too large for a coefficient still zero that gets
  // 2 new bits (|v| <= 3).
  std::vector<std::uint16_t> frequencies(c::kSymbolCount, 0);
  frequencies[15 + c::kDirectMagnitude] = tfad::rans::kScale;
  const std::vector<tfad::rans::FrequencyTable> tables(c::kContexts, tfad::rans::FrequencyTable(frequencies));
  const std::vector<std::uint8_t>               bytes{ 0x01, 0x00, 0x00, 0x00 };
  tfad::rans::Decoder                           decoder(bytes.data(), bytes.size());
  std::vector<std::int32_t>                     block = Block({ 3, 0 });
  const auto                                    scan = Line(2);
  EXPECT_FALSE(c::DecodeRefinement(decoder, tables.data(), { scan.data(), 2, 2, 0 }, block.data()));
}
