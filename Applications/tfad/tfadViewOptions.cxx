#include "tfadViewOptions.h"

#include "tfadCommands.h"

#include <CLI/CLI.hpp>

namespace tfad::cli
{
void
ViewOptions::Add(CLI::App & command)
{
  command.add_option("--azimuth", m_Azimuth, "Degrees about the head-foot axis (0: from the front)")->check(FiniteNumber());
  command.add_option("--elevation", m_Elevation, "Degrees towards the head")->check(FiniteNumber());
  command.add_option("--roll", m_Roll, "Degrees about the view direction")->check(FiniteNumber());
  command.add_option("--zoom", m_Zoom, "1 fits the volume")->check(PositiveNumber());
  command.add_option("--projection", m_Projection, "orthographic or perspective")
    ->check(CLI::IsMember({ "orthographic", "perspective" }));
  command.add_option("--view-angle", m_ViewAngle, "Perspective field of view, degrees")->check(CLI::Range(1.0, 170.0));
  command.add_option("--width", m_Width, "Image width")->check(CLI::Range(1, 16384));
  command.add_option("--height", m_Height, "Image height")->check(CLI::Range(1, 16384));
}

void
ViewOptions::Override(CameraSpec & camera, std::size_t & width, std::size_t & height, const CLI::App & command) const
{
  const auto given = [&](const char * option) { return command.get_option(option)->count() > 0; };
  if (given("--azimuth"))
    camera.azimuth = m_Azimuth;
  if (given("--elevation"))
    camera.elevation = m_Elevation;
  if (given("--roll"))
    camera.roll = m_Roll;
  if (given("--zoom"))
    camera.zoom = m_Zoom;
  if (given("--view-angle"))
    camera.viewAngle = m_ViewAngle;
  if (given("--projection"))
    camera.projection = m_Projection == "perspective" ? Camera::Projection::Perspective : Camera::Projection::Orthographic;
  if (given("--width"))
    width = m_Width;
  if (given("--height"))
    height = m_Height;
}

} // namespace tfad::cli
