#include "tfadRans.h"

#include <algorithm>
#include <stdexcept>

namespace tfad::rans
{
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

SlotTable::SlotTable(const FrequencyTable & table)
{
  for (std::uint32_t slot = 0; slot < kScale; ++slot)
  {
    const std::uint32_t symbol = table.SymbolAt(slot);
    m_Entry[slot] = symbol << kSymbolShift | (slot - table.Start(symbol)) << kOffsetShift | table.Frequency(symbol);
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

BackwardCoder
Encoder::StartBackward(std::size_t symbols)
{
  if (m_Words.size() < symbols + 3) // a symbol pushes at most one word, Code writes one ahead, the state two
  {
    m_Words.resize(symbols + 3);
  }
  m_Backward = BackwardCoder(m_Words.data());
  return m_Backward;
}

void
Encoder::Finish(std::vector<std::uint8_t> & out)
{
  if (m_Backward.m_Word == nullptr) // the symbols were put in coding order (or none at all)
  {
    BackwardCoder coder = StartBackward(m_Count);
    for (const Pending * p = m_Pending.data() + m_Count; p-- != m_Pending.data();)
    {
      coder.Code(p->start, p->frequency, p->scaleBits);
    }
    m_Backward = coder;
  }
  std::uint16_t * word = m_Backward.m_Word;
  *word++ = static_cast<std::uint16_t>(m_Backward.m_State);
  *word++ = static_cast<std::uint16_t>(m_Backward.m_State >> 16);
  const std::size_t start = out.size();
  out.resize(start + 2 * std::size_t(word - m_Words.data()));
  for (std::uint8_t * byte = out.data() + start; word != m_Words.data(); byte += 2)
  {
    --word;
    byte[0] = static_cast<std::uint8_t>(*word);
    byte[1] = static_cast<std::uint8_t>(*word >> 8);
  }
  m_Count = 0;
  m_Backward = BackwardCoder(nullptr);
}

} // namespace tfad::rans
