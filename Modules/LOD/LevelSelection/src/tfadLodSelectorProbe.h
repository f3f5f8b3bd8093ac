#ifndef tfadLodSelectorProbe_h
#define tfadLodSelectorProbe_h

#include "tfadLodSelector.h"

namespace tfad
{
/** \class LodSelectorProbe
 * \brief What a LodSelector computed for its last selection, per block: for the calibrations
 * (Testing/Benchmarks: tfadFastFit, tfadOcclusionCeiling) and the tests, not the installed API.
 */
class LodSelectorProbe
{
public:
  /** The significance and classes of the last selection's TF; empty before the first. */
  static const std::vector<Significance> & SignificanceOf(const LodSelector & selector);
  static const std::vector<BlockClass> &   ClassesOf(const LodSelector & selector);
  /** The last selection's weight per block (occlusion, or a projection's); empty without. */
  static const std::vector<float> & WeightsOf(const LodSelector & selector);
};

} // namespace tfad

#endif
