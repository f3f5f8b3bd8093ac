#ifndef tfadMeasurementView_h
#define tfadMeasurementView_h

#include "tfadScene.h"
#include "tfadVolumeRenderer.h"

namespace tfad::bench
{
/** The camera and render settings a measurement renders with. */
struct MeasurementView
{
  Camera         camera;
  RenderSettings settings;
};

/** The experiment's view (azimuth 30, elevation 15, zoom 1.3), at 256² to keep a fit's many renders short. */
inline MeasurementView
ExperimentView(const ImageGeometry & geometry)
{
  CameraSpec spec;
  spec.azimuth = 30;
  spec.elevation = 15;
  spec.zoom = 1.3;
  MeasurementView view{ spec.Resolve(geometry), {} };
  view.settings.width = view.settings.height = 256;
  return view;
}
} // namespace tfad::bench

#endif
