#ifndef tfadCrc32c_h
#define tfadCrc32c_h

#include <cstddef>
#include <cstdint>

namespace tfad
{
/** \brief CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), as in iSCSI and ext4.
 *
 * Crc32c("123456789") == 0xE3069283. Uses the SSE4.2 instruction where the CPU has it.
 * Pass a previous result as `crc` to continue a checksum over several buffers.
 */
std::uint32_t Crc32c(const void * data, std::size_t size, std::uint32_t crc = 0);

} // namespace tfad

#endif
