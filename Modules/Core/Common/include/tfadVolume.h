#ifndef tfadVolume_h
#define tfadVolume_h

#include "tfadImageGeometry.h"

#include <vector>

namespace tfad
{
/** \brief A scalar volume in plain C++: geometry plus voxels, x fastest, then y, then z. */
template <typename TValue>
struct Volume
{
  ImageGeometry       geometry;
  std::vector<TValue> voxels;

  TValue & At(std::size_t i, std::size_t j, std::size_t k)
  {
    return voxels[(k * geometry.size[1] + j) * geometry.size[0] + i];
  }
  const TValue & At(std::size_t i, std::size_t j, std::size_t k) const
  {
    return voxels[(k * geometry.size[1] + j) * geometry.size[0] + i];
  }
};

} // namespace tfad

#endif
