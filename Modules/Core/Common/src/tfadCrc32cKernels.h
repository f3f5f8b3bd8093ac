#ifndef tfadCrc32cKernels_h
#define tfadCrc32cKernels_h

#include <cstddef>
#include <cstdint>

/** The two ways Crc32c computes, on the inverted CRC (private: for Crc32c and its tests, which
 *  check the one a host does not pick). */
namespace tfad::crc32c
{
/** Slicing by 8, any CPU. */
std::uint32_t Software(const unsigned char * p, std::size_t size, std::uint32_t crc);
/** The SSE4.2 instruction; only where HardwareAvailable(). */
std::uint32_t Hardware(const unsigned char * p, std::size_t size, std::uint32_t crc);
bool          HardwareAvailable();
} // namespace tfad::crc32c

#endif
