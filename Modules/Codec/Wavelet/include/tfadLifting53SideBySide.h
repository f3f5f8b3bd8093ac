#ifndef tfadLifting53SideBySide_h
#define tfadLifting53SideBySide_h

#include "tfadLevel.h"

#include <cstddef>
#include <cstdint>

namespace tfad::wavelet
{
/** \brief The inverse 5/3 transform (Inverse53) of `count` blocks at once, held side by side.
 *
 * Coefficient n of block k lies at `blocks[n * count + k]`, as the entropy decoder's lanes hold
 * them (tfadRefinementLanes.h), so every lifting step, along x, y or z alike, is the same
 * operation on a contiguous run of `count` values: 16-lane vectors with no shuffle and no
 * transpose. One block alone, x needs a shuffle per step and runs four lanes wide.
 * Each block ends as Inverse53 would leave it, bit for bit. `count` is a multiple of 16;
 * `blocks` holds 4096 * count values. Needs SideBySideInverseAvailable().
 */
void Inverse53SideBySide(std::int32_t * blocks, std::size_t count, Level level);

/** True if this processor runs Inverse53SideBySide (AVX-512 F). */
bool SideBySideInverseAvailable();

} // namespace tfad::wavelet

#endif
