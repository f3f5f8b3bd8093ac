#include "tfadViewFrame.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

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
  constexpr double          reach = 2; // voxels a sample reads away from itself, per axis
  const std::array<FrameSide, 4> sides = SidesOf(frame);
  std::vector<bool>         inside(grid.BlockCount(), true);
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    const auto                c = grid.BlockCoordinates(b);
    const auto                valid = grid.ValidExtent(b);
    std::array<glm::dvec3, 8> corners;
    for (std::size_t n = 0; n < 8; ++n)
    {
      glm::dvec3 index;
      for (int axis = 0; axis < 3; ++axis)
      {
        const double first = double(c[axis] * kBlockSide);
        index[axis] = (n >> axis) & 1 ? first + double(valid[axis] - 1) + reach : first - reach;
      }
      corners[n] = geometry.PhysicalPoint(index[0], index[1], index[2]) - frame.camera.eye;
    }
    for (const FrameSide & side : sides)
    {
      bool beyond = true;
      for (const glm::dvec3 & corner : corners)
      {
        beyond = beyond && glm::dot(side.normal, corner) + side.offset < 0;
      }
      if (beyond)
      {
        inside[b] = false;
        break;
      }
    }
  }
  return inside;
}

} // namespace tfad
