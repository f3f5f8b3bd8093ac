#include "tfadSidecarLocation.h"

#include "tfadHttpRanges.h"
#include "tfadHttpSource.h"

#include <algorithm>

namespace tfad
{
bool
IsUrl(const std::string & location)
{
  const std::string scheme = AsciiLower(location.substr(0, location.find(':')));
  return (scheme == "http" || scheme == "https") && location.compare(scheme.size(), 3, "://") == 0;
}

bool
NamesSidecar(const std::string & location)
{
  const std::string path = IsUrl(location) ? location.substr(0, location.find_first_of("?#")) : location;
  return path.size() > 5 && AsciiLower(path.substr(path.size() - 5)) == ".tfad";
}

std::string
RedactedLocation(const std::string & location)
{
  if (!IsUrl(location))
  {
    return location;
  }
  const std::size_t authority = location.find("://") + 3;
  const std::size_t end = std::min(location.find_first_of("/?#", authority), location.size());
  const std::size_t at = location.rfind('@', end - 1);
  if (at == std::string::npos || at < authority)
  {
    return location;
  }
  return location.substr(0, authority) + "***" + location.substr(at);
}

std::unique_ptr<ByteSource>
OpenSidecarSource(const std::string & location)
{
  if (IsUrl(location))
  {
    return std::make_unique<HttpSource>(location);
  }
  return OpenFileSource(location);
}

} // namespace tfad
