#include "tfadRangeCache.h"

#include <algorithm>
#include <cstring>

namespace tfad
{
std::vector<ByteRange>
RangeCache::Missing(const std::vector<ByteRange> & ranges, std::uint64_t gap) const
{
  std::vector<ByteRange> missing;
  const auto             add = [&](std::uint64_t begin, std::uint64_t end) {
    if (!missing.empty() && missing.back().offset + missing.back().length + gap >= begin)
    {
      missing.back().length = std::max(missing.back().offset + missing.back().length, end) - missing.back().offset;
    }
    else
    {
      missing.push_back({ begin, end - begin });
    }
  };
  for (const ByteRange & range : ranges)
  {
    std::uint64_t       at = range.offset;
    const std::uint64_t end = range.offset + range.length;
    // The first span that could hold `at`: the last one starting at or before it.
    auto span = m_Spans.upper_bound(at);
    if (span != m_Spans.begin())
    {
      --span;
    }
    for (; at < end && span != m_Spans.end() && span->first < end; ++span)
    {
      const std::uint64_t spanEnd = span->first + span->second.size();
      if (spanEnd <= at)
      {
        continue;
      }
      if (span->first > at)
      {
        add(at, span->first);
      }
      at = spanEnd;
    }
    if (at < end)
    {
      add(at, end);
    }
  }
  return missing;
}

void
RangeCache::Insert(std::uint64_t offset, const std::uint8_t * data, std::uint64_t length)
{
  for (const ByteRange & piece : Missing({ { offset, length } }))
  {
    const std::uint8_t * from = data + (piece.offset - offset);
    m_Spans.emplace(piece.offset, std::vector<std::uint8_t>(from, from + piece.length));
    m_Bytes += piece.length;
  }
}

bool
RangeCache::Copy(std::uint64_t offset, std::uint64_t length, std::uint8_t * out) const
{
  if (length == 0)
  {
    return true;
  }
  if (!Missing({ { offset, length } }).empty())
  {
    return false;
  }
  auto span = std::prev(m_Spans.upper_bound(offset));
  for (std::uint64_t at = offset, end = offset + length; at < end; ++span)
  {
    const std::uint64_t from = at - span->first;
    const std::uint64_t n = std::min<std::uint64_t>(span->second.size() - from, end - at);
    std::memcpy(out + (at - offset), span->second.data() + from, n);
    at += n;
  }
  return true;
}

} // namespace tfad
