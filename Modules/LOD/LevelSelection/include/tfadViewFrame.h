#ifndef tfadViewFrame_h
#define tfadViewFrame_h

#include "tfadBlockGrid.h"
#include "tfadCamera.h"
#include "tfadImageGeometry.h"

#include <cstddef>
#include <vector>

namespace tfad
{
/** \brief What an image shows of the scene: its camera and its size in pixels. */
struct ViewFrame
{
  Camera      camera;
  std::size_t width = 0;
  std::size_t height = 0;
};

/** \brief Per block, whether a render of the frame can read any of its voxels.
 *
 * Every ray of the image lies inside the frame's prism (orthographic) or pyramid (perspective),
 * and a sample reads voxels less than two away along each index axis: one for the trilinear
 * (and interblock) interpolation, one more for the gradient's central differences. So a block
 * whose box, grown by two voxels, lies wholly beyond one of the frame's four sides is never
 * read, and leaving it out changes no pixel. Throws std::invalid_argument for an empty image.
 */
std::vector<bool> BlocksInFrame(const BlockGrid & grid, const ImageGeometry & geometry, const ViewFrame & frame);

} // namespace tfad

#endif
