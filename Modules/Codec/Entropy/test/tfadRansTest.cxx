#include "tfadRans.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace r = tfad::rans;

TEST(Rans, NormalizedFrequenciesSumToTheScaleAndKeepEverySymbol)
{
  const auto f = r::FrequencyTable::Normalize({ 1, 0, 1000000, 3, 0, 1 });
  EXPECT_EQ(std::accumulate(f.begin(), f.end(), 0u), r::kScale);
  EXPECT_EQ(f[0], 1);
  EXPECT_EQ(f[1], 0);
  EXPECT_EQ(f[3], 1);
  EXPECT_EQ(f[5], 1);
  EXPECT_EQ(f[2], r::kScale - 3);
  // Many rare symbols: each keeps 1, the common one gives way.
  std::vector<std::uint64_t> many(64, 1);
  many[10] = 1u << 30;
  const auto g = r::FrequencyTable::Normalize(many);
  EXPECT_EQ(std::accumulate(g.begin(), g.end(), 0u), r::kScale);
  EXPECT_EQ(g[10], r::kScale - 63);
  EXPECT_EQ(r::FrequencyTable::Normalize({ 0, 0 }), (std::vector<std::uint16_t>{ 0, 0 }));
  EXPECT_TRUE(r::FrequencyTable::IsValid({ 0, 0 }));
  EXPECT_FALSE(r::FrequencyTable::IsValid({ 1, 2 }));
  EXPECT_THROW(r::FrequencyTable({ 1, 2 }), std::invalid_argument);
}

TEST(Rans, TheEncodersReciprocalsDivideExactlyForEveryFrequency)
{
  // The encoder divides the 32-bit state by a frequency (1..kScale) by multiplying: check every
  // frequency at the quotients' edges, the largest states and random ones.
  std::mt19937                                 random(5);
  std::uniform_int_distribution<std::uint32_t> any;
  for (std::uint32_t d = 1; d <= r::kScale; ++d)
  {
    const std::uint64_t m = r::ReciprocalOf(d);
    std::vector<std::uint32_t> states{ 0, 1, d - 1, d, d + 1, 0xffffffffu, 0xffffffffu - d, 0xffffffffu / d * d,
                                       0xffffffffu / d * d - 1 };
    for (int n = 0; n < 64; ++n)
    {
      states.push_back(any(random));
    }
    for (const std::uint32_t x : states)
    {
      ASSERT_EQ(r::DivideByReciprocal(x, m), x / d) << x << " / " << d;
    }
  }
}

TEST(Rans, RoundTripsSymbolsAndRawBitsNearTheEntropy)
{
  std::mt19937                        random(11);
  std::discrete_distribution<unsigned> source({ 900, 60, 30, 9, 1 });
  std::vector<std::uint64_t>          counts(5, 0);
  std::vector<unsigned>               symbols(100000);
  for (auto & s : symbols)
  {
    ++counts[s = source(random)];
  }
  const r::FrequencyTable table(r::FrequencyTable::Normalize(counts));
  r::Encoder              encoder;
  for (std::size_t i = 0; i < symbols.size(); ++i)
  {
    encoder.Put(table, symbols[i]);
    if (i % 100 == 0)
    {
      encoder.PutBits(std::uint32_t(i), 1 + unsigned(i / 100) % r::kMaxRawBits);
    }
  }
  std::vector<std::uint8_t> bytes;
  encoder.Finish(bytes);
  double entropy = 0;
  for (std::uint64_t c : counts)
  {
    entropy -= double(c) * std::log2(double(c) / double(symbols.size()));
  }
  double raw = 0;
  for (std::size_t i = 0; i < symbols.size(); i += 100)
  {
    raw += 1 + double(i / 100 % r::kMaxRawBits);
  }
  EXPECT_LT(8.0 * double(bytes.size()), (entropy + raw) * 1.01 + 64);

  r::Decoder decoder(bytes.data(), bytes.size());
  for (std::size_t i = 0; i < symbols.size(); ++i)
  {
    ASSERT_EQ(decoder.Symbol(table), symbols[i]) << i;
    if (i % 100 == 0)
    {
      const unsigned count = 1 + unsigned(i / 100) % r::kMaxRawBits;
      ASSERT_EQ(decoder.Bits(count), std::uint32_t(i) & ((1u << count) - 1)) << i;
    }
  }
  EXPECT_TRUE(decoder.Finished());

  // The same stream given last first to a BackwardCoder is the same bytes.
  r::Encoder          backward;
  r::BackwardCoder    coder = backward.StartBackward(symbols.size() + symbols.size() / 100 + 1);
  for (std::size_t i = symbols.size(); i-- > 0;)
  {
    if (i % 100 == 0)
    {
      coder.PutBits(std::uint32_t(i), 1 + unsigned(i / 100) % r::kMaxRawBits);
    }
    coder.Put(table, symbols[i]);
  }
  backward.EndBackward(coder);
  std::vector<std::uint8_t> backwardBytes;
  backward.Finish(backwardBytes);
  EXPECT_EQ(backwardBytes, bytes);
}

TEST(Rans, TruncatedOrCorruptStreamsAreNoticedAndStayBounded)
{
  const r::FrequencyTable table(r::FrequencyTable::Normalize({ 5, 3, 1 }));
  r::Encoder              encoder;
  for (unsigned i = 0; i < 1000; ++i)
  {
    encoder.Put(table, i % 3);
  }
  std::vector<std::uint8_t> bytes;
  encoder.Finish(bytes);
  for (std::size_t cut : { std::size_t(0), std::size_t(1), std::size_t(3), bytes.size() - 2, bytes.size() - 1 })
  {
    r::Decoder decoder(bytes.data(), cut);
    for (unsigned i = 0; i < 1000; ++i)
    {
      EXPECT_LT(decoder.Symbol(table), 3u);
    }
    EXPECT_FALSE(decoder.Finished()) << cut;
  }
  // An unused (all-zero) table decodes its fallback symbol whatever the state.
  const r::FrequencyTable unused(std::vector<std::uint16_t>(8, 0), 7);
  const std::vector<std::uint8_t> junk{ 0xFF, 0xFF, 0x12, 0x34, 0x56, 0x78 };
  r::Decoder                      decoder(junk.data(), junk.size());
  for (unsigned i = 0; i < 100; ++i)
  {
    EXPECT_EQ(decoder.Symbol(unused), 7u);
  }
}

TEST(Rans, SlotEntriesHoldEachSlotsSymbolFrequencyAndDistanceFromItsStart)
{
  // A table over the whole alphabet, a table of one symbol at probability 1, an unused table.
  std::vector<std::uint64_t> counts(r::FrequencyTable::kMaxSymbols);
  std::iota(counts.begin(), counts.end(), 1);
  std::vector<std::uint16_t> single(r::FrequencyTable::kMaxSymbols, 0);
  single.back() = r::kScale;
  for (const r::FrequencyTable & table :
       { r::FrequencyTable(r::FrequencyTable::Normalize(counts)), r::FrequencyTable(single),
         r::FrequencyTable(std::vector<std::uint16_t>(8, 0), 5) })
  {
    const r::SlotTable slots(table);
    for (std::uint32_t slot = 0; slot < r::kScale; ++slot)
    {
      const std::uint32_t entry = slots.Entry(slot);
      const unsigned      symbol = table.SymbolAt(slot);
      ASSERT_EQ(entry >> r::SlotTable::kSymbolShift, symbol) << slot;
      ASSERT_EQ(entry & r::SlotTable::kFrequencyMask, table.Frequency(symbol)) << slot;
      ASSERT_EQ(entry >> r::SlotTable::kOffsetShift & r::SlotTable::kOffsetMask, slot - table.Start(symbol)) << slot;
    }
  }
}
