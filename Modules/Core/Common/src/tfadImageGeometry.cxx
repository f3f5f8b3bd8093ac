#include "tfadImageGeometry.h"

#include <cmath>
#include <sstream>

namespace tfad
{
namespace
{
constexpr double kAxisTolerance = 1e-3;

bool
Finite(const glm::dvec3 & v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string
Number(double v)
{
  std::ostringstream text;
  text << v;
  return text.str();
}

std::string
Text(const glm::dvec3 & v)
{
  std::ostringstream text;
  text << '[' << v.x << ", " << v.y << ", " << v.z << ']';
  return text.str();
}
} // namespace

std::string
GeometryProblem(const ImageGeometry & g)
{
  if (g.size[0] == 0 || g.size[1] == 0 || g.size[2] == 0)
  {
    return "a size of 0 voxels";
  }
  if (!Finite(g.spacing) || !(g.spacing.x > 0 && g.spacing.y > 0 && g.spacing.z > 0))
  {
    return "spacing " + Text(g.spacing) + " is not positive and finite";
  }
  if (!Finite(g.origin))
  {
    return "origin " + Text(g.origin) + " is not finite";
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(g.spacing[a] >= kMinimumSpacing && g.spacing[a] <= kMaximumSpacing))
    {
      return "spacing " + Text(g.spacing) + " is outside " + Number(kMinimumSpacing) + " to " + Number(kMaximumSpacing) + " mm";
    }
    if (!(double(g.size[std::size_t(a)]) * g.spacing[a] <= kMaximumExtent))
    {
      return "an extent of " + Number(double(g.size[std::size_t(a)]) * g.spacing[a]) + " mm along axis " + std::to_string(a) +
             "; at most " + Number(kMaximumExtent) + " mm";
    }
    if (!(std::abs(g.origin[a]) <= kMaximumCoordinate))
    {
      return "origin " + Text(g.origin) + " is more than " + Number(kMaximumCoordinate) + " mm from 0";
    }
  }
  for (const glm::dvec3 & axis : g.axes)
  {
    if (!Finite(axis) || std::abs(glm::length(axis) - 1) > kAxisTolerance)
    {
      return "direction " + Text(axis) + " is not a finite unit vector";
    }
  }
  for (std::size_t a = 0; a < 3; ++a)
  {
    for (std::size_t b = a + 1; b < 3; ++b)
    {
      if (std::abs(glm::dot(g.axes[a], g.axes[b])) > kAxisTolerance)
      {
        return "directions " + Text(g.axes[a]) + " and " + Text(g.axes[b]) + " are not orthogonal";
      }
    }
  }
  return {};
}

} // namespace tfad
