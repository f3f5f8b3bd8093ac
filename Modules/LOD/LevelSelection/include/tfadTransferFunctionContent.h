#ifndef tfadTransferFunctionContent_h
#define tfadTransferFunctionContent_h

#include "tfadCieLuv.h"
#include "tfadTransferFunction.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace tfad
{
/** What the TF makes of a block, from its value range alone (docs/Method.md, "Significance"). */
enum class BlockClass : std::uint8_t
{
  NoContent, ///< opacity 0 for every value: discard the block
  Constant,  ///< the same colour and opacity for every value: L1 shows it exactly
  Varying    ///< ranked by significance
};

/** The TF content of a row of up to kMost stored values, L*, u* and v* apart: the side that
 *  the rows of a block's states share when DeltaEAt compares each with the exact row. */
struct ContentRow
{
  static constexpr std::size_t kMost = 16;
  std::array<double, kMost>    L, u, v;
};

/** \brief The TF content of stored values: classification of value ranges and colour distances.
 *
 * Two TF samples are compared as their opacity-weighted colours (alpha r, alpha g, alpha b)
 * in CIELUV by ΔE (a decision, docs/Method.md). Range questions take O(1) from
 * prefix counts over the stored-value table.
 */
class TransferFunctionContent
{
public:
  TransferFunctionContent(const TransferFunction & tf, const StoredValueEncoding & encoding, int lowStored,
                          int highStored);

  BlockClass Classify(int minimum, int maximum) const // inline: Fast asks it per bin and state
  {
    const std::size_t low = Index(minimum), high = Index(maximum);
    if (m_OpaqueBefore[high + 1] == m_OpaqueBefore[low])
    {
      return BlockClass::NoContent;
    }
    // Constant when no entry in (low, high] differs from the one before it.
    return m_ChangesBefore[high + 1] == m_ChangesBefore[low + 1] ? BlockClass::Constant : BlockClass::Varying;
  }
  /** ΔE between the TF content of two (fractional) stored values. */
  double     DeltaE(double a, double b) const;
  const Luv & ContentAt(int stored) const { return m_Luv[Index(stored)]; }
  /** ContentAt(values[i]) for i < count <= ContentRow::kMost, into `row`. */
  void        ContentRowAt(const std::int16_t * values, std::size_t count, ContentRow & row) const;
  /** out[i] = tfad::DeltaE(ContentAt(a[i]), b's i-th) for i < count (b from ContentRowAt), the
   *  same doubles, in the widest vector registers the CPU has: HQ's significance takes it per
   *  voxel and state. */
  void        DeltaEAt(const std::int16_t * a, const ContentRow & b, std::size_t count, double * out) const;
  /** The content table interpolated linearly between whole stored values: a fractional value
   *  at the cost of two lookups (Fast's estimates; ContentAtValue converts the colour). */
  Luv         ContentNear(double stored) const;
  /** sums[j] += weight[i · width + j] · tfad::DeltaE(ContentNear(exact[i]), ContentNear(read[i · width + j]))
   *  for i < count and j < width, i rising; each ΔE the same double, in vector registers along
   *  j: Fast's estimate from the state errors takes it with a row of a sample's states. */
  void        AddWeightedDeltaENear(const double * exact, std::size_t count, std::size_t width, const double * read,
                                    const double * weight, double * sums) const;
  /** The content of a fractional stored value (the TF interpolated, then converted). */
  Luv         ContentAtValue(double stored) const;
  /** The TF's opacity per millimetre at a stored value. */
  double      AlphaAt(int stored) const { return m_Samples[Index(stored)].alpha; }
  /** \brief The value a discarded block of range [minimum, maximum] is filled with.
   *
   * The end of its range nearer to a value with opacity: where a discarded block borders
   * visible tissue its border voxels lie between that tissue and the rest of the block, so
   * interpolation across the border comes closest to the original from that end. Any value
   * of the range is transparent; the average was the first choice and measured worse.
   */
  int         StandIn(int minimum, int maximum) const;
  /** The largest opacity per millimetre over the range. */
  double      MaxAlpha() const { return m_MaxAlpha; }
  int        Low() const { return m_Low; }
  int        High() const { return m_High; }

private:
  /** A stored value clamped to the table: the entry at or below it and the fraction towards
   *  the next (0 at the table's top). */
  std::pair<int, double> Between(double stored) const;
  std::size_t Index(int stored) const { return std::size_t(std::clamp(stored, m_Low, m_High) - m_Low); }

  int                        m_Low;
  int                        m_High;
  std::vector<ColorOpacity>  m_Samples;
  std::vector<Luv>           m_Luv;
  std::array<std::vector<double>, 3> m_LuvPlanes; ///< m_Luv's L*, u* and v*, each apart and High()'s twice, for DeltaEAt and AddWeightedDeltaENear
  std::vector<std::uint32_t> m_OpaqueBefore;  ///< entries with opacity > 0 before each index
  std::vector<std::uint32_t> m_ChangesBefore; ///< entries differing from their predecessor before each index
  std::vector<int>           m_OpaqueAtOrAbove; ///< the lowest opaque value at or above each entry; High()+1 if none
  std::vector<int>           m_OpaqueAtOrBelow; ///< the highest opaque value at or below each entry; Low()-1 if none
  double                     m_MaxAlpha = 0;
};

} // namespace tfad

#endif
