#ifndef tfadMemoryLimit_h
#define tfadMemoryLimit_h

#include <cstdint>
#include <initializer_list>
#include <string>

namespace tfad
{
/** \brief The most memory one volume-sized allocation may take, in bytes.
 *
 * TFAD_MEMORY_LIMIT if set (bytes, or with a K, M, G or T suffix, powers of 1024), else the
 * machine's physical memory; at most the process's address-space limit (ulimit -v). Sizes come from headers that may lie (a 4 MB file can announce
 * 4096^3 voxels); an allocation past the limit is refused with its size before it is made,
 * instead of swapping the machine or dying in the kernel's OOM killer.
 */
std::uint64_t MemoryLimit();

/** The product of `factors` (counts and the element size) in bytes; throws std::runtime_error
 *  "<what> needs N bytes (...), more than the memory limit of M" when it overflows 64 bits or
 *  exceeds MemoryLimit(). */
std::uint64_t RequireMemory(std::initializer_list<std::uint64_t> factors, const std::string & what);

/** Bytes for people: "4.8 GiB", "120 MiB", "512 bytes". */
std::string ByteCountText(std::uint64_t bytes);

} // namespace tfad

#endif
