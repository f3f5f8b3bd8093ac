#ifndef tfadBitStream_h
#define tfadBitStream_h

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace tfad
{
/** \brief Appends bits most significant first to a byte vector. */
class BitWriter
{
public:
  explicit BitWriter(std::vector<std::uint8_t> & bytes)
    : m_Bytes(bytes)
  {}

  /** Writes the low `count` bits of `value` (count <= 32). */
  void Write(std::uint32_t value, unsigned count)
  {
    m_Buffer = (m_Buffer << count) | (std::uint64_t(value) & ((std::uint64_t(1) << count) - 1));
    m_Count += count;
    while (m_Count >= 8)
    {
      m_Count -= 8;
      m_Bytes.push_back(static_cast<std::uint8_t>(m_Buffer >> m_Count));
    }
  }

  /** Pads with zero bits to the next byte boundary. */
  void Flush()
  {
    if (m_Count > 0)
    {
      m_Bytes.push_back(static_cast<std::uint8_t>(m_Buffer << (8 - m_Count)));
      m_Count = 0;
    }
  }

private:
  std::vector<std::uint8_t> & m_Bytes;
  std::uint64_t               m_Buffer = 0;
  unsigned                    m_Count = 0;
};

/** \brief Reads bits most significant first from a byte range; past its end it reads zeros
 *  and Overrun() turns true, so a decoder can tell truncated input from valid input. */
class BitReader
{
public:
  BitReader(const std::uint8_t * data, std::size_t size)
    : m_Data(data)
    , m_Size(size)
  {
    Refill();
  }

  /** At least 57 bits are available after a refill. */
  void Refill()
  {
    if (m_Offset + 8 <= m_Size)
    {
      std::uint64_t word;
      std::memcpy(&word, m_Data + m_Offset, 8);
      word = __builtin_bswap64(word);
      m_Buffer |= word >> m_Count;
      const unsigned bytes = (63 - m_Count) >> 3;
      m_Offset += bytes;
      m_Count += bytes * 8;
      return;
    }
    while (m_Count <= 56)
    {
      const std::uint64_t byte = m_Offset < m_Size ? m_Data[m_Offset] : 0;
      ++m_Offset; // may pass the end: counted as zeros, never read
      m_Buffer |= byte << (56 - m_Count);
      m_Count += 8;
    }
  }

  /** Refills only when fewer than `bits` (<= 57) are left. */
  void Ensure(unsigned bits)
  {
    if (m_Count < bits)
    {
      Refill();
    }
  }

  std::uint32_t Peek(unsigned count) const { return static_cast<std::uint32_t>(m_Buffer >> (64 - count)); }
  void          Skip(unsigned count)
  {
    m_Buffer <<= count;
    m_Count -= count;
  }
  /** The next `count` bits (0..32; 0 gives 0) without a branch. */
  std::uint32_t Read(unsigned count)
  {
    const auto value = static_cast<std::uint32_t>((m_Buffer >> 1) >> (63 - count));
    Skip(count);
    return value;
  }

  /** Bits consumed so far. */
  std::size_t Consumed() const { return m_Offset * 8 - m_Count; }
  bool        Overrun() const { return Consumed() > m_Size * 8; }

private:
  const std::uint8_t * m_Data;
  std::size_t          m_Size;
  std::size_t          m_Offset = 0;
  std::uint64_t        m_Buffer = 0;
  unsigned             m_Count = 0;
};

} // namespace tfad

#endif
