#ifndef tfadPhantom_h
#define tfadPhantom_h

#include "tfadShapes.h"
#include "tfadSliceGrid.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tfad
{
/** \brief An analytic CT phantom in Hounsfield units, defined in physical space.
 *
 * A phantom is a stack of solids painted in order, each with its HU value; a voxel on an
 * edge gets the partial-volume mix of the solids it straddles (edge width = voxel size).
 * The body sits centred on the physical origin, patient axes LPS (x to the left, y to
 * the back, z to the head). Random features (bowel gas, vessel branching) depend only on
 * the seed, so a phantom is the same for a seed at any size.
 */
class Phantom
{
public:
  /** abdomen, chest, heart; throws std::invalid_argument naming the known phantoms otherwise. */
  static Phantom                  Create(const std::string & name, std::uint64_t seed);
  static std::vector<std::string> Names();

  const std::string & Name() const { return m_Name; }
  /** The paper's volume size for this data set (voxels). */
  std::array<std::size_t, 3> DefaultSize() const { return m_DefaultSize; }
  /** Extent covered by the volume in millimetres, whatever its size in voxels. */
  glm::dvec3 FieldOfView() const { return m_FieldOfView; }

  /** Partial-volume HU of every pixel of a slice, rows one after another; no noise. */
  void SampleSlice(const SliceGrid & grid, double edgeWidth, float * hu) const;

  /** Adds band-limited (in-plane correlated) noise of standard deviation sigma, fixed by seed and slice. */
  static void AddCorrelatedNoise(float * hu, std::size_t columns, std::size_t rows, double sigma, std::uint64_t seed,
                                 std::uint64_t sliceIndex);

  void Add(std::unique_ptr<Shape> shape, float hu);

private:
  struct Layer
  {
    std::unique_ptr<Shape> shape;
    Box                    bounds;
    float                  hu;
  };

  std::string                m_Name;
  std::array<std::size_t, 3> m_DefaultSize{ 0, 0, 0 };
  glm::dvec3                    m_FieldOfView{ 0, 0, 0 };
  float                      m_Background = -1000.0f;
  std::vector<Layer>         m_Layers;

  friend Phantom MakeAbdomenPhantom(std::uint64_t seed);
  friend Phantom MakeChestPhantom(std::uint64_t seed);
  friend Phantom MakeHeartPhantom(std::uint64_t seed);
};

} // namespace tfad

#endif
