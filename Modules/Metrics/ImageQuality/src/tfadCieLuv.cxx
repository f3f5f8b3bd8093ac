#include "tfadCieLuv.h"

#include <cmath>

namespace tfad
{
namespace
{
struct Xyz
{
  double X, Y, Z;
};

constexpr Xyz
ToXyz(double r, double g, double b)
{
  return { 0.412453 * r + 0.357580 * g + 0.180423 * b, 0.212671 * r + 0.715160 * g + 0.072169 * b,
           0.019334 * r + 0.119193 * g + 0.950227 * b };
}

constexpr Xyz kWhite = ToXyz(1, 1, 1);

void
Chromaticity(const Xyz & c, double & uPrime, double & vPrime)
{
  const double d = c.X + 15 * c.Y + 3 * c.Z;
  if (d <= 0)
  {
    const double dn = kWhite.X + 15 * kWhite.Y + 3 * kWhite.Z;
    uPrime = 4 * kWhite.X / dn;
    vPrime = 9 * kWhite.Y / dn;
    return;
  }
  uPrime = 4 * c.X / d;
  vPrime = 9 * c.Y / d;
}
} // namespace

Luv
LinearRgbToLuv(double r, double g, double b)
{
  const Xyz    c = ToXyz(r, g, b);
  const double y = c.Y / kWhite.Y;
  constexpr double threshold = (6.0 / 29.0) * (6.0 / 29.0) * (6.0 / 29.0);
  Luv          luv;
  luv.L = y > threshold ? 116 * std::cbrt(y) - 16 : (29.0 / 3.0) * (29.0 / 3.0) * (29.0 / 3.0) * y;
  double u, v, un, vn;
  Chromaticity(c, u, v);
  Chromaticity(kWhite, un, vn);
  luv.u = 13 * luv.L * (u - un);
  luv.v = 13 * luv.L * (v - vn);
  return luv;
}

} // namespace tfad
