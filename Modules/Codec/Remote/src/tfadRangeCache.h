#ifndef tfadRangeCache_h
#define tfadRangeCache_h

#include "tfadByteSource.h"

#include <cstdint>
#include <map>
#include <vector>

namespace tfad
{
/** \class RangeCache
 * \brief The bytes of a source fetched so far, as spans that do not overlap.
 *
 * Not thread-safe: the remote source guards it. Holds what was fetched until destroyed (at
 * most the source's size); a re-selection then fetches only what it adds.
 */
class RangeCache
{
public:
  /** The parts of `ranges` (ascending) not held, adjacent parts and parts at most `gap`
   *  bytes apart merged (fetching a small gap costs less than another range). */
  std::vector<ByteRange> Missing(const std::vector<ByteRange> & ranges, std::uint64_t gap = 0) const;
  /** Holds `length` bytes at `offset`; bytes already held are kept as they are. */
  void Insert(std::uint64_t offset, const std::uint8_t * data, std::uint64_t length);
  /** Copies `length` bytes at `offset` into `out` if all are held; false (nothing copied) if not. */
  bool Copy(std::uint64_t offset, std::uint64_t length, std::uint8_t * out) const;
  std::uint64_t Bytes() const { return m_Bytes; }
  std::size_t   SpanCount() const { return m_Spans.size(); }

private:
  std::map<std::uint64_t, std::vector<std::uint8_t>> m_Spans; ///< by first byte
  std::uint64_t                                      m_Bytes = 0;
};

} // namespace tfad

#endif
