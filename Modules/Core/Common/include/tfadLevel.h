#ifndef tfadLevel_h
#define tfadLevel_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace tfad
{
/** Voxels along each side of a block (docs/Method.md, "Blocks and levels"). */
constexpr std::size_t kBlockSide = 16;
constexpr std::size_t kBlockVoxels = kBlockSide * kBlockSide * kBlockSide;

/** \brief A block's level of detail: the side of its cube of samples, or not read at all.
 *
 * A block stream holds one part per read level, coarse to fine (L1, then the details raising
 * it to L2, L4, L8, L16), so a block at level L reads the parts 0 .. PartIndex(L).
 */
enum class Level : std::uint8_t
{
  Discarded = 0,
  L1 = 1,
  L2 = 2,
  L4 = 4,
  L8 = 8,
  L16 = 16
};

/** The levels a block can be read at, in the order of its parts. */
constexpr std::size_t                kReadLevelCount = 5;
constexpr std::array<Level, 5>       kReadLevels{ Level::L1, Level::L2, Level::L4, Level::L8, Level::L16 };
/** Every level from full to nothing: the order of the paper's table 4. */
constexpr std::array<Level, 6>       kLevelsFinestFirst{ Level::L16, Level::L8, Level::L4,
                                                   Level::L2,  Level::L1, Level::Discarded };

/** \brief Precision layers of a block's L8 and L16 details (docs/Method.md, "Precision as a level of detail").
 *
 * Precision 0 holds those details coarse (their low bits dropped), each further precision
 * restores bits, kExactPrecision restores them all. L1, L2 and L4 are always exact. A block
 * at (level, precision) reads its parts up to the level at layers up to the precision.
 */
constexpr std::size_t kPrecisionCount = 3;
constexpr std::size_t kExactPrecision = kPrecisionCount - 1;

/** True for the levels whose details have precision layers (L8 and L16). */
constexpr bool HasPrecisionLayers(Level level) { return level == Level::L8 || level == Level::L16; }

/** \brief What of a block is read: a level and, for L8 and L16, a precision (exact otherwise).
 *
 * The read states, coarse to fine, are kReadStates; the selection moves a block between them.
 */
struct BlockState
{
  Level         level = Level::Discarded;
  std::uint8_t  precision = kExactPrecision;

  constexpr bool operator==(const BlockState & other) const
  {
    return level == other.level && precision == other.precision;
  }
  constexpr bool operator!=(const BlockState & other) const { return !(*this == other); }
};
constexpr std::size_t kReadStateCount = 3 + 2 * kPrecisionCount;
/** Every state a block can be read at: L1, L2, L4, then L8 and L16 at each precision. */
constexpr std::array<BlockState, kReadStateCount> kReadStates{ {
  { Level::L1, kExactPrecision }, { Level::L2, kExactPrecision }, { Level::L4, kExactPrecision },
  { Level::L8, 0 }, { Level::L8, 1 }, { Level::L8, 2 }, { Level::L16, 0 }, { Level::L16, 1 }, { Level::L16, 2 } } };
/** The read state holding everything: L16 exact. */
constexpr std::size_t kFullState = kReadStateCount - 1;
/** A block reconstructed at every read state, 16^3 stored values each, indexed as kReadStates. */
using BlockStates = std::array<std::array<std::int16_t, kBlockVoxels>, kReadStateCount>;

/** Samples along each side (0 for Discarded). */
constexpr std::size_t Side(Level level) { return static_cast<std::size_t>(level); }
/** Samples of the block at this level (0 for Discarded). */
constexpr std::size_t SampleCount(Level level) { return Side(level) * Side(level) * Side(level); }

/** How many parts a block at this level reads: 0 for Discarded, 1 for L1, ..., 5 for L16. */
constexpr std::size_t
PartCount(Level level)
{
  switch (level)
  {
    case Level::Discarded:
      return 0;
    case Level::L1:
      return 1;
    case Level::L2:
      return 2;
    case Level::L4:
      return 3;
    case Level::L8:
      return 4;
    case Level::L16:
      return 5;
  }
  return 0;
}

/** The part that completes a read level (L1: 0, ..., L16: 4). */
constexpr std::size_t PartIndex(Level level) { return PartCount(level) - 1; }

/** The place of a read state in kReadStates. */
constexpr std::size_t
StateIndex(const BlockState & state)
{
  return HasPrecisionLayers(state.level) ? 3 + kPrecisionCount * (PartIndex(state.level) - 3) + state.precision
                                         : PartIndex(state.level);
}

/** The level that part `part` (0..4) completes. */
constexpr Level LevelOfPart(std::size_t part) { return kReadLevels[part]; }

/** True for the values a Level may hold (0, 1, 2, 4, 8, 16). */
constexpr bool
IsLevel(unsigned value)
{
  return value == 0 || value == 1 || value == 2 || value == 4 || value == 8 || value == 16;
}

/** The level of a side (1, 2, 4, 8, 16) or 0 (discarded); throws std::invalid_argument otherwise. */
inline Level
LevelOfSide(unsigned side)
{
  if (!IsLevel(side))
  {
    throw std::invalid_argument("no level has side " + std::to_string(side) + " (levels are 16, 8, 4, 2, 1)");
  }
  return static_cast<Level>(side);
}

/** "L16" ... "L1", "discarded". */
inline std::string
LevelName(Level level)
{
  return level == Level::Discarded ? std::string("discarded") : "L" + std::to_string(Side(level));
}

/** \brief Blocks per level, indexed by level. */
class LevelCounts
{
public:
  std::size_t & operator[](Level level) { return m_Counts[PartCount(level)]; }
  std::size_t   operator[](Level level) const { return m_Counts[PartCount(level)]; }
  bool          operator==(const LevelCounts & other) const { return m_Counts == other.m_Counts; }
  /** The counts in the order of kLevelsFinestFirst (the paper's table 4). */
  std::array<std::size_t, 6> FinestFirst() const
  {
    std::array<std::size_t, 6> counts{};
    for (std::size_t n = 0; n < counts.size(); ++n)
    {
      counts[n] = (*this)[kLevelsFinestFirst[n]];
    }
    return counts;
  }

private:
  std::array<std::size_t, 6> m_Counts{};
};

/** Bytes of a volume at 12 bits per voxel: the reference of every ratio (the paper's convention). */
constexpr double TwelveBitBytes(std::uint64_t voxels) { return 1.5 * static_cast<double>(voxels); }

/** A de facto compression ratio: 12 bits per voxel against the bytes read or stored. */
constexpr double
RatioAgainstTwelveBits(std::uint64_t voxels, std::uint64_t bytes)
{
  return TwelveBitBytes(voxels) / static_cast<double>(bytes);
}

} // namespace tfad

#endif
