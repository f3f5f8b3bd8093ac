#ifndef tfadClassification_h
#define tfadClassification_h

#include "tfadTransferFunction.h"

#include <array>
#include <vector>

namespace tfad
{
/** Premultiplied colour and opacity of one ray segment. */
struct SegmentColor
{
  float r = 0, g = 0, b = 0, a = 0;
};

/** \brief Post-classification: the TF at the sample, opacity corrected for the segment length.
 *
 * Classifiers are the ray caster's replaceable compositing functors: Prepare() turns a sample
 * value into what the classifier needs of it (once per sample, as every sample is the back of
 * one segment and the front of the next), Segment() classifies the segment between two.
 */
class PointClassifier
{
public:
  using Prepared = float;

  explicit PointClassifier(const TransferFunctionTable & table)
    : m_Table(table)
  {}
  Prepared Prepare(float value) const { return value; }
  /** `front` is unused: the segment takes the TF at its back sample. */
  SegmentColor Segment(const Prepared & front, const Prepared & back, float length) const;
  SegmentColor operator()(float front, float back, float length) const { return Segment(front, back, length); }

  /** The TF at a fractional stored value (linear between entries). */
  TransferFunctionTable::Entry At(float value) const;

private:
  const TransferFunctionTable & m_Table;
};

/** \brief Pre-integrated classification (Engel et al. 2001) with 1D integral tables.
 *
 * With T(s) = integral of tau and K(s) = integral of colour * tau over stored values, a
 * segment from s_f to s_b of length d gets opacity 1 - exp(-d (T(s_b) - T(s_f)) / (s_b - s_f))
 * and colour (K(s_b) - K(s_f)) / (T(s_b) - T(s_f)): exact for piecewise-linear TFs in the
 * extinction, approximate in the colour (it leaves out self-attenuation inside the segment).
 * Where front and back are (nearly) equal it is the plain TF sample, exactly. The tables
 * need 4 doubles per stored value (128 KB for 12 bits) instead of a 2D table's 256 MB.
 */
class PreIntegratedClassifier
{
public:
  /** A sample value with the extinction integral T up to it (K is only needed where T moves). */
  struct Prepared
  {
    float  value;
    double extinction;
  };

  explicit PreIntegratedClassifier(const TransferFunctionTable & table);
  Prepared     Prepare(float value) const { return { value, Integral<1>(value)[0] }; }
  SegmentColor Segment(const Prepared & front, const Prepared & back, float length) const;
  SegmentColor operator()(float front, float back, float length) const
  {
    return Segment(Prepare(front), Prepare(back), length);
  }

private:
  /** T (and K for N = 4) at a fractional stored value: the exact integrals of the linear interpolants. */
  template <std::size_t N>
  std::array<double, N> Integral(float value) const;

  PointClassifier                    m_Point;
  const TransferFunctionTable &      m_Table;
  int                                m_Low;
  std::vector<std::array<double, 4>> m_Integral; ///< T, K_r, K_g, K_b at each stored value
};

} // namespace tfad

#endif
