#ifndef tfadDisplayColor_h
#define tfadDisplayColor_h

#include <array>
#include <cstdint>

namespace tfad
{
/** The sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0, 1]. */
double SrgbEncode(double linear);
/** The inverse: the linear value of an sRGB-encoded one, clamped to [0, 1]. */
double SrgbDecode(double encoded);

/** A premultiplied linear RGBA pixel composited over `background` (linear RGB), as 8-bit sRGB. */
std::array<std::uint8_t, 3> CompositeToSrgb8(const float * rgba, const std::array<double, 3> & background);

} // namespace tfad

#endif
