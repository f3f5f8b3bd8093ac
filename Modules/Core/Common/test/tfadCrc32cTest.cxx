#include "tfadCrc32c.h"
#include "tfadCrc32cKernels.h"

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

namespace
{
/** The CRC bit by bit, from the polynomial alone: the oracle for both kernels. */
std::uint32_t
BitwiseCrc32c(const std::vector<unsigned char> & bytes)
{
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const unsigned char byte : bytes)
  {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit)
    {
      crc = (crc >> 1) ^ ((crc & 1u) ? 0x82F63B78u : 0u);
    }
  }
  return ~crc;
}
} // namespace

TEST(Crc32c, TheSoftwareAndTheSse42KernelsAgreeWithTheBitwiseCrc)
{
  // A host with SSE4.2 never runs the software kernel through Crc32c: both are run here.
  std::uint32_t state = 12345;
  for (const std::size_t size : { 0u, 1u, 7u, 8u, 9u, 63u, 64u, 65u, 1000u, 4099u })
  {
    std::vector<unsigned char> bytes(size);
    for (auto & b : bytes)
    {
      state = state * 1664525u + 1013904223u;
      b = static_cast<unsigned char>(state >> 24);
    }
    const std::uint32_t expected = BitwiseCrc32c(bytes);
    EXPECT_EQ(~tfad::crc32c::Software(bytes.data(), bytes.size(), 0xFFFFFFFFu), expected) << size;
    if (tfad::crc32c::HardwareAvailable())
    {
      EXPECT_EQ(~tfad::crc32c::Hardware(bytes.data(), bytes.size(), 0xFFFFFFFFu), expected) << size;
    }
    EXPECT_EQ(tfad::Crc32c(bytes.data(), bytes.size()), expected) << size;
  }
}
