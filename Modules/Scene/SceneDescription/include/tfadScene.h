#ifndef tfadScene_h
#define tfadScene_h

#include "tfadCamera.h"
#include "tfadLodSelector.h"
#include "tfadRayCaster.h"
#include "tfadTransferFunction.h"

#include <array>
#include <optional>
#include <string>

namespace tfad
{
/** What is wrong with a scene or its file; every SceneError has one (a TF inside a scene is
 *  refused with its TransferFunctionError). */
enum class SceneErrorCode
{
  Io,          ///< the file cannot be read
  Syntax,      ///< not JSON
  Shape,       ///< a field of the wrong type, or a vector that is not [x, y, z]
  OutOfRange,  ///< a number outside docs/SceneFormat.md's range, NaN or infinite
  UnknownName, ///< a projection, compositing, LOD scheme or occlusion mode that does not exist
  Camera       ///< a camera without a view: eye on target, a zero up, up along the view, parts missing
};
using SceneError = CodedError<SceneErrorCode>;

/** How the camera is given: orbiting the volume centre, or explicitly. */
struct CameraSpec
{
  Camera::Projection     projection = Camera::Projection::Orthographic;
  double                 azimuth = 0;
  double                 elevation = 0;
  double                 roll = 0;
  double                 zoom = 1;
  double                 viewAngle = 30;
  std::optional<glm::dvec3> eye; ///< with target and up: an explicit camera
  std::optional<glm::dvec3> target;
  std::optional<glm::dvec3> up;
  std::optional<double>  fieldHeight; ///< orthographic image height in mm (explicit cameras)

  Camera Resolve(const ImageGeometry & volume) const;
};

/** A TF's own shading (a Slicer preset's lighting always, its shade flag unless shadingGiven)
 *  and compositing (MIP for a "*-MIP" preset, unless compositingGiven) on render settings. */
void ApplyTransferFunctionAppearance(const TransferFunction & tf, RenderSettings & settings, bool shadingGiven,
                                     bool compositingGiven);

/** \brief Everything a render needs besides the voxels (docs/SceneFormat.md).
 *
 * Parsed once into typed fields; the command line overrides them field by field and the
 * experiment builds the same settings. `lod` says how a `.tfad` volume is decoded.
 */
struct Scene
{
  std::string                     volume;            ///< DICOM folder, image file or .tfad; may be empty
  std::string                     transferFunctionPath;
  std::optional<TransferFunction> transferFunction;  ///< inline, or loaded from the path
  CameraSpec                      camera;
  RenderSettings                  settings;
  std::array<double, 3>           background{ 0, 0, 0 };
  LodSettings                     lod;
  /** Whether the scene (or a flag over it) said shading and compositing; where it did not, the
   *  TF's own apply (ApplyTransferFunctionAppearance). */
  bool                            shadingGiven = false, compositingGiven = false;

  /** What the TF asks of the render where the scene is silent, as 3D Slicer shows a preset
   *  (the free function of that name, with the scene's flags). */
  void ApplyTransferFunctionAppearance();

  /** Throws SceneError naming the field for any value outside docs/SceneFormat.md's ranges
   *  (tfadSceneValidation.h); Load and FromJson call it, the command line after its flags. */
  void Validate() const;

  /** Parses a scene file; relative paths in it are taken from the file's folder. Throws
   *  SceneError, or TransferFunctionError for a TF given inline, each message naming the file. */
  static Scene Load(const std::string & path);
  static Scene FromJson(const std::string & text, const std::string & folder = ".");
};

} // namespace tfad

#endif
