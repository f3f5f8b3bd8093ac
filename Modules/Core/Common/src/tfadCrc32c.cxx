#include "tfadCrc32c.h"
#include "tfadCrc32cKernels.h"

#include <array>
#include <cstring>

#if defined(__x86_64__)
#  include <nmmintrin.h>
#endif

namespace tfad
{
namespace
{
constexpr std::uint32_t kPolynomial = 0x82F63B78u;

/** Slicing-by-8 tables: table[k][b] is the CRC of byte b followed by k zero bytes. */
struct Tables
{
  std::array<std::array<std::uint32_t, 256>, 8> t{};
  Tables()
  {
    for (std::uint32_t b = 0; b < 256; ++b)
    {
      std::uint32_t c = b;
      for (int bit = 0; bit < 8; ++bit)
      {
        c = (c >> 1) ^ ((c & 1u) ? kPolynomial : 0u);
      }
      t[0][b] = c;
    }
    for (std::size_t k = 1; k < 8; ++k)
    {
      for (std::uint32_t b = 0; b < 256; ++b)
      {
        t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFFu];
      }
    }
  }
};

} // namespace

namespace crc32c
{
std::uint32_t
Software(const unsigned char * p, std::size_t size, std::uint32_t crc)
{
  static const Tables tables;
  const auto &        t = tables.t;
  while (size >= 8)
  {
    std::uint64_t word;
    std::memcpy(&word, p, 8);
    word ^= crc; // little-endian: the CRC folds into the first four bytes
    crc = t[7][word & 0xFF] ^ t[6][(word >> 8) & 0xFF] ^ t[5][(word >> 16) & 0xFF] ^ t[4][(word >> 24) & 0xFF] ^
          t[3][(word >> 32) & 0xFF] ^ t[2][(word >> 40) & 0xFF] ^ t[1][(word >> 48) & 0xFF] ^ t[0][word >> 56];
    p += 8;
    size -= 8;
  }
  while (size-- > 0)
  {
    crc = (crc >> 8) ^ t[0][(crc ^ *p++) & 0xFFu];
  }
  return crc;
}

#if defined(__x86_64__)
__attribute__((target("sse4.2"))) std::uint32_t
Hardware(const unsigned char * p, std::size_t size, std::uint32_t crc)
{
  std::uint64_t c = crc;
  while (size >= 8)
  {
    std::uint64_t word;
    std::memcpy(&word, p, 8);
    c = _mm_crc32_u64(c, word);
    p += 8;
    size -= 8;
  }
  std::uint32_t c32 = static_cast<std::uint32_t>(c);
  while (size-- > 0)
  {
    c32 = _mm_crc32_u8(c32, *p++);
  }
  return c32;
}

bool
HardwareAvailable()
{
  static const bool hasSse42 = __builtin_cpu_supports("sse4.2");
  return hasSse42;
}
#else
bool
HardwareAvailable()
{
  return false;
}
#endif
} // namespace crc32c

std::uint32_t
Crc32c(const void * data, std::size_t size, std::uint32_t crc)
{
  const auto * p = static_cast<const unsigned char *>(data);
  crc = ~crc;
#if defined(__x86_64__)
  crc = crc32c::HardwareAvailable() ? crc32c::Hardware(p, size, crc) : crc32c::Software(p, size, crc);
#else
  crc = crc32c::Software(p, size, crc);
#endif
  return ~crc;
}

} // namespace tfad
