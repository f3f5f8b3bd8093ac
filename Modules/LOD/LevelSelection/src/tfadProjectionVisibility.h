#ifndef tfadProjectionVisibility_h
#define tfadProjectionVisibility_h

#include "tfadAppearance.h"
#include "tfadBlockGrid.h"
#include "tfadBlockMetadata.h"
#include "tfadImageGeometry.h"

#include <glm/vec3.hpp>

#include <vector>

namespace tfad
{
/** \brief Per block, 1 where its values can be what a projection's rays show, 0 where they cannot.
 *
 * The counterpart of occlusion for a maximum (or minimum) intensity projection: a ray shows
 * its largest value, so a block is hidden on a ray that also crosses a block whose minimum
 * lies above this block's maximum (for MinIP: whose maximum lies below its minimum), in front
 * or behind alike. A block counts as hidden when that holds on five rays along the view
 * direction, through its centre and near the four corners of its shadow: one central ray
 * alone hid blocks that show at their edges and measured worse than no weights at all
 * (docs/Lod.md). The weights multiply the significance as occlusion's do (Prioritize).
 */
std::vector<float> ProjectionWeights(const BlockGrid & grid, const ImageGeometry & geometry,
                                     const std::vector<BlockMetadata> & metadata, const glm::dvec3 & viewDirection,
                                     Compositing compositing);

} // namespace tfad

#endif
