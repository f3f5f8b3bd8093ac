#ifndef tfadRayGeometry_h
#define tfadRayGeometry_h

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tfad
{
/** An interval [enter, exit] of a line's parameter; empty when enter > exit. */
struct LineSpan
{
  double enter = -std::numeric_limits<double>::infinity();
  double exit = std::numeric_limits<double>::infinity();
  bool   Empty() const { return !(enter <= exit); }
};

/** \brief The part of `span` where origin + t direction lies in the closed box [low, high].
 *
 * One slab per axis. A direction component below 1e-12 in magnitude runs parallel to its slab:
 * the line is inside on that axis for every t, or for none (then the span is empty).
 */
inline LineSpan
ClipLineToBox(const glm::dvec3 & origin, const glm::dvec3 & direction, const glm::dvec3 & low, const glm::dvec3 & high,
              LineSpan span = {})
{
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(direction[a]) < 1e-12)
    {
      if (origin[a] < low[a] || origin[a] > high[a])
      {
        return { std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
      }
      continue;
    }
    const double t0 = (low[a] - origin[a]) / direction[a], t1 = (high[a] - origin[a]) / direction[a];
    span.enter = std::max(span.enter, std::min(t0, t1));
    span.exit = std::min(span.exit, std::max(t0, t1));
  }
  return span;
}

/** Two unit vectors perpendicular to the unit `direction` and to each other, {u, v} with v =
 *  direction x u: the frame of a plane of parallel rays. */
inline std::pair<glm::dvec3, glm::dvec3>
PerpendicularAxes(const glm::dvec3 & direction)
{
  // A helper axis far from the direction keeps the cross product well away from zero.
  const glm::dvec3 helper = std::abs(direction[0]) < 0.9 ? glm::dvec3{ 1, 0, 0 } : glm::dvec3{ 0, 1, 0 };
  const glm::dvec3 u = glm::normalize(glm::cross(direction, helper));
  return { u, glm::cross(direction, u) };
}
} // namespace tfad

#endif
