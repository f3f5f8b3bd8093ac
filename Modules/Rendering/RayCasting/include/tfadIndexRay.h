#ifndef tfadIndexRay_h
#define tfadIndexRay_h

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

namespace tfad
{
/** \brief A ray in a volume's continuous index coordinates, p(t) = a + t b (t in mm along the physical ray). */
struct IndexRay
{
  glm::dvec3 a{}, b{}, inverseB{}; ///< inverseB: 1 / b per axis, 0 where the ray runs parallel to it

  glm::dvec3 At(double t) const { return a + t * b; }

  /** Where the ray leaves the box of `side` voxels with lower corner `box` x `side`; a face of
   *  the first or last box along an axis does not bound (the volume's own box does). */
  double Leave(const std::array<std::size_t, 3> & box, std::size_t side, const std::array<std::size_t, 3> & boxes) const
  {
    double leave = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis)
    {
      const auto c = std::size_t(axis);
      if (b[axis] > 1e-12 && box[c] + 1 < boxes[c])
      {
        leave = std::min(leave, (double((box[c] + 1) * side) - a[axis]) * inverseB[axis]);
      }
      else if (b[axis] < -1e-12 && box[c] > 0)
      {
        leave = std::min(leave, (double(box[c] * side) - a[axis]) * inverseB[axis]);
      }
    }
    return leave;
  }
};

/** The last point of the lattice of `step` at or before t >= 0 (truncation is the floor there). */
inline long long
LatticeBelow(double t, double step)
{
  return static_cast<long long>(t / step);
}

/** The next lattice point at or after `k` a ray samples. Fixed sampling: k itself. Adaptive, in
 *  a block of spacing `stride`: only every stride-th lattice point, but the first one past its
 *  face at `blockLeave` (where a finer block may begin) too; all at L16 this is the fixed
 *  lattice. */
inline long long
NextLatticePoint(long long k, long long stride, double blockLeave, double tExit, double step)
{
  if (stride <= 1)
  {
    return k;
  }
  long long next = ((k - 1) / stride + 1) * stride;
  if (blockLeave < tExit)
  {
    next = std::min(next, LatticeBelow(blockLeave, step) + 1);
  }
  return std::max(k, next); // a face rounded behind the sample bounds nothing
}

} // namespace tfad

#endif
