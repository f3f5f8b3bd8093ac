#include "tfadMemoryLimit.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
std::uint64_t
ParseLimit(const std::string & text)
{
  std::size_t         end = 0;
  unsigned long long  value = 0;
  try
  {
    // std::stoull takes "-1" as 2^64 - 1: only digits may start a count.
    value = std::isdigit(static_cast<unsigned char>(text[0])) ? std::stoull(text, &end) : 0;
  }
  catch (const std::logic_error &)
  {
    end = 0;
  }
  const std::string suffix = text.substr(end);
  const std::string units = "KMGT";
  std::uint64_t     scale = 1;
  if (suffix.size() == 1 && units.find(char(std::toupper(suffix[0]))) != std::string::npos)
  {
    scale = std::uint64_t(1) << (10 * (units.find(char(std::toupper(suffix[0]))) + 1));
  }
  else if (!suffix.empty() || end == 0 || value == 0)
  {
    throw std::runtime_error("TFAD_MEMORY_LIMIT '" + text + "': not a byte count (e.g. 8G, 512M, 1000000)");
  }
  if (value > std::numeric_limits<std::uint64_t>::max() / scale)
  {
    throw std::runtime_error("TFAD_MEMORY_LIMIT '" + text + "': too large");
  }
  return value * scale;
}
} // namespace

std::uint64_t
MemoryLimit()
{
  const long    pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  std::uint64_t limit = pages > 0 && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize)
                                                  : std::numeric_limits<std::uint64_t>::max();
  if (const char * text = std::getenv("TFAD_MEMORY_LIMIT"); text != nullptr && *text != '\0')
  {
    limit = ParseLimit(text);
  }
  // An address-space limit (ulimit -v) allows no more, whatever the machine has or one asks.
  if (rlimit space{}; ::getrlimit(RLIMIT_AS, &space) == 0 && space.rlim_cur != RLIM_INFINITY)
  {
    limit = std::min<std::uint64_t>(limit, space.rlim_cur);
  }
  return limit;
}

std::string
ByteCountText(std::uint64_t bytes)
{
  const char *       units[] = { "KiB", "MiB", "GiB", "TiB", "PiB", "EiB" };
  std::ostringstream text;
  if (bytes < 1024)
  {
    text << bytes << " bytes";
    return text.str();
  }
  double value = double(bytes) / 1024;
  int    unit = 0;
  while (value >= 1024 && unit < 5)
  {
    value /= 1024;
    ++unit;
  }
  text.precision(value < 10 ? 2 : 3);
  text << value << ' ' << units[unit];
  return text.str();
}

std::uint64_t
RequireMemory(std::initializer_list<std::uint64_t> factors, const std::string & what)
{
  std::uint64_t      bytes = 1;
  bool               overflow = false;
  std::ostringstream product;
  for (const std::uint64_t factor : factors)
  {
    product << (product.tellp() > 0 ? " x " : "") << factor;
    if (factor != 0 && bytes > std::numeric_limits<std::uint64_t>::max() / factor)
    {
      overflow = true;
    }
    bytes *= factor;
  }
  const std::uint64_t limit = MemoryLimit();
  if (overflow || bytes > limit)
  {
    throw std::runtime_error(what + " needs " + (overflow ? "more than 2^64 bytes" : ByteCountText(bytes)) + " (" +
                             product.str() + " bytes), more than the memory limit of " + ByteCountText(limit) +
                             " (the machine's memory or address-space limit, or TFAD_MEMORY_LIMIT)");
  }
  return bytes;
}

} // namespace tfad
