#include "tfadReadableText.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace tfad
{
std::string
CountText(std::uint64_t count, const std::string & singular, const std::string & plural)
{
  return std::to_string(count) + " " + (count == 1 ? singular : plural.empty() ? singular + "s" : plural);
}

std::string
DurationText(double seconds)
{
  std::ostringstream text;
  const double       ms = 1000 * seconds;
  if (ms < 10)
  {
    text << std::fixed << std::setprecision(1) << ms << " ms";
  }
  else if (ms < 999.5)
  {
    text << std::lround(ms) << " ms";
  }
  else if (seconds < 9.995)
  {
    text << std::fixed << std::setprecision(2) << seconds << " s";
  }
  else if (seconds < 119.5)
  {
    text << std::fixed << std::setprecision(seconds < 99.95 ? 1 : 0) << seconds << " s";
  }
  else
  {
    const long whole = std::lround(seconds);
    text << whole / 60 << " min " << whole % 60 << " s";
  }
  return text.str();
}
} // namespace tfad
