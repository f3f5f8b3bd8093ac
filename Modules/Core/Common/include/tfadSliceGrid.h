#ifndef tfadSliceGrid_h
#define tfadSliceGrid_h

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cstddef>

namespace tfad
{
/** \brief The pixel grid of one slice in physical space.
 *
 * Pixel (i, j) has its centre at origin + i * columnSpacing * rowAxis + j * rowSpacing * columnAxis,
 * as DICOM's ImagePositionPatient, ImageOrientationPatient and PixelSpacing define it.
 */
struct SliceGrid
{
  glm::dvec3     origin{ 0, 0, 0 };
  glm::dvec3     rowAxis{ 1, 0, 0 };
  glm::dvec3     columnAxis{ 0, 1, 0 };
  double      columnSpacing = 1; ///< between neighbouring pixels of a row
  double      rowSpacing = 1;    ///< between neighbouring rows
  std::size_t columns = 0;
  std::size_t rows = 0;

  glm::dvec3 PixelCentre(double i, double j) const
  {
    return origin + (i * columnSpacing) * rowAxis + (j * rowSpacing) * columnAxis;
  }
};

} // namespace tfad

#endif
