#include "tfadHuffman.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace tfad::huffman
{
namespace
{
/** Canonical codes for valid lengths. */
std::vector<std::uint32_t>
CanonicalCodes(const std::vector<std::uint8_t> & lengths)
{
  std::array<std::uint32_t, kMaxLength + 2> count{}, next{};
  for (std::uint8_t length : lengths)
  {
    ++count[length];
  }
  count[0] = 0;
  std::uint32_t code = 0;
  for (unsigned length = 1; length <= kMaxLength; ++length)
  {
    code = (code + count[length - 1]) << 1;
    next[length] = code;
  }
  std::vector<std::uint32_t> codes(lengths.size(), 0);
  for (std::size_t symbol = 0; symbol < lengths.size(); ++symbol)
  {
    if (lengths[symbol] > 0)
    {
      codes[symbol] = next[lengths[symbol]]++;
    }
  }
  return codes;
}
} // namespace

std::vector<std::uint8_t>
BuildLengths(const std::vector<std::uint64_t> & frequencies)
{
  std::vector<std::uint8_t> lengths(frequencies.size(), 0);
  std::vector<std::size_t>  used;
  for (std::size_t s = 0; s < frequencies.size(); ++s)
  {
    if (frequencies[s] > 0)
    {
      used.push_back(s);
    }
  }
  if (used.empty())
  {
    return lengths;
  }
  if (used.size() == 1)
  {
    lengths[used[0]] = 1;
    return lengths;
  }
  if (used.size() > (std::size_t(1) << kMaxLength))
  {
    throw std::invalid_argument("too many symbols for the Huffman length limit");
  }

  // Plain Huffman tree over the used symbols: depth of each leaf.
  struct Node
  {
    std::uint64_t weight;
    std::size_t   index;
  };
  const auto heavier = [](const Node & a, const Node & b) {
    return a.weight != b.weight ? a.weight > b.weight : a.index > b.index;
  };
  std::priority_queue<Node, std::vector<Node>, decltype(heavier)> queue(heavier);
  std::vector<std::size_t>                                        parent(2 * used.size(), 0);
  for (std::size_t n = 0; n < used.size(); ++n)
  {
    queue.push({ frequencies[used[n]], n });
  }
  std::size_t nextIndex = used.size();
  while (queue.size() > 1)
  {
    const Node a = queue.top();
    queue.pop();
    const Node b = queue.top();
    queue.pop();
    parent[a.index] = parent[b.index] = nextIndex;
    queue.push({ a.weight + b.weight, nextIndex++ });
  }
  const std::size_t root = nextIndex - 1;
  std::vector<unsigned> depth(nextIndex, 0);
  for (std::size_t n = root; n-- > 0;)
  {
    depth[n] = depth[parent[n]] + 1;
  }

  // Limit the lengths (JPEG Annex K.3): move pairs of overlong leaves up the tree.
  std::vector<std::uint32_t> perLength(std::max<unsigned>(kMaxLength + 1, *std::max_element(depth.begin(), depth.begin() + used.size()) + 1), 0);
  for (std::size_t n = 0; n < used.size(); ++n)
  {
    ++perLength[depth[n]];
  }
  for (std::size_t length = perLength.size() - 1; length > kMaxLength; --length)
  {
    while (perLength[length] > 0)
    {
      std::size_t shorter = length - 2;
      while (perLength[shorter] == 0)
      {
        --shorter;
      }
      perLength[length] -= 2;
      perLength[length - 1] += 1;
      perLength[shorter + 1] += 2;
      perLength[shorter] -= 1;
    }
  }
  // Most frequent symbols get the shortest lengths.
  std::vector<std::size_t> order = used;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return frequencies[a] > frequencies[b]; });
  std::size_t next = 0;
  for (std::size_t length = 1; length <= kMaxLength; ++length)
  {
    for (std::uint32_t n = 0; n < perLength[length]; ++n)
    {
      lengths[order[next++]] = static_cast<std::uint8_t>(length);
    }
  }
  return lengths;
}

bool
ValidLengths(const std::vector<std::uint8_t> & lengths)
{
  std::uint64_t kraft = 0;
  for (std::uint8_t length : lengths)
  {
    if (length > kMaxLength)
    {
      return false;
    }
    if (length > 0)
    {
      kraft += std::uint64_t(1) << (kMaxLength - length);
    }
  }
  return kraft <= (std::uint64_t(1) << kMaxLength);
}

std::uint64_t
CodedBits(const std::vector<std::uint8_t> & lengths, const std::uint32_t * histogram)
{
  std::uint64_t bits = 0;
  for (std::size_t s = 0; s < lengths.size(); ++s)
  {
    if (histogram[s] > 0)
    {
      if (lengths[s] == 0)
      {
        return std::numeric_limits<std::uint64_t>::max();
      }
      bits += std::uint64_t(histogram[s]) * lengths[s];
    }
  }
  return bits;
}

Encoder::Encoder(const std::vector<std::uint8_t> & lengths)
  : m_Codes(CanonicalCodes(lengths))
  , m_Lengths(lengths)
{}

Decoder::Decoder(const std::vector<std::uint8_t> & lengths)
{
  if (!ValidLengths(lengths) || lengths.size() > 256)
  {
    throw std::invalid_argument("invalid Huffman code lengths");
  }
  const std::vector<std::uint32_t> codes = CanonicalCodes(lengths);
  for (unsigned length = 1; length <= kMaxLength; ++length)
  {
    m_FirstIndex[length] = static_cast<std::uint32_t>(m_Symbols.size());
    bool first = true;
    for (std::size_t symbol = 0; symbol < lengths.size(); ++symbol)
    {
      if (lengths[symbol] != length)
      {
        continue;
      }
      if (first)
      {
        m_FirstCode[length] = codes[symbol];
        first = false;
      }
      ++m_CodeCount[length];
      m_Symbols.push_back(static_cast<std::uint8_t>(symbol));
      if (length <= kPrimaryBits)
      {
        const std::uint32_t start = codes[symbol] << (kPrimaryBits - length);
        for (std::uint32_t n = 0; n < (1u << (kPrimaryBits - length)); ++n)
        {
          m_Table[start + n] = static_cast<std::uint16_t>(symbol | (length << 8));
        }
      }
    }
  }
}

int
Decoder::ReadLong(BitReader & in) const
{
  for (unsigned length = kPrimaryBits + 1; length <= kMaxLength; ++length)
  {
    const std::uint32_t offset = in.Peek(length) - m_FirstCode[length];
    if (offset < m_CodeCount[length]) // canonical codes of one length are consecutive
    {
      in.Skip(length);
      return m_Symbols[m_FirstIndex[length] + offset];
    }
  }
  return -1;
}

} // namespace tfad::huffman
