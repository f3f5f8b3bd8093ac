#include "tfadSidecarLocation.h"

#include "tfadHttpRanges.h"
#include "tfadHttpSource.h"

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
