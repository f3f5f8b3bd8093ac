#include "tfadCamera.h"

#include <cmath>

namespace tfad
{
namespace
{
constexpr double kDegree = 3.14159265358979323846 / 180.0;

/** Rotates v about the unit axis by angle (radians), Rodrigues' formula. */
Vector3
Rotate(const Vector3 & v, const Vector3 & axis, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * Cross(axis, v) + ((1 - c) * Dot(axis, v)) * axis;
}
} // namespace

Vector3
VolumeCentre(const ImageGeometry & volume)
{
  return volume.PhysicalPoint(0.5 * double(volume.size[0] - 1), 0.5 * double(volume.size[1] - 1),
                              0.5 * double(volume.size[2] - 1));
}

double
VolumeRadius(const ImageGeometry & volume)
{
  double squared = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double half = 0.5 * double(volume.size[a]) * volume.spacing[a];
    squared += half * half;
  }
  return std::sqrt(squared);
}

Camera
Camera::Orbit(const ImageGeometry & volume, double azimuth, double elevation, double roll, double zoom,
              Projection projection, double viewAngle)
{
  Camera       camera;
  const Vector3 centre = VolumeCentre(volume);
  const double radius = VolumeRadius(volume);
  Vector3      back{ 0, -1, 0 }; // from the centre towards the eye: anterior
  Vector3      up{ 0, 0, 1 };
  back = Rotate(back, up, azimuth * kDegree);
  const Vector3 right = Normalized(Cross(Vector3{ 0, 0, 0 } - back, up));
  back = Rotate(back, right, -elevation * kDegree);
  up = Rotate(up, right, -elevation * kDegree);
  up = Rotate(up, Vector3{ 0, 0, 0 } - back, roll * kDegree);
  camera.projection = projection;
  camera.viewAngle = viewAngle;
  camera.target = centre;
  camera.up = up;
  camera.fieldHeight = 2 * radius / zoom;
  // Perspective: far enough that the bounding sphere fills the view at zoom 1.
  const double distance = projection == Projection::Perspective
                            ? radius / std::sin(0.5 * viewAngle * kDegree) / zoom
                            : 4 * radius;
  camera.eye = centre + distance * back;
  return camera;
}

Ray
Camera::PixelRay(double i, double j, std::size_t width, std::size_t height) const
{
  const Vector3 forward = Normalized(target - eye);
  const Vector3 right = Normalized(Cross(forward, up));
  const Vector3 trueUp = Cross(right, forward);
  // Image-plane coordinates in units of the image height, centred.
  const double x = (i + 0.5 - 0.5 * double(width)) / double(height);
  const double y = (0.5 * double(height) - (j + 0.5)) / double(height);
  if (projection == Projection::Orthographic)
  {
    return { eye + (x * fieldHeight) * right + (y * fieldHeight) * trueUp, forward };
  }
  const double scale = 2 * std::tan(0.5 * viewAngle * kDegree);
  return { eye, Normalized(forward + (x * scale) * right + (y * scale) * trueUp) };
}

} // namespace tfad
