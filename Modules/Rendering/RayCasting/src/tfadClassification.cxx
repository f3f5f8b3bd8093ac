#include "tfadClassification.h"

#include <algorithm>
#include <cmath>

namespace tfad
{
namespace
{
SegmentColor
FromEntry(const TransferFunctionTable::Entry & e, float length)
{
  const float a = 1.0f - std::exp(-e.tau * length);
  return { e.r * a, e.g * a, e.b * a, a };
}
} // namespace

TransferFunctionTable::Entry
PointClassifier::At(float value) const
{
  const float  clamped = std::clamp(value, float(m_Table.Low()), float(m_Table.High()));
  const int    i = std::min(static_cast<int>(std::floor(clamped)), m_Table.High() - (m_Table.High() > m_Table.Low()));
  const float  f = clamped - float(i);
  const auto & a = m_Table[i];
  const auto & b = m_Table[std::min(i + 1, m_Table.High())];
  return { a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), a.tau + f * (b.tau - a.tau) };
}

SegmentColor
PointClassifier::Segment(const Prepared &, const Prepared & back, float length) const
{
  return FromEntry(At(back), length);
}

PreIntegratedClassifier::PreIntegratedClassifier(const TransferFunctionTable & table)
  : m_Point(table)
  , m_Table(table)
  , m_Low(table.Low())
{
  const auto & entries = table.Entries();
  m_Integral.resize(entries.size());
  for (std::size_t n = 1; n < entries.size(); ++n)
  {
    const auto & a = entries[n - 1];
    const auto & b = entries[n];
    // Exact integrals over one unit of the linear interpolants tau(s) and c(s) tau(s).
    const auto product = [&](float ca, float cb) {
      return (2.0 * ca * a.tau + ca * b.tau + cb * a.tau + 2.0 * cb * b.tau) / 6.0;
    };
    m_Integral[n] = { m_Integral[n - 1][0] + 0.5 * (double(a.tau) + b.tau), m_Integral[n - 1][1] + product(a.r, b.r),
                      m_Integral[n - 1][2] + product(a.g, b.g), m_Integral[n - 1][3] + product(a.b, b.b) };
  }
}

template <std::size_t N>
std::array<double, N>
PreIntegratedClassifier::Integral(float value) const
{
  std::array<double, N> result;
  if (m_Integral.size() == 1)
  {
    std::copy(m_Integral[0].begin(), m_Integral[0].begin() + N, result.begin());
    return result;
  }
  const double u = std::clamp(double(value) - m_Low, 0.0, double(m_Integral.size() - 1));
  const auto   i = std::min(static_cast<std::size_t>(u), m_Integral.size() - 2);
  const double f = u - double(i);
  // Within one unit tau and the colour are linear: integrate the polynomials exactly.
  const auto & a = m_Table[m_Low + int(i)];
  const auto & b = m_Table[m_Low + int(i) + 1];
  const double ta = a.tau, dt = double(b.tau) - a.tau;
  const auto & base = m_Integral[i];
  result[0] = base[0] + ta * f + dt * f * f / 2;
  if constexpr (N == 4)
  {
    const auto colour = [&](double ca, double cb) {
      const double dc = cb - ca;
      return ca * ta * f + (ca * dt + ta * dc) * f * f / 2 + dc * dt * f * f * f / 3;
    };
    result[1] = base[1] + colour(a.r, b.r);
    result[2] = base[2] + colour(a.g, b.g);
    result[3] = base[3] + colour(a.b, b.b);
  }
  return result;
}

template std::array<double, 1> PreIntegratedClassifier::Integral<1>(float) const;
template std::array<double, 4> PreIntegratedClassifier::Integral<4>(float) const;

SegmentColor
PreIntegratedClassifier::Segment(const Prepared & front, const Prepared & back, float length) const
{
  const double span = double(back.value) - double(front.value);
  if (std::abs(span) < 1e-2)
  {
    return m_Point.Segment(front.value, 0.5f * (front.value + back.value), length);
  }
  const double extinction = back.extinction - front.extinction;
  if (std::abs(extinction) < 1e-12)
  {
    return {}; // no opacity anywhere between the two samples: the common case, kept cheap
  }
  const auto a = Integral<4>(front.value);
  const auto b = Integral<4>(back.value);
  const double tau = extinction / span;
  const float  alpha = static_cast<float>(1.0 - std::exp(-tau * length));
  return { static_cast<float>((b[1] - a[1]) / extinction) * alpha, static_cast<float>((b[2] - a[2]) / extinction) * alpha,
           static_cast<float>((b[3] - a[3]) / extinction) * alpha, alpha };
}

} // namespace tfad
