#include "tfadCamera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace tfad
{
namespace
{
/** v turned by `degrees` about the unit axis. */
glm::dvec3
Rotate(const glm::dvec3 & v, const glm::dvec3 & axis, double degrees)
{
  return glm::dvec3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), axis) * glm::dvec4(v, 0.0));
}
} // namespace

glm::dvec3
VolumeCentre(const ImageGeometry & volume)
{
  return volume.PhysicalPoint(0.5 * double(volume.size[0] - 1), 0.5 * double(volume.size[1] - 1),
                              0.5 * double(volume.size[2] - 1));
}

double
VolumeRadius(const ImageGeometry & volume)
{
  const glm::dvec3 extent(double(volume.size[0]) * volume.spacing[0], double(volume.size[1]) * volume.spacing[1],
                          double(volume.size[2]) * volume.spacing[2]);
  return 0.5 * glm::length(extent);
}

Camera
Camera::Orbit(const ImageGeometry & volume, double azimuth, double elevation, double roll, double zoom,
              Projection projection, double viewAngle)
{
  Camera           camera;
  const glm::dvec3 centre = VolumeCentre(volume);
  const double     radius = VolumeRadius(volume);
  glm::dvec3       back{ 0, -1, 0 }; // from the centre towards the eye: anterior
  glm::dvec3       up{ 0, 0, 1 };
  back = Rotate(back, up, azimuth);
  const glm::dvec3 right = glm::normalize(glm::cross(-back, up));
  back = Rotate(back, right, -elevation);
  up = Rotate(up, right, -elevation);
  up = Rotate(up, -back, roll);
  camera.projection = projection;
  camera.viewAngle = viewAngle;
  camera.target = centre;
  camera.up = up;
  camera.fieldHeight = 2 * radius / zoom;
  // Perspective: far enough that the bounding sphere fills the view at zoom 1.
  const double distance = projection == Projection::Perspective
                            ? radius / std::sin(0.5 * glm::radians(viewAngle)) / zoom
                            : 4 * radius;
  camera.eye = centre + distance * back;
  return camera;
}

PixelRays::PixelRays(const Camera & camera, std::size_t width, std::size_t height)
  : m_CameraToScene(glm::inverse(glm::lookAt(camera.eye, camera.target, camera.up)))
  , m_Projection(camera.projection)
  , m_Scale(camera.projection == Camera::Projection::Orthographic ? camera.fieldHeight
                                                                   : 2 * std::tan(0.5 * glm::radians(camera.viewAngle)))
  , m_Width(width)
  , m_Height(height)
{}

Ray
PixelRays::operator()(double i, double j) const
{
  // Image-plane coordinates in units of the image height, centred, y up.
  const double x = m_Scale * (i + 0.5 - 0.5 * double(m_Width)) / double(m_Height);
  const double y = m_Scale * (0.5 * double(m_Height) - (j + 0.5)) / double(m_Height);
  const glm::dvec3 eye(m_CameraToScene[3]);
  if (m_Projection == Camera::Projection::Orthographic)
  {
    return { glm::dvec3(m_CameraToScene * glm::dvec4(x, y, 0, 1)), -glm::dvec3(m_CameraToScene[2]) };
  }
  return { eye, glm::normalize(glm::dvec3(m_CameraToScene * glm::dvec4(x, y, -1, 0))) };
}

} // namespace tfad
