#ifndef tfadEqualDeltaE_h
#define tfadEqualDeltaE_h

#include <optional>
#include <vector>

namespace tfad
{
/** One run of a scheme: the de facto ratio it reached and the ΔE_RMS it cost. */
struct CurvePoint
{
  double ratio = 0;
  double deltaE = 0;
};

/** \brief The ratio at which a scheme's curve reaches `deltaE`.
 *
 * The curve is piecewise linear between its points taken in order of ratio. Of several
 * crossings the one at the highest ratio counts (the most a scheme gets for that error);
 * nothing when the level is outside the curve's ΔE range.
 */
std::optional<double> RatioAtDeltaE(std::vector<CurvePoint> curve, double deltaE);

/** The ΔE_RMS of a curve at `ratio` (piecewise linear); nothing outside its ratio range. */
std::optional<double> DeltaEAtRatio(std::vector<CurvePoint> curve, double ratio);

} // namespace tfad

#endif
