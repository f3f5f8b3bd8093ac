#include "tfadClassification.h"

namespace tfad
{
PreIntegratedClassifier::PreIntegratedClassifier(const TransferFunctionTable & table)
  : m_Point(table)
  , m_Low(float(table.Low()))
  , m_Last(float(table.Entries().size() - 1))
  , m_LastCell(table.Entries().size() > 1 ? int(table.Entries().size()) - 2 : 0)
  , m_Extinction(table.Entries().size() + 1)
  , m_Colour(table.Entries().size() + 1)
{
  const auto & entries = table.Entries();
  for (std::size_t n = 0; n <= entries.size(); ++n)
  {
    const auto & a = entries[std::min(n, entries.size() - 1)];
    m_Extinction[n].tau = a.tau;
    m_Colour[n].color = { a.r, a.g, a.b };
    if (n > 0 && n < entries.size())
    {
      // Exact integrals over one unit of the linear interpolants tau(s) and c(s) tau(s).
      const auto & p = entries[n - 1];
      const auto product = [&](float cp, float ca) {
        return (2.0 * cp * p.tau + cp * a.tau + ca * p.tau + 2.0 * ca * a.tau) / 6.0;
      };
      const auto & k = m_Colour[n - 1].integral;
      m_Extinction[n].integral = m_Extinction[n - 1].integral + 0.5 * (double(p.tau) + a.tau);
      m_Colour[n].integral = { k[0] + product(p.r, a.r), k[1] + product(p.g, a.g), k[2] + product(p.b, a.b) };
    }
    else if (n > 0)
    {
      m_Extinction[n].integral = m_Extinction[n - 1].integral;
      m_Colour[n].integral = m_Colour[n - 1].integral;
    }
  }
  for (std::size_t n = 0; n < m_Extinction.size(); ++n)
  {
    const double t = m_Extinction[n].integral;
    m_Tables.extinctionHigh.push_back(float(t));
    m_Tables.extinctionLow.push_back(float(t - double(float(t))));
    m_Tables.tau.push_back(m_Extinction[n].tau);
    for (std::size_t c = 0; c < 3; ++c)
    {
      m_Tables.colourIntegral[c].push_back(float(m_Colour[n].integral[c]));
      m_Tables.colour[c].push_back(float(m_Colour[n].color[c]));
    }
  }
}

SegmentColor
PreIntegratedClassifier::Opaque(float front, float back, double extinction, float length) const
{
  // K at both ends: within one unit tau and the colour are linear, integrate the polynomials exactly.
  const auto colourIntegral = [&](float value) {
    const Cell            c = Locate(value);
    const Colour &        a = m_Colour[c.index];
    const Colour &        b = m_Colour[c.index + 1];
    const double          ta = m_Extinction[c.index].tau, dt = double(m_Extinction[c.index + 1].tau) - ta;
    const double          f = c.f;
    std::array<double, 3> k{};
    for (std::size_t channel = 0; channel < 3; ++channel)
    {
      const double ca = a.color[channel], dc = b.color[channel] - ca;
      k[channel] = a.integral[channel] + ca * ta * f + (ca * dt + ta * dc) * f * f / 2 + dc * dt * f * f * f / 3;
    }
    return k;
  };
  const auto   kf = colourIntegral(front);
  const auto   kb = colourIntegral(back);
  const double tau = extinction / (double(back) - double(front));
  const float  alpha = 1.0f - std::exp(-static_cast<float>(tau) * length);
  return { static_cast<float>((kb[0] - kf[0]) / extinction) * alpha, static_cast<float>((kb[1] - kf[1]) / extinction) * alpha,
           static_cast<float>((kb[2] - kf[2]) / extinction) * alpha, alpha };
}

} // namespace tfad
