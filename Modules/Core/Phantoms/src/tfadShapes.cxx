#include "tfadShapes.h"

#include <algorithm>
#include <cmath>

namespace tfad
{
namespace
{
constexpr double kDegree = 3.14159265358979323846 / 180.0;

/** Signed distance of an ellipse/ellipsoid, first order: (|q| - 1) / |grad |q||. */
template <int N>
double
EllipticDistance(const std::array<double, N> & local, const std::array<double, N> & radii)
{
  double q2 = 0, g2 = 0;
  for (int a = 0; a < N; ++a)
  {
    const double q = local[a] / radii[a];
    q2 += q * q;
    g2 += (q / radii[a]) * (q / radii[a]);
  }
  const double q = std::sqrt(q2);
  if (q < 1e-9)
  {
    return -*std::min_element(radii.begin(), radii.end());
  }
  return (q - 1.0) * q / std::sqrt(g2);
}

class Ellipsoid final : public Shape
{
public:
  Ellipsoid(const glm::dvec3 & centre, const glm::dvec3 & radii, double yaw, double pitch)
    : m_Centre(centre)
    , m_Radii{ radii[0], radii[1], radii[2] }
  {
    // Local axes: rotate by yaw about z, then pitch about the rotated x axis.
    const double cy = std::cos(yaw * kDegree), sy = std::sin(yaw * kDegree);
    const double cp = std::cos(pitch * kDegree), sp = std::sin(pitch * kDegree);
    m_Axes[0] = { cy, sy, 0 };
    m_Axes[1] = { -sy * cp, cy * cp, sp };
    m_Axes[2] = { sy * sp, -cy * sp, cp };
  }

  Box Bounds() const override
  {
    glm::dvec3 half{};
    for (int w = 0; w < 3; ++w)
    {
      for (int a = 0; a < 3; ++a)
      {
        half[w] += std::abs(m_Axes[a][w]) * m_Radii[a];
      }
    }
    return { m_Centre - half, m_Centre + half };
  }

  double SignedDistance(const glm::dvec3 & p) const override
  {
    const glm::dvec3 d = p - m_Centre;
    return EllipticDistance<3>({ glm::dot(d, m_Axes[0]), glm::dot(d, m_Axes[1]), glm::dot(d, m_Axes[2]) }, m_Radii);
  }

private:
  glm::dvec3                m_Centre;
  std::array<double, 3>     m_Radii; ///< lengths along m_Axes
  std::array<glm::dvec3, 3> m_Axes{};
};

class EllipticCylinder final : public Shape
{
public:
  EllipticCylinder(double cx, double cy, double rx, double ry, double zLow, double zHigh)
    : m_Centre{ cx, cy }
    , m_Radii{ rx, ry }
    , m_ZLow(zLow)
    , m_ZHigh(zHigh)
  {}

  Box Bounds() const override
  {
    return { { m_Centre[0] - m_Radii[0], m_Centre[1] - m_Radii[1], m_ZLow },
             { m_Centre[0] + m_Radii[0], m_Centre[1] + m_Radii[1], m_ZHigh } };
  }

  double SignedDistance(const glm::dvec3 & p) const override
  {
    const double inPlane = EllipticDistance<2>({ p[0] - m_Centre[0], p[1] - m_Centre[1] }, m_Radii);
    return std::max({ inPlane, m_ZLow - p[2], p[2] - m_ZHigh });
  }

private:
  std::array<double, 2> m_Centre;
  std::array<double, 2> m_Radii;
  double                m_ZLow;
  double                m_ZHigh;
};

class Capsule final : public Shape
{
public:
  Capsule(const glm::dvec3 & a, const glm::dvec3 & b, double radius)
    : m_A(a)
    , m_Axis(b - a)
    , m_LengthSquared(glm::dot(b - a, b - a))
    , m_Radius(radius)
  {}

  Box Bounds() const override
  {
    const glm::dvec3 b = m_A + m_Axis;
    Box           box;
    for (int w = 0; w < 3; ++w)
    {
      box.lower[w] = std::min(m_A[w], b[w]) - m_Radius;
      box.upper[w] = std::max(m_A[w], b[w]) + m_Radius;
    }
    return box;
  }

  double SignedDistance(const glm::dvec3 & p) const override
  {
    const glm::dvec3 d = p - m_A;
    const double  t = m_LengthSquared > 0 ? std::clamp(glm::dot(d, m_Axis) / m_LengthSquared, 0.0, 1.0) : 0.0;
    return glm::length(d - t * m_Axis) - m_Radius;
  }

private:
  glm::dvec3 m_A;
  glm::dvec3 m_Axis;
  double  m_LengthSquared;
  double  m_Radius;
};

} // namespace

std::unique_ptr<Shape>
MakeEllipsoid(const glm::dvec3 & centre, const glm::dvec3 & radii, double yawDegrees, double pitchDegrees)
{
  return std::make_unique<Ellipsoid>(centre, radii, yawDegrees, pitchDegrees);
}

std::unique_ptr<Shape>
MakeEllipticCylinder(double cx, double cy, double rx, double ry, double zLow, double zHigh)
{
  return std::make_unique<EllipticCylinder>(cx, cy, rx, ry, zLow, zHigh);
}

std::unique_ptr<Shape>
MakeCapsule(const glm::dvec3 & a, const glm::dvec3 & b, double radius)
{
  return std::make_unique<Capsule>(a, b, radius);
}

} // namespace tfad
