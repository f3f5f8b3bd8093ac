#ifndef tfadViewOptions_h
#define tfadViewOptions_h

#include "tfadScene.h"

#include <CLI/App.hpp>

#include <cstddef>
#include <string>

namespace tfad::cli
{
/** \brief The camera and image-size flags shared by `tfad render` and `tfad select`, so a
 *  selection printed for a view is the one the render of that view reads. */
class ViewOptions
{
public:
  void Add(CLI::App & command);
  /** The flags given on the command line, over `camera`, `width` and `height` (a scene's, or the defaults). */
  void Override(CameraSpec & camera, std::size_t & width, std::size_t & height, const CLI::App & command) const;

private:
  double      m_Azimuth = 0, m_Elevation = 0, m_Roll = 0, m_Zoom = 1, m_ViewAngle = 30;
  std::string m_Projection = "orthographic";
  std::size_t m_Width = 512, m_Height = 512;
};

} // namespace tfad::cli

#endif
