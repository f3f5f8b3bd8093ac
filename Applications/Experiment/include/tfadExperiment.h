#ifndef tfadExperiment_h
#define tfadExperiment_h

#include "tfadLodSelector.h"
#include "tfadProgress.h"
#include "tfadScene.h"

#include <array>
#include <string>
#include <vector>

namespace tfad
{
/** The WQ baselines (docs/Method.md, "Significance"): quantisation steps for the parts L2, L4, L8, L16. */
const std::array<std::array<std::uint16_t, 4>, 3> & WaveletQuantizationSettings();

/** What an experiment runs: schemes, ratios, the scene, and how often each timing is taken. */
struct ExperimentSettings
{
  std::string              name = "volume";                             ///< the data set, for titles
  /** full and virtually-lossless always run, virtually-lossless-levels with any "-levels" scheme
   *  ("-levels": without precision layers). */
  std::vector<std::string> schemes{ "hq", "fast", "hq-levels", "fast-levels", "fast-exact", "rece", "rece-levels", "uni", "wq", "hq+wq" };
  std::vector<double>      ratios{ 4, 8, 15, 30, 60 };
  TransferFunction         transferFunction;
  CameraSpec               camera;
  RenderSettings           render;
  std::array<double, 3>    background{ 0, 0, 0 };
  OcclusionMode            occlusion = OcclusionMode::Auto;
  OcclusionParameters      occlusionParameters;
  bool                     hqAtWqRatios = false; ///< also run HQ at the ratios the WQ files reach (table 1)
  bool                     occlusionGain = true; ///< HQ and Fast again without occlusion, where it applies
  bool                     renderSweep = true;   ///< step length and pre-integration on the full volume
  std::vector<double>      sweepSteps{ 0.25, 0.5, 1, 2 };
  /** The image panels and the headline are at the ratio of `ratios` nearest to this one. */
  double                   panelRatio = 15;
  /** Timing rounds: every run once per round, so a load spike hits all runs alike; more rounds
   *  (up to twice this) while the spread of a plotted time (a run's total, its interblock
   *  render) exceeds kLargeSpread. */
  unsigned                 repeats = 5;
  unsigned                 mostRepeats = 0; ///< the most rounds made for a large spread; 0: twice `repeats`
  ProgressCallback         progress;
};

/** Above this spread a timing is flagged in the report: the machine was not quiet enough. */
constexpr double kLargeSpread = 0.2;

/** Wall times of one stage over the timing rounds, in milliseconds. */
struct Timing
{
  double   median = 0, min = 0, max = 0;
  unsigned rounds = 0;
  /** (max - min) / median: 0.25 means the slowest round took a quarter of the median longer than the fastest. */
  double Spread() const { return median > 0 ? (max - min) / median : 0; }
  static Timing Of(std::vector<double> milliseconds);
};

/** One run: a scheme at a ratio (or a render setting), what it read, cost and looked like. */
struct RunRecord
{
  std::string                label;  ///< unique, also the stem of its image files: "hq-15", "wq2", "step-1-pi-off"
  std::string                scheme; ///< full, virtually-lossless[-levels], hq[-levels], fast[-levels], fast-exact, rece[-levels], uni, wq, hq+wq, render
  bool                       occlusion = false;
  std::string                quantization; ///< "2/4/8/16" for a WQ file; empty when lossless
  double                     targetRatio = 0; ///< 0: the scheme takes no target
  double                     achievedRatio = 0;
  std::uint64_t              bytesRead = 0; ///< header, tables, index, meta-data and block parts
  double                     deltaERms = 0, deltaE6 = 0, maxDeltaE = 0;
  double                     volumePsnr = 0; ///< of the decoded volume against the original; infinite if equal
  std::array<std::size_t, 6> distribution{}; ///< blocks per level, finest first (kLevelsFinestFirst)
  std::size_t                reducedPrecision = 0; ///< blocks read at L8 or L16 below exact precision
  Timing                     select, decode, render; ///< render: of the expanded volume
  /** select + decode + render, round by round. */
  Timing                     total;
  double                     step = 0;
  bool                       preIntegration = true;
  std::string                note;

  /** The same selection rendered from the multiresolution volume (each block at its own
   *  level, interblock interpolation), against the same reference as the expanded render. */
  struct MultiresolutionRender
  {
    double        deltaERms = 0, deltaE6 = 0, maxDeltaE = 0;
    Timing        render;
    std::uint64_t samples = 0;       ///< taken along the rays
    std::uint64_t samplesInL16 = 0;  ///< of those, in L16 blocks (counted with adaptive sampling only)
  };
  MultiresolutionRender interblockAdaptive; ///< each block sampled at its own spacing
  MultiresolutionRender interblockFixed;    ///< every block at the render step
  std::uint64_t         residentBytes = 0;  ///< of the multiresolution volume (the expanded one is the whole volume)
  /** The decode into the multiresolution volume, and select + that decode + the fixed
   *  interblock render round by round: the first image as `tfad render X.tfad` makes it. */
  Timing                residentDecode, fromBlocks;
};

/** A square crop of the rendered image, in pixels, for the zoomed image panels. */
struct ImageCrop
{
  std::size_t x = 0, y = 0, side = 0;
};

struct ExperimentResult
{
  std::string                name;
  std::array<std::size_t, 3> size{};
  double                     losslessRatio = 0;
  unsigned                   rounds = 1;  ///< timing rounds made
  unsigned                   threads = 1; ///< of the shared pool, as the runs were timed
  /** /proc/loadavg's 1, 5 and 15 minute averages before and after the runs (zeros where unknown). */
  std::array<double, 3>      loadBefore{}, loadAfter{};
  double                     panelRatio = 0;
  bool                       occlusionApplies = false; ///< HQ and Fast ran with occlusion (and again without)
  ImageCrop                  crop;
  std::string                referenceLabel = "full";
  std::string                sweepReferenceLabel; ///< the converged render the sweep is measured against
  std::vector<RunRecord>     runs;

  /** The run with this label, or null. */
  const RunRecord * Find(const std::string & label) const;
  /** The largest spread of a plotted time: a run's total, its interblock (adaptive) render. */
  double LargestSpread() const;
};

/** \brief Runs every scheme at every ratio on a lossless sidecar and measures each.
 *
 * The full-quality render (every block at L16) is the reference; each run selects (a fresh
 * selection session, so the time is that of a first selection), decodes, renders and is
 * compared with it. Timing goes in rounds, each visiting every run once (select, decode,
 * render expanded, render interblock adaptive and fixed), the first round also measuring. WQ files are written into `directory` from the decoded original and
 * removed at the end. Every render is written into `directory` as LABEL.exr, LABEL.png and
 * its ΔE map LABEL-dE.png; the runs at the panel ratio also get the crop (LABEL-crop.png,
 * LABEL-crop-dE.png), as does the reference. Throws std::invalid_argument for settings that
 * cannot run (an unknown scheme, no ratio, a lossy sidecar).
 */
ExperimentResult RunExperiment(const std::string & sidecarPath, const ExperimentSettings & settings,
                               const std::string & directory);

/** A scheme name without its "-levels" suffix (hq-levels: hq). */
std::string BaseScheme(const std::string & scheme);
/** False for the "-levels" schemes: L8 and L16 exact only, as in the paper. */
bool UsesPrecisionLayers(const std::string & scheme);

/** True for the runs with a zoomed crop in the image panels: full, virtually lossless, Uni, WQ and
 *  every selection at the panel ratio (a sweep render has none). */
bool HasImagePanel(const RunRecord & run, double panelRatio);

/** The runs RunExperiment makes, in order, without running them (labels and schemes). */
std::vector<RunRecord> PlanRuns(const ExperimentSettings & settings, bool occlusionApplies);

} // namespace tfad

#endif
