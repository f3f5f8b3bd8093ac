#ifndef tfadLodSelector_h
#define tfadLodSelector_h

#include "tfadOcclusion.h"
#include "tfadPriorityScheme.h"
#include "tfadRayCaster.h"
#include "tfadSidecarReader.h"
#include "tfadViewFrame.h"

#include <array>
#include <memory>
#include <optional>
#include <string>

namespace tfad
{
enum class LodScheme
{
  Full,              ///< every block at L16: the reference
  VirtuallyLossless, ///< here: every block at its cheapest state within kVirtuallyLosslessDeltaE of L16 exact; with a camera: SearchVirtuallyLossless
  HighQuality,       ///< HQ significance, iterative queue
  Fast,              ///< Fast significance, single pass
  ReconstructionError, ///< RecE baseline: TF-blind, nothing discarded, iterative queue
  Uniform            ///< Uni baseline: every block at L8
};
/** Every scheme, in the order of LodSchemeNames. */
constexpr std::array<LodScheme, 6> kLodSchemes{ LodScheme::Full, LodScheme::VirtuallyLossless, LodScheme::HighQuality,
                                                LodScheme::Fast, LodScheme::ReconstructionError, LodScheme::Uniform };
std::string              LodSchemeName(LodScheme scheme); ///< full, virtually-lossless, hq, fast, rece, uni
std::vector<std::string> LodSchemeNames();
LodScheme                ParseLodScheme(const std::string & name); ///< throws std::invalid_argument naming the choices
/** HQ, Fast and RecE fill a byte budget (LodSettings::ratio); full, virtually lossless and Uni take none. */
bool TakesTargetRatio(LodScheme scheme);

enum class OcclusionMode
{
  Auto, ///< on when some value of the volume has TF opacity of at least 0.25 per mm
  On,
  Off
};

constexpr std::array<OcclusionMode, 3> kOcclusionModes{ OcclusionMode::Auto, OcclusionMode::On, OcclusionMode::Off };
std::string              OcclusionModeName(OcclusionMode mode); ///< auto, on, off
std::vector<std::string> OcclusionModeNames();
OcclusionMode            ParseOcclusionMode(const std::string & name); ///< throws std::invalid_argument naming the choices

/** Virtually lossless without a camera keeps every voxel's TF content, and every midpoint across
 *  a border, within this ΔE of L16 exact (chosen by measurement on real CT and the phantoms,
 *  docs/Lod.md); with one, SearchVirtuallyLossless verifies it by rendering. */
constexpr double kVirtuallyLosslessDeltaE = 4.0;

/** \brief What a user chooses about the selection: the CLI's LOD flags and a scene's "lod", typed. */
struct LodSettings
{
  LodScheme           scheme = LodScheme::Fast;
  double              ratio = 15; ///< target de facto ratio against 12 bits per voxel
  OcclusionMode       occlusion = OcclusionMode::Auto;
  OcclusionParameters occlusionParameters;
  bool                precisionLayers = true; ///< false: L8 and L16 exact only (the paper's levels)
};

struct SelectionRequest
{
  LodScheme           scheme = LodScheme::Fast;
  double              ratio = 15; ///< target de facto ratio against 12 bits per voxel
  TransferFunction    transferFunction;
  OcclusionMode       occlusion = OcclusionMode::Auto;
  OcclusionParameters occlusionParameters;
  bool                precisionLayers = true; ///< false: L8 and L16 exact only (the paper's levels)
  /** Read the transparent neighbours of content at L1 (InterpolationApron) instead of discarding them. */
  bool                interpolationApron = true;
  glm::dvec3             viewDirection{ 0, 1, 0 }; ///< from the viewer into the scene
  /** The image the selection serves, if known: every scheme but the full reference then reads
   *  no block the image cannot show (BlocksInFrame), whatever its content. */
  std::optional<ViewFrame> frame;
  double              renderStep = RenderSettings{}.step; ///< mm, the render's
  /** How the render composites: occlusion is an effect of emission and absorption, so MIP and
   *  MinIP never apply it (a MIP pixel shows the largest value on its ray, whatever lies before). */
  Compositing         compositing = Compositing::Emission;
};

/** The request of LOD settings for a TF, a view direction and the render's step. */
SelectionRequest MakeSelectionRequest(const LodSettings & lod, const TransferFunction & tf,
                                      const glm::dvec3 & viewDirection, double renderStep,
                                      Compositing compositing = Compositing::Emission);

/** What a selection chose and what it cost. */
struct SelectionOutcome
{
  LevelSelection selection;
  std::uint64_t  bytes = 0;         ///< header, tables, index, meta-data and the selected block parts
  double         achievedRatio = 0; ///< against 12 bits per voxel
  bool           occlusionUsed = false;
  std::string    note;              ///< e.g. why a target could not be met
  double         significanceMs = 0, occlusionMs = 0, queueMs = 0; ///< stages that ran; 0 for cached ones
};

/** \brief A selection session over one sidecar that redoes only what a change needs.
 *
 * A TF change recomputes classification and significance (and occlusion); a change of view
 * direction recomputes occlusion, a change of camera or image the blocks in the frame, each then
 * the queue; a ratio change reruns the queue; an unchanged request recomputes nothing. Counters
 * say which stages ran.
 */
class LodSelector
{
public:
  explicit LodSelector(const SidecarReader & reader);
  /** Selects on other meta-data than the file's (one record per block): the experiment's
   *  fast-exact variant selects on exact records (DescribeBlocksExactly) to measure what the
   *  file's rounded ones cost. */
  LodSelector(const SidecarReader & reader, std::vector<BlockMetadata> metadata);
  ~LodSelector();

  SelectionOutcome Select(const SelectionRequest & request);

  /** Whether a request's occlusion mode turns occlusion on for its TF on this volume. */
  bool OcclusionApplies(const SelectionRequest & request) const;

  struct Counters
  {
    std::size_t significance = 0;
    std::size_t occlusion = 0; ///< the view direction's stage: occlusion, or a projection's weights
    std::size_t frame = 0;     ///< the blocks in the image's frame
    std::size_t queue = 0;
  };
  const Counters & StageCounts() const { return m_Counters; }

private:
  friend class LodSelectorProbe; ///< the last selection's per-block products, for calibrations (src/)
  struct Cache;
  // The stages of Select, each redone only when what it depends on changed; each returns its
  // milliseconds, 0 when it was cached.
  /** Classes and significance: depend on the TF and the kind of significance. */
  double UpdateSignificance(const SelectionRequest & request);
  void   FastSignificanceOfReadBlocks();
  void   HighQualitySignificanceOfReadBlocks(const SelectionRequest & request);
  void   ReconstructionErrorOfReadBlocks();
  /** The view's weights: occlusion for emission, a projection's for MIP and MinIP. */
  double UpdateViewWeights(const SelectionRequest & request, bool occlusion, bool projection);
  /** The blocks in the image's frame: depend on the camera and the image, not on the TF. */
  void   UpdateFrame(const SelectionRequest & request);
  /** The queue: depends on all of the above and the ratio. */
  double UpdateQueue(const SelectionRequest & request, bool occlusion);
  SelectionOutcome Queue(const SelectionRequest & request);
  /** What a selection may read: content, and the apron around it. */
  bool   MayRead(std::size_t block) const;
  /** Every block the TF does not leave transparent (not NoContent), decoded at L16 exact, to
   *  visit(block, voxels). */
  template <typename TVisit>
  void   DecodeEveryBlockWithContent(const TVisit & visit) const;

  const SidecarReader &             m_Reader;
  std::vector<BlockMetadata>        m_OwnMetadata;
  const std::vector<BlockMetadata> * m_Metadata; ///< the reader's or m_OwnMetadata
  std::vector<StateBytes>           m_Bytes;
  int                     m_Low = 0, m_High = 0; ///< stored value range of the volume
  std::unique_ptr<Cache> m_Cache;
  Counters               m_Counters;
};

} // namespace tfad

#endif
