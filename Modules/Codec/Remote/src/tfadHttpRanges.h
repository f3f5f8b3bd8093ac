#ifndef tfadHttpRanges_h
#define tfadHttpRanges_h

#include "tfadByteSource.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tfad
{
/** ASCII lower case: HTTP's header names, schemes and units compare without case. */
std::string AsciiLower(std::string text);

/** A Content-Range header: "bytes first-last/total", or on a 416 the total alone (nothing served). */
struct ContentRange
{
  bool          served = true; ///< false for "bytes * /total"
  std::uint64_t first = 0, last = 0;
  std::optional<std::uint64_t> total; ///< empty for "/*"
};
/** Parses a Content-Range value; empty when it is not one. */
std::optional<ContentRange> ParseContentRange(const std::string & value);

/** Ranges as libcurl's CURLOPT_RANGE takes them: "a-b,c-d" (inclusive byte positions). */
std::string RangeList(const std::vector<ByteRange> & ranges);

/** One part of a byte-range response body. */
struct BodyPart
{
  std::uint64_t        offset = 0;
  const std::uint8_t * data = nullptr;
  std::uint64_t        length = 0;
};
/** The boundary of a "multipart/byteranges; boundary=..." content type; empty for any other type. */
std::string MultipartBoundary(const std::string & contentType);
/** The parts of a multipart/byteranges body (RFC 9110, 14.6); std::runtime_error when malformed. */
std::vector<BodyPart> ParseMultipartByteRanges(const std::string & boundary, const std::vector<std::uint8_t> & body);

} // namespace tfad

#endif
