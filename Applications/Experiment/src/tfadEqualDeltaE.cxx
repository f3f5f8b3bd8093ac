#include "tfadEqualDeltaE.h"

#include <algorithm>

namespace tfad
{
namespace
{
void
SortByRatio(std::vector<CurvePoint> & curve)
{
  std::sort(curve.begin(), curve.end(), [](const CurvePoint & a, const CurvePoint & b) { return a.ratio < b.ratio; });
}
} // namespace

std::optional<double>
RatioAtDeltaE(std::vector<CurvePoint> curve, double deltaE)
{
  SortByRatio(curve);
  for (std::size_t k = curve.size(); k-- > 0;)
  {
    const CurvePoint & b = curve[k];
    if (b.deltaE == deltaE)
    {
      return b.ratio;
    }
    if (k == 0)
    {
      break;
    }
    const CurvePoint & a = curve[k - 1];
    if ((a.deltaE - deltaE) * (b.deltaE - deltaE) < 0)
    {
      return a.ratio + (b.ratio - a.ratio) * (deltaE - a.deltaE) / (b.deltaE - a.deltaE);
    }
  }
  return std::nullopt;
}

std::optional<double>
DeltaEAtRatio(std::vector<CurvePoint> curve, double ratio)
{
  SortByRatio(curve);
  for (std::size_t k = 0; k < curve.size(); ++k)
  {
    const CurvePoint & b = curve[k];
    if (b.ratio == ratio)
    {
      return b.deltaE;
    }
    if (k > 0 && curve[k - 1].ratio < ratio && ratio < b.ratio)
    {
      const CurvePoint & a = curve[k - 1];
      return a.deltaE + (b.deltaE - a.deltaE) * (ratio - a.ratio) / (b.ratio - a.ratio);
    }
  }
  return std::nullopt;
}

} // namespace tfad
