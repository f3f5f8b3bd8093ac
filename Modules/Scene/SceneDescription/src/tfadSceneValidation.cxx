#include "tfadSceneValidation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
// The ranges of docs/SceneFormat.md. The step's lower end keeps a ray across a 500 mm
// volume below 50,000 samples.
constexpr double kMinimumZoom = 1e-3, kMaximumZoom = 1e3;
constexpr double kMinimumViewAngle = 1, kMaximumViewAngle = 170;
constexpr double kMinimumStep = 0.01, kMaximumStep = 100;
constexpr double kMaximumAngle = 1e6; // degrees; beyond, a double no longer resolves a degree's fraction
constexpr double kMaximumRatio = 1e6;
constexpr std::size_t kMaximumImageSide = 16384;

std::string
Text(double value)
{
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

void
RequireWithin(const char * field, double value, double low, double high)
{
  if (!(value >= low && value <= high))
  {
    throw SceneError(SceneErrorCode::OutOfRange, std::string(field) + " " + Text(value) + ": must be a number from " + Text(low) +
                             " to " + Text(high));
  }
}

void
RequireFinite(const char * field, const glm::dvec3 & v)
{
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
  {
    throw SceneError(SceneErrorCode::OutOfRange, std::string(field) + " [" + Text(v.x) + ", " + Text(v.y) + ", " + Text(v.z) +
                             "]: must be three finite numbers");
  }
}

/** A point in mm: finite and, as a volume's origin, within kMaximumCoordinate of 0. */
void
RequirePoint(const char * field, const glm::dvec3 & v)
{
  RequireFinite(field, v);
  if (std::max({ std::abs(v.x), std::abs(v.y), std::abs(v.z) }) > kMaximumCoordinate)
  {
    throw SceneError(SceneErrorCode::OutOfRange, std::string(field) + " [" + Text(v.x) + ", " + Text(v.y) + ", " + Text(v.z) +
                                                   "]: must lie within " + Text(kMaximumCoordinate) + " mm of 0");
  }
}
} // namespace

void
ValidateCamera(const CameraSpec & camera)
{
  RequireWithin("camera.azimuth", camera.azimuth, -kMaximumAngle, kMaximumAngle);
  RequireWithin("camera.elevation", camera.elevation, -kMaximumAngle, kMaximumAngle);
  RequireWithin("camera.roll", camera.roll, -kMaximumAngle, kMaximumAngle);
  RequireWithin("camera.zoom", camera.zoom, kMinimumZoom, kMaximumZoom);
  RequireWithin("camera.viewAngle", camera.viewAngle, kMinimumViewAngle, kMaximumViewAngle);
  for (const auto & [field, point] : { std::pair{ "camera.eye", &camera.eye }, std::pair{ "camera.target", &camera.target } })
  {
    if (*point)
    {
      RequirePoint(field, **point);
    }
  }
  if (camera.up)
  {
    RequireFinite("camera.up", *camera.up);
  }
  if (camera.eye && camera.target && glm::length(*camera.target - *camera.eye) < 1e-9)
  {
    throw SceneError(SceneErrorCode::Camera, "camera.eye and camera.target: the same point, no view direction");
  }
  if (camera.up && glm::length(*camera.up) < 1e-9)
  {
    throw SceneError(SceneErrorCode::Camera, "camera.up: a zero vector");
  }
  if (camera.fieldHeight && !(*camera.fieldHeight > 0 && *camera.fieldHeight <= kMaximumCoordinate))
  {
    throw SceneError(SceneErrorCode::OutOfRange, "camera.fieldHeight " + Text(*camera.fieldHeight) +
                                                   ": must be a positive number of mm, at most " + Text(kMaximumCoordinate));
  }
}

void
ValidateRenderSettings(const RenderSettings & settings)
{
  if (settings.width == 0 || settings.height == 0 || settings.width > kMaximumImageSide ||
      settings.height > kMaximumImageSide)
  {
    throw SceneError(SceneErrorCode::OutOfRange, "image " + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                             ": width and height must be 1 to " + std::to_string(kMaximumImageSide));
  }
  RequireWithin("step", settings.step, kMinimumStep, kMaximumStep);
  RequireWithin("effects.earlyTermination", settings.earlyTermination, 0.5, 1.0);
}

void
ValidateLodSettings(const LodSettings & lod)
{
  RequireWithin("lod.ratio", lod.ratio, 1, kMaximumRatio);
  RequireWithin("lod.cAlpha", lod.occlusionParameters.cAlpha, 1e-6, 1e6);
  RequireWithin("lod.cN", lod.occlusionParameters.cN, 1e-6, 1e6);
  RequireWithin("lod.lightExponent", lod.occlusionParameters.lightExponent, 1e-6, 1e6);
}

void
ValidateBackground(const std::array<double, 3> & background)
{
  for (const double channel : background)
  {
    RequireWithin("background", channel, 0, 1);
  }
}

void
Scene::Validate() const
{
  ValidateCamera(camera);
  ValidateRenderSettings(settings);
  ValidateLodSettings(lod);
  ValidateBackground(background);
}

} // namespace tfad
