#ifndef tfadSceneValidation_h
#define tfadSceneValidation_h

#include "tfadScene.h"

namespace tfad
{
/** \brief One validation of view and render parameters for the scene file and the command line.
 *
 * Each throws SceneError "<field> <value>: <rule>" (OutOfRange; Camera for a camera without a view) naming the scene file's field (the
 * command line's flags carry the same names) for NaN, infinities and values outside the ranges
 * of docs/SceneFormat.md: those give blank or NaN images or renders that never end.
 */
void ValidateCamera(const CameraSpec & camera);
void ValidateRenderSettings(const RenderSettings & settings);
void ValidateLodSettings(const LodSettings & lod);
void ValidateBackground(const std::array<double, 3> & background);

} // namespace tfad

#endif
