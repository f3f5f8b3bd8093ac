#include "tfadTransferFunctionContent.h"

#include "tfadDisplayColor.h"

#include <algorithm>
#include <cmath>

namespace tfad
{
TransferFunctionContent::TransferFunctionContent(const TransferFunction & tf, const StoredValueEncoding & encoding,
                                                 int lowStored, int highStored)
  : m_Low(lowStored)
  , m_High(std::max(lowStored, highStored))
{
  const std::size_t count = std::size_t(m_High - m_Low + 1);
  m_Samples.resize(count);
  m_Luv.resize(count);
  m_OpaqueBefore.assign(count + 1, 0);
  m_ChangesBefore.assign(count + 1, 0);
  for (std::size_t n = 0; n < count; ++n)
  {
    const ColorOpacity c = tf.Evaluate(encoding.rescaleSlope * double(m_Low + int(n)) + encoding.rescaleIntercept);
    m_Samples[n] = c;
    m_MaxAlpha = std::max(m_MaxAlpha, double(c.alpha));
    // The colour as the image shows it: display colours are decoded once a ray is done.
    const auto linear = [&](float v) { return tf.DisplayColors() ? SrgbDecode(v) : double(v); };
    m_Luv[n] = LinearRgbToLuv(double(c.alpha) * linear(c.r), double(c.alpha) * linear(c.g), double(c.alpha) * linear(c.b));
    m_LuvPlanes[0].push_back(m_Luv[n].L);
    m_LuvPlanes[1].push_back(m_Luv[n].u);
    m_LuvPlanes[2].push_back(m_Luv[n].v);
    m_OpaqueBefore[n + 1] = m_OpaqueBefore[n] + (c.alpha > 0 ? 1 : 0);
    m_ChangesBefore[n + 1] = m_ChangesBefore[n] + ((n > 0 && !(c == m_Samples[n - 1])) ? 1 : 0);
  }
  for (auto & plane : m_LuvPlanes)
  {
    plane.push_back(plane.back()); // AddWeightedDeltaENear reads the entry after High() with a weight of 0
  }
  m_OpaqueAtOrAbove.resize(count);
  m_OpaqueAtOrBelow.resize(count);
  for (std::size_t n = 0, k = count - 1; n < count; ++n, --k)
  {
    m_OpaqueAtOrBelow[n] = m_Samples[n].alpha > 0 ? m_Low + int(n) : n > 0 ? m_OpaqueAtOrBelow[n - 1] : m_Low - 1;
    m_OpaqueAtOrAbove[k] = m_Samples[k].alpha > 0 ? m_Low + int(k) : k + 1 < count ? m_OpaqueAtOrAbove[k + 1] : m_High + 1;
  }
}

int
TransferFunctionContent::StandIn(int minimum, int maximum) const
{
  const int above = m_OpaqueAtOrAbove[Index(maximum)], below = m_OpaqueAtOrBelow[Index(minimum)];
  const bool hasAbove = above <= m_High, hasBelow = below >= m_Low;
  if (hasAbove && (!hasBelow || above - maximum <= minimum - below))
  {
    return maximum;
  }
  return minimum;
}


std::pair<int, double>
TransferFunctionContent::Between(double stored) const
{
  const double clamped = std::clamp(stored, double(m_Low), double(m_High));
  const auto   i = static_cast<int>(std::floor(clamped));
  return { i, i >= m_High ? 0.0 : clamped - double(i) };
}

Luv
TransferFunctionContent::ContentNear(double stored) const
{
  const auto [i, f] = Between(stored);
  const Luv & a = ContentAt(i);
  if (f == 0)
  {
    return a;
  }
  const Luv & b = ContentAt(i + 1);
  return { a.L + f * (b.L - a.L), a.u + f * (b.u - a.u), a.v + f * (b.v - a.v) };
}

Luv
TransferFunctionContent::ContentAtValue(double stored) const
{
  const auto [i, f] = Between(stored);
  if (f == 0)
  {
    return ContentAt(i);
  }
  // Interpolate the TF sample, then convert: the content of the value itself.
  const ColorOpacity & p = m_Samples[Index(i)];
  const ColorOpacity & q = m_Samples[Index(i + 1)];
  const double         alpha = p.alpha + f * (q.alpha - p.alpha);
  return LinearRgbToLuv(alpha * (p.r + f * (q.r - p.r)), alpha * (p.g + f * (q.g - p.g)), alpha * (p.b + f * (q.b - p.b)));
}

namespace
{
// No FMA in any clone (-ffp-contract=off for this file): a fused multiply-add would round
// otherwise than the scalar DeltaE.
// L*, u* and v* each in an array of their own, gathered into vector registers.
__attribute__((target_clones("avx512f", "avx2", "default"))) void
DeltaEOfPairs(const double * __restrict L, const double * __restrict u, const double * __restrict v, int low, int high,
              const std::int16_t * __restrict a, const ContentRow & __restrict b, std::size_t count,
              double * __restrict out)
{
  for (std::size_t i = 0; i < count; ++i)
  {
    const int    p = std::clamp<int>(a[i], low, high) - low;
    const double dL = L[p] - b.L[i], du = u[p] - b.u[i], dv = v[p] - b.v[i];
    out[i] = std::sqrt(dL * dL + du * du + dv * dv); // as tfad::DeltaE, in the same order
  }
}

/** ContentNear's interpolation of the planes, in its order of operations. The entry after
 *  High() repeats it, so a value at High() reads it with a weight of exactly 0, as ContentNear
 *  reads none. Clamped by selects: std::clamp's references and fmin's NaN rules keep the loops
 *  from vectorising. */
struct NearPlanes
{
  const double * __restrict L;
  const double * __restrict u;
  const double * __restrict v;
  double lowest, highest;

  Luv operator()(double value) const
  {
    value = value < lowest ? lowest : value;
    value = value > highest ? highest : value;
    const double whole = std::floor(value), f = value - whole;
    const int    p = int(whole - lowest);
    return { L[p] + f * (L[p + 1] - L[p]), u[p] + f * (u[p + 1] - u[p]), v[p] + f * (v[p + 1] - v[p]) };
  }
};

__attribute__((target_clones("avx512f", "avx2", "default"))) void
AddWeightedDeltaEOfNear(const NearPlanes near, const double * __restrict exact, std::size_t count, std::size_t width,
                        const double * __restrict read, const double * __restrict weight, double * __restrict sums)
{
  for (std::size_t i = 0; i < count; ++i)
  {
    const Luv      e = near(exact[i]);
    const double * r = read + i * width, * w = weight + i * width;
    for (std::size_t j = 0; j < width; ++j)
    {
      const Luv    c = near(r[j]);
      const double dL = e.L - c.L, du = e.u - c.u, dv = e.v - c.v;
      sums[j] += w[j] * std::sqrt(dL * dL + du * du + dv * dv); // as tfad::DeltaE, in the same order
    }
  }
}
} // namespace

void
TransferFunctionContent::AddWeightedDeltaENear(const double * exact, std::size_t count, std::size_t width,
                                               const double * read, const double * weight, double * sums) const
{
  const NearPlanes near{ m_LuvPlanes[0].data(), m_LuvPlanes[1].data(), m_LuvPlanes[2].data(), double(m_Low), double(m_High) };
  AddWeightedDeltaEOfNear(near, exact, count, width, read, weight, sums);
}

void
TransferFunctionContent::ContentRowAt(const std::int16_t * values, std::size_t count, ContentRow & row) const
{
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::size_t p = Index(values[i]);
    row.L[i] = m_LuvPlanes[0][p];
    row.u[i] = m_LuvPlanes[1][p];
    row.v[i] = m_LuvPlanes[2][p];
  }
}

void
TransferFunctionContent::DeltaEAt(const std::int16_t * a, const ContentRow & b, std::size_t count, double * out) const
{
  DeltaEOfPairs(m_LuvPlanes[0].data(), m_LuvPlanes[1].data(), m_LuvPlanes[2].data(), m_Low, m_High, a, b, count, out);
}

double
TransferFunctionContent::DeltaE(double a, double b) const
{
  return tfad::DeltaE(ContentAtValue(a), ContentAtValue(b));
}

} // namespace tfad
