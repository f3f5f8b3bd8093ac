#ifndef tfadImageGeometry_h
#define tfadImageGeometry_h

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <string>

namespace tfad
{
/** \brief Where a regular voxel grid lies in physical space, as ITK defines it.
 *
 * The physical point of index (i, j, k) is origin + D * diag(spacing) * (i, j, k),
 * with the columns of D (`axes`) the unit directions of the three index axes.
 */
struct ImageGeometry
{
  std::array<std::size_t, 3> size{ 0, 0, 0 };
  glm::dvec3                    spacing{ 1.0, 1.0, 1.0 };
  glm::dvec3                    origin{ 0.0, 0.0, 0.0 };
  std::array<glm::dvec3, 3>     axes{ glm::dvec3{ 1, 0, 0 }, glm::dvec3{ 0, 1, 0 }, glm::dvec3{ 0, 0, 1 } };

  std::size_t VoxelCount() const { return size[0] * size[1] * size[2]; }

  glm::dvec3 PhysicalPoint(double i, double j, double k) const
  {
    return origin + (i * spacing[0]) * axes[0] + (j * spacing[1]) * axes[1] + (k * spacing[2]) * axes[2];
  }

  /** Continuous index of a physical point; exact inverse of PhysicalPoint for orthonormal axes. */
  glm::dvec3 ContinuousIndex(const glm::dvec3 & point) const
  {
    const glm::dvec3 d = point - origin;
    return { glm::dot(d, axes[0]) / spacing[0], glm::dot(d, axes[1]) / spacing[1], glm::dot(d, axes[2]) / spacing[2] };
  }
};

/** The ranges a scanned volume can have, in mm: from a microscope's voxels to a whole body's
 *  scan, far inside what a double resolves along a ray of 0.01 mm steps (render loops stay
 *  bounded, the lattice exact). */
constexpr double kMinimumSpacing = 1e-4;
constexpr double kMaximumSpacing = 1e3;
constexpr double kMaximumExtent = 1e4;     ///< size times spacing along each axis
constexpr double kMaximumCoordinate = 1e6; ///< of the origin, and of a camera's points

/** What is wrong with a geometry where it enters (DICOM, image files, the sidecar header), or
 *  empty: every size positive, spacing positive and finite, origin finite, axes finite unit
 *  vectors orthogonal to each other (within 1e-3, what DICOM's decimal strings hold), and
 *  spacing, extent and origin within the ranges above. */
std::string GeometryProblem(const ImageGeometry & geometry);

} // namespace tfad

#endif
