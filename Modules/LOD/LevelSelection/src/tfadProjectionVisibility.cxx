#include "tfadProjectionVisibility.h"

#include "tfadParallel.h"
#include "tfadRayGeometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace tfad
{
std::vector<float>
ProjectionWeights(const BlockGrid & grid, const ImageGeometry & geometry, const std::vector<BlockMetadata> & metadata,
                  const glm::dvec3 & viewDirection, Compositing compositing)
{
  const std::size_t blocks = grid.BlockCount();
  glm::dvec3        direction{};
  for (int a = 0; a < 3; ++a)
  {
    // Block-index space, where a block is a unit cube.
    direction[a] = glm::dot(viewDirection, geometry.axes[a]) / (double(kBlockSide) * geometry.spacing[a]);
  }
  direction = glm::normalize(direction);
  const auto &       counts = grid.BlockCounts();
  const bool         maximum = compositing == Compositing::Maximum;
  constexpr double   rayStep = 0.5; // block units: every block the central ray crosses is seen
  // Rays through the block's centre and near the corners of its shadow across the view.
  const std::pair<glm::dvec3, glm::dvec3> axes = PerpendicularAxes(direction);
  const glm::dvec3                        u = axes.first, v = axes.second;
  constexpr double   reach = 0.45;
  const glm::dvec3   offsets[] = { {}, reach * (u + v), reach * (u - v), reach * (v - u), -reach * (u + v) };
  std::vector<float> weights(blocks, 1.0f);
  ParallelFor(0, blocks, [&](std::size_t b) {
    const auto       at = grid.BlockCoordinates(b);
    const glm::dvec3 centre{ double(at[0]) + 0.5, double(at[1]) + 0.5, double(at[2]) + 0.5 };
    const auto       hidden = [&](const glm::dvec3 & start) {
      for (const double sense : { 1.0, -1.0 })
      {
        for (double t = rayStep;; t += rayStep)
        {
          const glm::dvec3 p = start + sense * t * direction;
          if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] >= double(counts[0]) || p[1] >= double(counts[1]) ||
              p[2] >= double(counts[2]))
          {
            break;
          }
          const std::size_t other = (std::size_t(p[2]) * counts[1] + std::size_t(p[1])) * counts[0] + std::size_t(p[0]);
          if (other != b && (maximum ? metadata[other].minimum > metadata[b].maximum
                                     : metadata[other].maximum < metadata[b].minimum))
          {
            return true;
          }
        }
      }
      return false;
    };
    weights[b] = std::all_of(std::begin(offsets), std::end(offsets), [&](const glm::dvec3 & o) { return hidden(centre + o); })
                   ? 0.0f
                   : 1.0f;
  });
  return weights;
}

} // namespace tfad
