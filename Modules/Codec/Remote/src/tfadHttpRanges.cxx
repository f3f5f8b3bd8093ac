#include "tfadHttpRanges.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <stdexcept>

namespace tfad
{
std::string
AsciiLower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

namespace
{
/** Parses the decimal number at text[at...], advancing `at`; empty when there is none. */
std::optional<std::uint64_t>
Number(const std::string & text, std::size_t & at)
{
  const std::size_t start = at;
  std::uint64_t     value = 0;
  while (at < text.size() && std::isdigit(static_cast<unsigned char>(text[at])))
  {
    const std::uint64_t digit = std::uint64_t(text[at] - '0');
    if (value > (UINT64_MAX - digit) / 10)
    {
      return std::nullopt;
    }
    value = value * 10 + digit;
    ++at;
  }
  return at > start ? std::optional<std::uint64_t>(value) : std::nullopt;
}
} // namespace

std::optional<ContentRange>
ParseContentRange(const std::string & value)
{
  std::size_t at = value.find_first_not_of(' ');
  if (at == std::string::npos || AsciiLower(value.substr(at, 6)) != "bytes ")
  {
    return std::nullopt;
  }
  at = value.find_first_not_of(' ', at + 6);
  ContentRange range;
  if (at != std::string::npos && value[at] == '*')
  {
    range.served = false;
    ++at;
  }
  else
  {
    const auto first = Number(value, at);
    if (!first || at >= value.size() || value[at++] != '-')
    {
      return std::nullopt;
    }
    const auto last = Number(value, at);
    if (!last || *last < *first)
    {
      return std::nullopt;
    }
    range.first = *first;
    range.last = *last;
  }
  if (at >= value.size() || value[at++] != '/')
  {
    return std::nullopt;
  }
  if (at < value.size() && value[at] == '*')
  {
    return range.served ? std::optional<ContentRange>(range) : std::nullopt;
  }
  range.total = Number(value, at);
  if (!range.total || (range.served && range.last >= *range.total))
  {
    return std::nullopt;
  }
  return range;
}

std::string
RangeList(const std::vector<ByteRange> & ranges)
{
  std::string list;
  for (const ByteRange & r : ranges)
  {
    list += (list.empty() ? "" : ",") + std::to_string(r.offset) + "-" + std::to_string(r.offset + r.length - 1);
  }
  return list;
}

std::string
MultipartBoundary(const std::string & contentType)
{
  const std::string lower = AsciiLower(contentType);
  if (lower.find("multipart/byteranges") == std::string::npos)
  {
    return {};
  }
  const std::size_t key = lower.find("boundary=");
  if (key == std::string::npos)
  {
    return {};
  }
  std::string boundary = contentType.substr(key + 9);
  if (!boundary.empty() && boundary.front() == '"')
  {
    const std::size_t close = boundary.find('"', 1);
    return close == std::string::npos ? std::string() : boundary.substr(1, close - 1);
  }
  return boundary.substr(0, boundary.find_first_of("; \t\r\n"));
}

std::vector<BodyPart>
ParseMultipartByteRanges(const std::string & boundary, const std::vector<std::uint8_t> & body)
{
  const auto        text = reinterpret_cast<const char *>(body.data());
  const std::string delimiter = "--" + boundary;
  const auto        find = [&](const std::string & what, std::size_t from) {
    const auto found = std::search(text + from, text + body.size(), what.begin(), what.end());
    return found == text + body.size() ? std::string::npos : std::size_t(found - text);
  };
  std::vector<BodyPart> parts;
  std::size_t           at = find(delimiter, 0);
  while (true)
  {
    if (at == std::string::npos)
    {
      throw std::runtime_error("a multipart/byteranges response without its closing boundary");
    }
    at += delimiter.size();
    if (body.size() - at >= 2 && text[at] == '-' && text[at + 1] == '-')
    {
      return parts; // the closing delimiter
    }
    const std::size_t headersEnd = find("\r\n\r\n", at);
    if (headersEnd == std::string::npos)
    {
      throw std::runtime_error("a multipart/byteranges part without the end of its headers");
    }
    std::optional<ContentRange> range;
    for (std::size_t line = at; line < headersEnd;)
    {
      const std::size_t next = std::min(find("\r\n", line), headersEnd);
      const std::string header(text + line, next - line);
      if (AsciiLower(header.substr(0, 14)) == "content-range:")
      {
        range = ParseContentRange(header.substr(14));
      }
      line = next + 2;
    }
    if (!range || !range->served)
    {
      throw std::runtime_error("a multipart/byteranges part without a valid Content-Range");
    }
    const std::size_t   data = headersEnd + 4;
    const std::uint64_t length = range->last - range->first + 1;
    if (length > body.size() - data)
    {
      throw std::runtime_error("a multipart/byteranges part shorter than its Content-Range (truncated)");
    }
    parts.push_back({ range->first, body.data() + data, length });
    at = find(delimiter, data + std::size_t(length));
  }
}

} // namespace tfad
