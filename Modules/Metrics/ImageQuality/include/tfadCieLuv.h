#ifndef tfadCieLuv_h
#define tfadCieLuv_h

#include <cmath>

namespace tfad
{
/** A colour in CIE 1976 L*u*v*. */
struct Luv
{
  double L = 0;
  double u = 0;
  double v = 0;
};

/** \brief Linear RGB (Rec. 709 / sRGB primaries) to CIELUV, white point = RGB (1, 1, 1).
 *
 * As docs/Method.md ("Image quality") states, with two decisions for stability: below
 * Y/Yn = (6/29)^3 the CIE linear segment L* = (29/3)^3 Y/Yn, and for X + 15Y + 3Z = 0 (black)
 * u' = u'n, v' = v'n. Finite for any finite input.
 */
Luv LinearRgbToLuv(double r, double g, double b);

/** Euclidean distance in CIELUV (inline: the LOD significances take it per histogram interval). */
inline double
DeltaE(const Luv & a, const Luv & b)
{
  return std::sqrt((a.L - b.L) * (a.L - b.L) + (a.u - b.u) * (a.u - b.u) + (a.v - b.v) * (a.v - b.v));
}

} // namespace tfad

#endif
