#include "tfadViewFrame.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace tfad
{
namespace
{
/** A side of the frame: points p with dot(normal, p - eye) + offset >= 0 lie inside. */
struct FrameSide
{
  glm::dvec3 normal;
  double     offset;
};

std::array<FrameSide, 4>
SidesOf(const ViewFrame & frame)
{
  const Camera &   camera = frame.camera;
  // The camera frame of glm::lookAt, as PixelRays builds its rays.
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::cross(right, forward);
  const double     aspect = double(frame.width) / double(frame.height);
  if (camera.projection == Camera::Projection::Orthographic)
  {
    const double halfHeight = 0.5 * camera.fieldHeight, halfWidth = halfHeight * aspect;
    return { FrameSide{ -right, halfWidth }, FrameSide{ right, halfWidth }, FrameSide{ -up, halfHeight }, FrameSide{ up, halfHeight } };
  }
  const double tanHeight = std::tan(0.5 * glm::radians(camera.viewAngle)), tanWidth = tanHeight * aspect;
  return { FrameSide{ tanWidth * forward - right, 0 }, FrameSide{ tanWidth * forward + right, 0 },
           FrameSide{ tanHeight * forward - up, 0 }, FrameSide{ tanHeight * forward + up, 0 } };
}
} // namespace

std::vector<bool>
BlocksInFrame(const BlockGrid & grid, const ImageGeometry & geometry, const ViewFrame & frame)
{
  if (frame.width == 0 || frame.height == 0)
  {
    throw std::invalid_argument("a view frame needs an image of at least one pixel");
  }
  constexpr double reach = 2; // voxels a sample reads away from itself, per axis
  // A side's test is linear in the voxel index, value(i, j, k) = base + Σ slope[a] index[a], so
  // its largest value over a block's box lies at the corner each slope's sign picks: a block
  // lies beyond the side when that is negative.
  struct LinearSide
  {
    double base;
    double slope[3];
  };
  std::array<LinearSide, 4> sides;
  const std::array<FrameSide, 4> frameSides = SidesOf(frame);
  for (std::size_t s = 0; s < sides.size(); ++s)
  {
    sides[s].base = glm::dot(frameSides[s].normal, geometry.origin - frame.camera.eye) + frameSides[s].offset;
    for (int a = 0; a < 3; ++a)
    {
      sides[s].slope[a] = glm::dot(frameSides[s].normal, geometry.axes[a]) * geometry.spacing[a];
    }
  }
  std::vector<bool> inside(grid.BlockCount(), true);
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    const auto c = grid.BlockCoordinates(b);
    const auto valid = grid.ValidExtent(b);
    double     low[3], high[3];
    for (int a = 0; a < 3; ++a)
    {
      low[a] = double(c[a] * kBlockSide) - reach;
      high[a] = double(c[a] * kBlockSide + valid[a] - 1) + reach;
    }
    for (const LinearSide & side : sides)
    {
      double largest = side.base;
      for (int a = 0; a < 3; ++a)
      {
        largest += std::max(side.slope[a] * low[a], side.slope[a] * high[a]);
      }
      if (largest < 0)
      {
        inside[b] = false;
        break;
      }
    }
  }
  return inside;
}

} // namespace tfad
