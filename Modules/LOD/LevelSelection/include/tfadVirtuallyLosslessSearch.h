#ifndef tfadVirtuallyLosslessSearch_h
#define tfadVirtuallyLosslessSearch_h

#include "tfadCamera.h"
#include "tfadImageDifference.h"
#include "tfadLodSelector.h"
#include "tfadRayCaster.h"

#include <array>
#include <vector>

namespace tfad
{
/** What "virtually lossless" allows of a render against the full render. */
struct VirtuallyLosslessLimits
{
  double rmsDeltaE = 0.1;
  double maxDeltaE = 10;
  /** Rounds of reading exactly the blocks on the rays of the pixels above maxDeltaE, for a
   *  probe within twice the RMS limit. */
  unsigned repairs = 2;
  /** Halvings of the ratio interval (in log ratio) after the first infeasible ratio. */
  unsigned bisections = 6;
};

/** The selection a search found and how it got there. */
struct VirtuallyLosslessResult
{
  SelectionOutcome outcome;        ///< HQ at `ratio`; its stage times are those of all the search's selections
  double           ratio = 0;      ///< the target ratio of that HQ selection
  ImageDifference  probe;          ///< its render against the full render (no per-pixel map)
  unsigned         probes = 0;     ///< renders made, the full one included
  double           milliseconds = 0;
};

/** The blocks whose voxels a ray's trilinear samples reach inside the volume (sampled every
 *  half voxel), in ascending order. */
std::vector<std::size_t> BlocksAlongRay(const ImageGeometry & geometry, const BlockGrid & grid, const Ray & ray);

/** \brief Virtually lossless, verified by rendering: HQ at the highest ratio whose render stays within the limits.
 *
 * HQ ranks every (level, precision) step of every block by its gain per byte; its error in
 * the image at a ratio is what the render shows, not what the per-block significance adds up
 * to (the chest phantom's low-opacity TF and the real CT's opaque one differ tenfold there,
 * docs/Lod.md). The search renders the full volume and HQ selections at rising ratios from
 * the lossless one (doubling, then bisecting the log ratio) with the request's camera and
 * settings, and keeps the highest ratio whose render (a probe) stays within the limits: a
 * probe is the render the selection is for, so the limits hold for it exactly. The selector
 * keeps HQ's significance, so each probe costs a queue, the blocks that changed and a
 * render. `request` gives the TF, view, step, occlusion and precision choice; its scheme and
 * ratio are the search's. `progress` hears of each probe.
 */
VirtuallyLosslessResult SearchVirtuallyLossless(const SidecarReader & reader, LodSelector & selector,
                                                SelectionRequest request, const Camera & camera,
                                                const RenderSettings & settings,
                                                const std::array<double, 3> & background = { 0, 0, 0 },
                                                const VirtuallyLosslessLimits & limits = {},
                                                const ProgressCallback & progress = {});

} // namespace tfad

#endif
