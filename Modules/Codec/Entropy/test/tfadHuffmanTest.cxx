#include "tfadHuffman.h"

#include <gtest/gtest.h>

#include <random>

namespace h = tfad::huffman;

TEST(Huffman, LengthsAreOptimalForASmallAlphabet)
{
  EXPECT_EQ(h::BuildLengths({ 1, 1, 2, 4, 0 }), (std::vector<std::uint8_t>{ 3, 3, 2, 1, 0 }));
  EXPECT_EQ(h::BuildLengths({ 0, 9, 0 }), (std::vector<std::uint8_t>{ 0, 1, 0 }));
  EXPECT_EQ(h::BuildLengths({ 0, 0 }), (std::vector<std::uint8_t>{ 0, 0 }));
}

TEST(Huffman, LengthsAreLimitedAndStillAPrefixCode)
{
  // Fibonacci frequencies make the deepest possible tree: 30 symbols would need length 29.
  std::vector<std::uint64_t> fibonacci{ 1, 1 };
  while (fibonacci.size() < 30)
  {
    fibonacci.push_back(fibonacci[fibonacci.size() - 1] + fibonacci[fibonacci.size() - 2]);
  }
  const auto lengths = h::BuildLengths(fibonacci);
  EXPECT_TRUE(h::ValidLengths(lengths));
  EXPECT_EQ(*std::max_element(lengths.begin(), lengths.end()), h::kMaxLength);
  EXPECT_EQ(lengths.back(), 1); // the most frequent keeps a one-bit code
  EXPECT_FALSE(h::ValidLengths({ 1, 1, 1 }));
  EXPECT_FALSE(h::ValidLengths({ 13, 1 }));
}

TEST(Huffman, EncodeThenDecodeGivesTheSymbolsBack)
{
  std::mt19937                          random(5);
  std::geometric_distribution<unsigned> pick(0.3);
  std::vector<unsigned>                 symbols(5000);
  std::vector<std::uint64_t>            frequencies(40, 0);
  for (auto & s : symbols)
  {
    s = std::min(pick(random), 39u);
    ++frequencies[s];
  }
  const auto                lengths = h::BuildLengths(frequencies);
  const h::Encoder          encoder(lengths);
  const h::Decoder          decoder(lengths);
  std::vector<std::uint8_t> bytes;
  tfad::BitWriter           writer(bytes);
  for (unsigned s : symbols)
  {
    encoder.Write(writer, s);
  }
  writer.Flush();
  tfad::BitReader reader(bytes.data(), bytes.size());
  for (std::size_t n = 0; n < symbols.size(); ++n)
  {
    reader.Refill();
    ASSERT_EQ(decoder.Read(reader), int(symbols[n])) << n;
  }
  EXPECT_FALSE(reader.Overrun());
  EXPECT_THROW(h::Decoder({ 1, 1, 1 }), std::invalid_argument);
}

TEST(BitStream, ReadsBackWhatWasWrittenAndFlagsOverrun)
{
  std::vector<std::uint8_t> bytes;
  tfad::BitWriter           writer(bytes);
  writer.Write(0b101, 3);
  writer.Write(0xABCDE, 20);
  writer.Write(0x7FFFFFFF, 31);
  writer.Flush();
  ASSERT_EQ(bytes.size(), 7u);
  tfad::BitReader reader(bytes.data(), bytes.size());
  EXPECT_EQ(reader.Read(3), 0b101u);
  EXPECT_EQ(reader.Read(20), 0xABCDEu);
  reader.Refill();
  EXPECT_EQ(reader.Read(31), 0x7FFFFFFFu);
  EXPECT_FALSE(reader.Overrun());
  reader.Refill();
  reader.Read(3); // the two padding bits and one more
  EXPECT_TRUE(reader.Overrun());
}
