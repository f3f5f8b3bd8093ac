#include "tfadStoredValueEncoding.h"

#include <sstream>

#include <algorithm>
#include <cmath>

namespace tfad
{
StoredValueEncoding
StoredValueEncoding::UnsignedCT12()
{
  return StoredValueEncoding{};
}

StoredValueEncoding
StoredValueEncoding::SignedCT16WithPadding()
{
  StoredValueEncoding encoding = UnsignedCT12().AsInt16();
  encoding.rescaleIntercept = 0.0;
  encoding.paddingValue = -2000;
  return encoding;
}

StoredValueEncoding
StoredValueEncoding::PlainInt16()
{
  StoredValueEncoding encoding = StoredValueEncoding{}.AsInt16();
  encoding.rescaleIntercept = 0.0;
  encoding.rescaleType.clear();
  return encoding;
}

StoredValueEncoding
StoredValueEncoding::AsInt16() const
{
  StoredValueEncoding encoding = *this;
  encoding.bitsAllocated = encoding.bitsStored = 16;
  encoding.highBit = 15;
  encoding.isSigned = true;
  return encoding;
}

std::int16_t
StoredValueEncoding::StoredFromModality(double value) const
{
  const double stored = std::round((value - rescaleIntercept) / rescaleSlope);
  return static_cast<std::int16_t>(std::clamp(stored, double(SmallestStoredValue()), double(LargestStoredValue())));
}

std::string
RescaleProblem(const StoredValueEncoding & e)
{
  const double slope = std::abs(e.rescaleSlope);
  if (std::isfinite(slope) && slope >= kMinimumRescaleSlope && slope <= kMaximumRescaleSlope &&
      std::abs(e.rescaleIntercept) <= kMaximumRescaleIntercept)
  {
    return {};
  }
  std::ostringstream text;
  text << "rescale slope " << e.rescaleSlope << ", intercept " << e.rescaleIntercept << ": the slope must be "
       << kMinimumRescaleSlope << " to " << kMaximumRescaleSlope << " in magnitude, the intercept at most "
       << kMaximumRescaleIntercept;
  return text.str();
}

} // namespace tfad
