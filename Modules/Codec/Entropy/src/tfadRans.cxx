#include "tfadRans.h"

#include <algorithm>
#include <stdexcept>

namespace tfad::rans
{
namespace
{
/** ReciprocalOf every frequency 0..kScale (0 is never coded). One table for all: the
 *  frequency tables stay as compact as the decoder needs them. */
struct Reciprocals
{
  constexpr Reciprocals()
  {
    for (std::uint32_t d = 1; d <= kScale; ++d)
    {
      of[d] = ReciprocalOf(d);
    }
  }
  std::uint64_t of[kScale + 1] = {};
};
constexpr Reciprocals kReciprocals;
} // namespace

FrequencyTable::FrequencyTable(const std::vector<std::uint16_t> & frequencies, unsigned fallback)
{
  if (!IsValid(frequencies) || fallback >= kMaxSymbols)
  {
    throw std::invalid_argument("rANS frequencies must sum to the scale");
  }
  std::uint32_t start = 0;
  for (std::size_t s = 0; s < frequencies.size(); ++s)
  {
    m_Frequency[s] = frequencies[s];
    m_Start[s] = static_cast<std::uint16_t>(start);
    std::fill(m_Symbol.begin() + start, m_Symbol.begin() + start + frequencies[s], static_cast<std::uint8_t>(s));
    start += frequencies[s];
  }
  if (start == 0)
  {
    m_Frequency[fallback] = static_cast<std::uint16_t>(kScale);
    m_Start[fallback] = 0;
    m_Symbol.fill(static_cast<std::uint8_t>(fallback));
  }
}

bool
FrequencyTable::IsValid(const std::vector<std::uint16_t> & frequencies)
{
  std::uint32_t sum = 0;
  for (std::uint16_t f : frequencies)
  {
    sum += f;
  }
  return frequencies.size() <= kMaxSymbols && (sum == kScale || sum == 0);
}

std::vector<std::uint16_t>
FrequencyTable::Normalize(const std::vector<std::uint64_t> & counts)
{
  if (counts.size() > kMaxSymbols)
  {
    throw std::invalid_argument("too many symbols for a rANS table");
  }
  std::vector<std::uint16_t> frequencies(counts.size(), 0);
  std::uint64_t              total = 0;
  for (std::uint64_t c : counts)
  {
    total += c;
  }
  if (total == 0)
  {
    return frequencies;
  }
  std::int64_t sum = 0;
  for (std::size_t s = 0; s < counts.size(); ++s)
  {
    if (counts[s] > 0)
    {
      const double share = double(counts[s]) * kScale / double(total);
      frequencies[s] = static_cast<std::uint16_t>(std::max(1.0, share + 0.5));
      sum += frequencies[s];
    }
  }
  // Fix the rounding on the symbol whose cost changes least: the most frequent one, or, when
  // it must give more than it can, the next ones (each keeps at least 1).
  while (sum != kScale)
  {
    const auto largest = std::max_element(frequencies.begin(), frequencies.end());
    if (sum < kScale)
    {
      *largest = static_cast<std::uint16_t>(*largest + (kScale - sum));
      sum = kScale;
      continue;
    }
    std::size_t best = counts.size();
    for (std::size_t s = 0; s < counts.size(); ++s)
    {
      if (frequencies[s] > 1 && (best == counts.size() || frequencies[s] > frequencies[best]))
      {
        best = s;
      }
    }
    const auto give = static_cast<std::uint16_t>(std::min<std::int64_t>(sum - kScale, frequencies[best] - 1));
    frequencies[best] = static_cast<std::uint16_t>(frequencies[best] - give);
    sum -= give;
  }
  return frequencies;
}

void
Encoder::Finish(std::vector<std::uint8_t> & out)
{
  m_Words.resize(m_Count + 2); // a symbol emits at most one word
  std::uint16_t * word = m_Words.data();
  std::uint32_t   state = kLow;
  for (const Pending * p = m_Pending.data() + m_Count; p-- != m_Pending.data();)
  {
    const std::uint64_t limit = std::uint64_t((kLow >> p->scaleBits) << 16) * p->frequency; // 2^32 at probability 1
    if (state >= limit)
    {
      *word++ = static_cast<std::uint16_t>(state);
      state >>= 16;
    }
    const std::uint32_t quotient = DivideByReciprocal(state, kReciprocals.of[p->frequency]);
    state = (quotient << p->scaleBits) + (state - quotient * p->frequency) + p->start;
  }
  *word++ = static_cast<std::uint16_t>(state);
  *word++ = static_cast<std::uint16_t>(state >> 16);
  const std::size_t start = out.size();
  out.resize(start + 2 * std::size_t(word - m_Words.data()));
  for (std::uint8_t * byte = out.data() + start; word != m_Words.data(); byte += 2)
  {
    --word;
    byte[0] = static_cast<std::uint8_t>(*word);
    byte[1] = static_cast<std::uint8_t>(*word >> 8);
  }
  m_Count = 0;
}

} // namespace tfad::rans
