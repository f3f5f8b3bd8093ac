// libFuzzer target: any bytes as what a server answers a byte-range request with. The first
// line is a Content-Range value, the second a Content-Type, the rest the body: each parse must
// give a value or refuse (std::runtime_error), and every part it gives must lie inside the body.
#include "tfadHttpRanges.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t * data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char *>(data), size);
  const std::size_t first = text.find('\n');
  const std::size_t second = first == std::string::npos ? std::string::npos : text.find('\n', first + 1);
  if (second == std::string::npos)
  {
    return 0;
  }
  if (const auto range = tfad::ParseContentRange(text.substr(0, first)); range && range->served && range->last < range->first)
  {
    std::abort(); // a range that ends before it starts
  }
  const std::string               boundary = tfad::MultipartBoundary(text.substr(first + 1, second - first - 1));
  const std::vector<std::uint8_t> body(data + second + 1, data + size);
  if (boundary.empty())
  {
    return 0;
  }
  try
  {
    for (const tfad::BodyPart & part : tfad::ParseMultipartByteRanges(boundary, body))
    {
      if (part.data < body.data() || part.data + part.length > body.data() + body.size())
      {
        std::abort(); // a part outside the body it was cut from
      }
    }
  }
  catch (const std::runtime_error &)
  {
  }
  return 0;
}
