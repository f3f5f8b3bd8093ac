#ifndef tfadShapes_h
#define tfadShapes_h

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <memory>

namespace tfad
{
/** Axis-aligned box in physical space, used to cull shapes before per-voxel work. */
struct Box
{
  glm::dvec3 lower;
  glm::dvec3 upper;

  Box Grown(double margin) const
  {
    return { lower - glm::dvec3{ margin, margin, margin }, upper + glm::dvec3{ margin, margin, margin } };
  }
  bool Intersects(const Box & other) const
  {
    for (int a = 0; a < 3; ++a)
    {
      if (upper[a] < other.lower[a] || other.upper[a] < lower[a])
      {
        return false;
      }
    }
    return true;
  }
};

/** \brief A solid in physical space, described by an (approximate) signed distance.
 *
 * Negative inside, positive outside, in millimetres; accurate near the surface, which is
 * all the partial-volume edge needs.
 */
class Shape
{
public:
  virtual ~Shape() = default;
  virtual Box    Bounds() const = 0;
  virtual double SignedDistance(const glm::dvec3 & p) const = 0;
};

/** An ellipsoid with semi-axes `radii`, turned by yaw about z and then pitch about its own x axis. */
std::unique_ptr<Shape> MakeEllipsoid(const glm::dvec3 & centre, const glm::dvec3 & radii, double yawDegrees = 0,
                                     double pitchDegrees = 0);

/** An elliptic cylinder along z between zLow and zHigh. */
std::unique_ptr<Shape> MakeEllipticCylinder(double cx, double cy, double rx, double ry, double zLow, double zHigh);

/** All points within `radius` of the segment a-b. */
std::unique_ptr<Shape> MakeCapsule(const glm::dvec3 & a, const glm::dvec3 & b, double radius);

} // namespace tfad

#endif
