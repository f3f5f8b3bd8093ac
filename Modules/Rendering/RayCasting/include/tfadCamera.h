#ifndef tfadCamera_h
#define tfadCamera_h

#include "tfadImageGeometry.h"

#include <glm/mat4x4.hpp>

namespace tfad
{
/** A ray in physical space: origin + t * direction, direction of unit length, t in mm. */
struct Ray
{
  glm::dvec3 origin;
  glm::dvec3 direction;
};

/** \brief Where the viewer is and how the image plane maps to rays.
 *
 * Orthographic cameras show `fieldHeight` millimetres of the scene vertically; perspective ones
 * have a vertical `viewAngle` (degrees). Pixels are square; pixel (0, 0) is the top left.
 */
struct Camera
{
  enum class Projection
  {
    Orthographic,
    Perspective
  };
  Projection projection = Projection::Orthographic;
  glm::dvec3    eye{ 0, -1000, 0 };
  glm::dvec3    target{ 0, 0, 0 };
  glm::dvec3    up{ 0, 0, 1 };
  double     fieldHeight = 400; ///< orthographic: image height in mm
  double     viewAngle = 30; ///< perspective: vertical field of view in degrees

  /** \brief A camera circling the volume centre.
   *
   * Azimuth 0, elevation 0 looks at the patient's front (from anterior, -y in LPS) with the
   * head (+z) up, as a radiologist's AP view. Azimuth turns about the head-foot axis
   * (90: from the patient's left), elevation lifts the eye towards the head, roll turns the
   * image. Zoom 1 fits the whole volume in the image height.
   */
  static Camera Orbit(const ImageGeometry & volume, double azimuth, double elevation, double roll, double zoom,
                      Projection projection = Projection::Orthographic, double viewAngle = 30);

  /** The unit direction from the eye to the target. */
  glm::dvec3 ViewDirection() const { return glm::normalize(target - eye); }
};

/** \brief The rays through the pixels of one image of a camera.
 *
 * The camera's frame is computed once: glm::lookAt's view matrix and its inverse, which maps
 * camera space (x right, y up, looking down -z) to the scene.
 */
class PixelRays
{
public:
  PixelRays(const Camera & camera, std::size_t width, std::size_t height);

  /** The ray through the centre of pixel (i, j). */
  Ray operator()(double i, double j) const;

private:
  glm::dmat4         m_CameraToScene;
  Camera::Projection m_Projection;
  double             m_Scale; ///< image-plane units per image height: mm (orthographic) or 2 tan(angle/2)
  std::size_t        m_Width, m_Height;
};

/** The physical centre and the bounding-sphere radius of a volume. */
glm::dvec3 VolumeCentre(const ImageGeometry & volume);
double  VolumeRadius(const ImageGeometry & volume);

} // namespace tfad

#endif
