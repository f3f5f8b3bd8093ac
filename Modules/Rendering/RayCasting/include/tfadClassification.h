#ifndef tfadClassification_h
#define tfadClassification_h

#include "tfadTransferFunction.h"

#include <algorithm>
#include <array>
#include <cmath>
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
 * Both are inline: they run once per sample.
 */
class PointClassifier
{
public:
  using Prepared = float;

  explicit PointClassifier(const TransferFunctionTable & table)
    : m_Table(table)
    , m_Low(float(table.Low()))
    , m_High(float(table.High()))
  {}
  Prepared Prepare(float value) const { return value; }
  /** `front` is unused: the segment takes the TF at its back sample. */
  SegmentColor Segment(const Prepared &, const Prepared & back, float length) const
  {
    const TransferFunctionTable::Entry e = At(back);
    if (e.tau <= 0)
    {
      return {};
    }
    const float a = 1.0f - std::exp(-e.tau * length);
    return { e.r * a, e.g * a, e.b * a, a };
  }
  SegmentColor operator()(float front, float back, float length) const { return Segment(front, back, length); }

  /** The TF at a fractional stored value (linear between entries). */
  TransferFunctionTable::Entry At(float value) const
  {
    const float u = std::min(std::max(value, m_Low), m_High) - m_Low;
    const auto  last = static_cast<int>(m_Table.Entries().size()) - 1;
    const int   i = std::min(static_cast<int>(u), std::max(last - 1, 0));
    const float f = u - float(i);
    const auto & a = m_Table.Entries()[std::size_t(i)];
    const auto & b = m_Table.Entries()[std::size_t(std::min(i + 1, last))];
    return { a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), a.tau + f * (b.tau - a.tau) };
  }

private:
  const TransferFunctionTable & m_Table;
  float                         m_Low, m_High;
};

/** \brief Pre-integrated classification (Engel et al. 2001) with 1D integral tables.
 *
 * With T(s) = integral of tau and K(s) = integral of colour * tau over stored values, a
 * segment from s_f to s_b of length d gets opacity 1 - exp(-d (T(s_b) - T(s_f)) / (s_b - s_f))
 * and colour (K(s_b) - K(s_f)) / (T(s_b) - T(s_f)): exact for piecewise-linear TFs in the
 * extinction, approximate in the colour (it leaves out self-attenuation inside the segment).
 * Where front and back are (nearly) equal it is the plain TF sample, exactly. The integrals
 * are running sums over up to 65536 stored values, so they are kept in double (a float's
 * 24 bits would lose the difference of two nearby sums); everything else is float.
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
  Prepared Prepare(float value) const
  {
    const Cell       c = Locate(value);
    const Extinction a = m_Extinction[c.index], b = m_Extinction[c.index + 1];
    return { value, a.integral + double(c.f * (a.tau + 0.5f * c.f * (b.tau - a.tau))) };
  }
  SegmentColor Segment(const Prepared & front, const Prepared & back, float length) const
  {
    const float span = back.value - front.value;
    if (std::abs(span) < 1e-2f)
    {
      return m_Point.Segment(front.value, 0.5f * (front.value + back.value), length);
    }
    const double extinction = back.extinction - front.extinction;
    if (std::abs(extinction) < 1e-12)
    {
      return {}; // no opacity anywhere between the two samples: the common case, kept cheap
    }
    return Opaque(front.value, back.value, extinction, length);
  }
  SegmentColor operator()(float front, float back, float length) const
  {
    return Segment(Prepare(front), Prepare(back), length);
  }

  /** \brief The same tables as float arrays, for the ray caster's packets of rays (one gather per lane).
   *
   * Per stored value, and one past the last (a copy) for tau and the colour. T is split into
   * a high and a low float (T = high + low) so that the difference of two nearby running
   * sums keeps its digits; K is float (its error divides out in K / T to 1e-6 for usual TFs).
   */
  struct FloatTables
  {
    std::vector<float>                extinctionHigh, extinctionLow, tau;
    std::array<std::vector<float>, 3> colourIntegral, colour;
  };
  const FloatTables & Tables() const { return m_Tables; }
  float               Low() const { return m_Low; }
  float               Last() const { return m_Last; }
  int                 LastCell() const { return m_LastCell; }

private:
  /** Per stored value (and one past the last, a copy): T up to it and tau there; read once per sample. */
  struct Extinction
  {
    double integral;
    float  tau;
  };
  /** Per stored value (and a copy past the last): K up to it and the colour there; read where T moves. */
  struct Colour
  {
    std::array<double, 3> integral, color;
  };
  struct Cell
  {
    std::size_t index;
    float       f; ///< within the unit after index, [0, 1]
  };
  Cell Locate(float value) const
  {
    const float u = std::min(std::max(value - m_Low, 0.0f), m_Last);
    const int   i = std::min(static_cast<int>(u), m_LastCell);
    return { std::size_t(i), u - float(i) };
  }
  /** The segment between two different values whose extinction integral differs. */
  SegmentColor Opaque(float front, float back, double extinction, float length) const;

  PointClassifier         m_Point;
  float                   m_Low;
  float                   m_Last;     ///< the last stored value's offset from the first
  int                     m_LastCell; ///< the last stored value that starts a unit interval
  std::vector<Extinction> m_Extinction;
  std::vector<Colour>     m_Colour;
  FloatTables             m_Tables;
};

} // namespace tfad

#endif
