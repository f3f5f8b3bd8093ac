#ifndef tfadSidecarArgument_h
#define tfadSidecarArgument_h

#include <stdexcept>
#include <string>
#include <utility>

namespace tfad::bench
{
/** A measurement's data set argument SIDECAR:TF.json, split at its last colon: {sidecar, TF}. */
inline std::pair<std::string, std::string>
SplitSidecarArgument(const std::string & argument)
{
  const std::size_t colon = argument.rfind(':');
  if (colon == std::string::npos)
  {
    throw std::invalid_argument(argument + ": expected SIDECAR:TF.json");
  }
  return { argument.substr(0, colon), argument.substr(colon + 1) };
}
} // namespace tfad::bench

#endif
