#include "tfadCrc32c.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

TEST(Crc32c, MatchesTheStandardCheckValues)
{
  const std::string check = "123456789";
  EXPECT_EQ(tfad::Crc32c(check.data(), check.size()), 0xE3069283u);
  EXPECT_EQ(tfad::Crc32c(nullptr, 0), 0u);
  const std::vector<unsigned char> zeros(32, 0), ones(32, 0xFF);
  EXPECT_EQ(tfad::Crc32c(zeros.data(), zeros.size()), 0x8A9136AAu); // RFC 3720 B.4
  EXPECT_EQ(tfad::Crc32c(ones.data(), ones.size()), 0x62A8AB43u);
}

TEST(Crc32c, ContinuesAcrossBuffersOfAnyAlignment)
{
  std::vector<unsigned char> data(1000);
  for (std::size_t n = 0; n < data.size(); ++n)
  {
    data[n] = static_cast<unsigned char>(n * 37 + 11);
  }
  const std::uint32_t whole = tfad::Crc32c(data.data(), data.size());
  for (std::size_t split : { 0u, 1u, 7u, 8u, 13u, 999u })
  {
    const std::uint32_t first = tfad::Crc32c(data.data(), split);
    EXPECT_EQ(tfad::Crc32c(data.data() + split, data.size() - split, first), whole) << split;
  }
}
