#ifndef tfadAppearance_h
#define tfadAppearance_h

#include <string>
#include <vector>

namespace tfad
{
/** \brief Phong coefficients of gradient shading under a headlight, as VTK's vtkVolumeProperty
 *  takes them: colour x (ambient + diffuse cos) + specular cos^specularPower (white light).
 *
 * The defaults are TFAD's shading before presets carried their own.
 */
struct Lighting
{
  double ambient = 0.3;
  double diffuse = 0.7;
  double specular = 0.2;
  double specularPower = 40;

  bool operator==(const Lighting & o) const
  {
    return ambient == o.ambient && diffuse == o.diffuse && specular == o.specular && specularPower == o.specularPower;
  }
  bool operator!=(const Lighting & o) const { return !(*this == o); }
};

/** A transfer function's own shading: a 3D Slicer preset's shade flag and coefficients. */
struct PresetShading
{
  bool     shade = false;
  Lighting lighting;

  bool operator==(const PresetShading & o) const { return shade == o.shade && lighting == o.lighting; }
};

/** How a ray's samples make its pixel. */
enum class Compositing
{
  Emission, ///< front-to-back emission and absorption (VTK's composite blending)
  Maximum,  ///< the TF's colour and opacity at the largest value on the ray (MIP)
  Minimum   ///< at the smallest value on the ray (MinIP)
};
std::string              CompositingName(Compositing compositing); ///< composite, mip, minip
std::vector<std::string> CompositingNames();
/** Throws TransferFunctionError (UnknownName) naming the choices. */
Compositing ParseCompositing(const std::string & name);

} // namespace tfad

#endif
