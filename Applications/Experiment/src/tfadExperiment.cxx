#include "tfadExperiment.h"

#include "tfadImageDifference.h"
#include "tfadParallel.h"
#include "tfadReadableText.h"
#include "tfadVolumeRenderer.h"
#include "tfadImageFiles.h"
#include "tfadSelectionDecoding.h"
#include "tfadSidecarWriter.h"
#include "tfadVirtuallyLosslessSearch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
using Clock = std::chrono::steady_clock;

/** The wall time of `work` in milliseconds. */
template <typename TWork>
double
Milliseconds(TWork && work)
{
  const auto start = Clock::now();
  work();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/** The load averages of /proc/loadavg; zeros where the system has none. */
std::array<double, 3>
LoadAverage()
{
  std::array<double, 3> load{};
  std::ifstream         in("/proc/loadavg");
  in >> load[0] >> load[1] >> load[2];
  return in ? load : std::array<double, 3>{};
}

std::string
Number(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string
StepsText(const std::array<std::uint16_t, 4> & steps)
{
  return std::to_string(steps[0]) + "/" + std::to_string(steps[1]) + "/" + std::to_string(steps[2]) + "/" +
         std::to_string(steps[3]);
}

} // namespace

std::string
BaseScheme(const std::string & scheme)
{
  const std::string suffix = "-levels";
  const bool        levels = scheme.size() > suffix.size() && scheme.compare(scheme.size() - suffix.size(), suffix.size(), suffix) == 0;
  return levels ? scheme.substr(0, scheme.size() - suffix.size()) : scheme;
}

bool
UsesPrecisionLayers(const std::string & scheme)
{
  return BaseScheme(scheme) == scheme;
}

namespace
{
RunRecord
Run(std::string label, std::string scheme, double ratio = 0)
{
  RunRecord run;
  run.label = std::move(label);
  run.scheme = std::move(scheme);
  run.targetRatio = ratio;
  return run;
}

/** The selection scheme a run uses (WQ files are decoded in full). */
LodScheme
SelectionScheme(const std::string & name)
{
  const std::string scheme = BaseScheme(name);
  if (scheme == "wq")
  {
    return LodScheme::Full;
  }
  if (scheme == "hq+wq")
  {
    return LodScheme::HighQuality;
  }
  if (scheme == "fast-exact")
  {
    return LodScheme::Fast;
  }
  return ParseLodScheme(scheme);
}

/** Renders a volume of stored values; the pipeline is built outside the timed part. */
class Renderer
{
public:
  Renderer(const ImageGeometry & geometry, const StoredValueEncoding & encoding, const TransferFunction & tf,
           const Camera & camera)
    : m_Geometry(geometry)
    , m_Encoding(encoding)
    , m_TransferFunction(tf)
    , m_Camera(camera)
  {}

  /** Renders once; the time excludes building the pipeline (value range, TF table, empty-space
   *  map). `samples`, if given, gets the samples taken and (adaptive sampling) those in L16 blocks. */
  template <typename TVolume>
  RgbaImage Render(const TVolume & volume, const RenderSettings & settings, std::vector<double> & milliseconds,
                   RunRecord::MultiresolutionRender * samples = nullptr) const
  {
    const VolumeRenderer renderer(Voxels(volume), m_Geometry, m_TransferFunction, m_Encoding, settings);
    RgbaImage            image;
    milliseconds.push_back(Milliseconds([&] { image = renderer.Render(m_Camera); }));
    if (samples != nullptr)
    {
      samples->samples = renderer.Caster().Samples();
      samples->samplesInL16 = renderer.Caster().SamplesBySpacing()[0];
    }
    return image;
  }

private:
  static const std::int16_t *          Voxels(const std::vector<std::int16_t> & volume) { return volume.data(); }
  static const MultiresolutionVolume & Voxels(const MultiresolutionVolume & volume) { return volume; }

  const ImageGeometry &       m_Geometry;
  const StoredValueEncoding & m_Encoding;
  const TransferFunction &    m_TransferFunction;
  Camera                      m_Camera;
};

/** The square of a third of the image with the most visible detail (gradient energy of the composited luminance). */
ImageCrop
ChooseCrop(const RgbaImage & image, const std::array<double, 3> & background)
{
  const std::size_t w = image.width, h = image.height;
  ImageCrop         crop;
  crop.side = std::max<std::size_t>(1, std::min(w, h) / 3);
  std::vector<double> luminance(w * h);
  for (std::size_t n = 0; n < w * h; ++n)
  {
    const float * p = image.pixels.data() + 4 * n;
    double        y = 0;
    for (int c = 0; c < 3; ++c)
    {
      y += (c == 1 ? 0.7152 : c == 0 ? 0.2126 : 0.0722) * (p[c] + (1 - p[3]) * background[std::size_t(c)]);
    }
    luminance[n] = y;
  }
  // Summed-area table of the gradient energy.
  std::vector<double> sum((w + 1) * (h + 1), 0.0);
  for (std::size_t j = 0; j < h; ++j)
  {
    for (std::size_t i = 0; i < w; ++i)
    {
      const double dx = i + 1 < w ? luminance[j * w + i + 1] - luminance[j * w + i] : 0;
      const double dy = j + 1 < h ? luminance[(j + 1) * w + i] - luminance[j * w + i] : 0;
      sum[(j + 1) * (w + 1) + i + 1] =
        dx * dx + dy * dy + sum[j * (w + 1) + i + 1] + sum[(j + 1) * (w + 1) + i] - sum[j * (w + 1) + i];
    }
  }
  double best = -1;
  const std::size_t s = crop.side, stride = std::max<std::size_t>(1, s / 8);
  for (std::size_t y = 0; y + s <= h; y += stride)
  {
    for (std::size_t x = 0; x + s <= w; x += stride)
    {
      const double energy = sum[(y + s) * (w + 1) + x + s] - sum[y * (w + 1) + x + s] - sum[(y + s) * (w + 1) + x] +
                            sum[y * (w + 1) + x];
      if (energy > best)
      {
        best = energy;
        crop.x = x;
        crop.y = y;
      }
    }
  }
  return crop;
}

/** Cuts the crop out and scales it up by 2 (nearest pixel): the zoomed panel. */
template <typename T>
std::vector<T>
CropZoomed(const std::vector<T> & pixels, std::size_t width, std::size_t channels, const ImageCrop & crop)
{
  const std::size_t side = 2 * crop.side;
  std::vector<T>    out(side * side * channels);
  for (std::size_t j = 0; j < side; ++j)
  {
    for (std::size_t i = 0; i < side; ++i)
    {
      const std::size_t from = ((crop.y + j / 2) * width + crop.x + i / 2) * channels;
      std::copy_n(pixels.begin() + std::ptrdiff_t(from), channels, out.begin() + std::ptrdiff_t((j * side + i) * channels));
    }
  }
  return out;
}

/** Writes LABEL.exr, LABEL.png, its ΔE map and, for panel runs, the crops. */
void
WriteImages(const std::filesystem::path & directory, const std::string & label, const RgbaImage & image,
            const ImageDifference * difference, const ImageCrop * crop, const std::array<double, 3> & background)
{
  WriteExr(image, (directory / (label + ".exr")).string());
  WritePng(image, background, (directory / (label + ".png")).string());
  if (difference)
  {
    WritePngRgb8(DeltaEMapRgb8(difference->deltaE), image.width, image.height, (directory / (label + "-dE.png")).string());
  }
  if (crop)
  {
    RgbaImage zoomed;
    zoomed.width = zoomed.height = 2 * crop->side;
    zoomed.pixels = CropZoomed(image.pixels, image.width, 4, *crop);
    WritePng(zoomed, background, (directory / (label + "-crop.png")).string());
    if (difference)
    {
      WritePngRgb8(CropZoomed(DeltaEMapRgb8(difference->deltaE), image.width, 3, *crop), zoomed.width, zoomed.height,
                   (directory / (label + "-crop-dE.png")).string());
    }
  }
}

void
Measure(RunRecord & run, const ImageDifference & d)
{
  run.deltaERms = d.rmsDeltaE;
  run.deltaE6 = d.fractionAbove6;
  run.maxDeltaE = d.maxDeltaE;
}
} // namespace

Timing
Timing::Of(std::vector<double> milliseconds)
{
  Timing timing;
  if (milliseconds.empty())
  {
    return timing;
  }
  std::sort(milliseconds.begin(), milliseconds.end());
  const std::size_t n = milliseconds.size();
  timing.median = n % 2 ? milliseconds[n / 2] : 0.5 * (milliseconds[n / 2 - 1] + milliseconds[n / 2]);
  timing.min = milliseconds.front();
  timing.max = milliseconds.back();
  timing.rounds = static_cast<unsigned>(n);
  return timing;
}

const RunRecord *
ExperimentResult::Find(const std::string & label) const
{
  const auto run = std::find_if(runs.begin(), runs.end(), [&](const RunRecord & r) { return r.label == label; });
  return run == runs.end() ? nullptr : &*run;
}

double
ExperimentResult::LargestSpread() const
{
  double largest = 0;
  for (const RunRecord & r : runs)
  {
    largest = std::max({ largest, r.total.Spread(), r.interblockAdaptive.render.Spread() });
  }
  return largest;
}

const std::array<std::array<std::uint16_t, 4>, 3> &
WaveletQuantizationSettings()
{
  static const std::array<std::array<std::uint16_t, 4>, 3> settings{ { { 1, 1, 2, 4 }, { 2, 4, 8, 16 }, { 4, 8, 16, 32 } } };
  return settings;
}

namespace
{
/** Runs "PREFIX-R" of a scheme at every ratio of the settings. */
void
AddTargeted(std::vector<RunRecord> & runs, const ExperimentSettings & settings, const std::string & prefix,
            const std::string & scheme, bool occlusion, const std::string & quantization = "")
{
  for (double ratio : settings.ratios)
  {
    RunRecord run = Run(prefix + "-" + Number(ratio), scheme, ratio);
    run.occlusion = occlusion;
    run.quantization = quantization;
    runs.push_back(run);
  }
}

/** The runs one scheme of the settings makes; throws std::invalid_argument for an unknown one. */
void
AddSchemeRuns(std::vector<RunRecord> & runs, const ExperimentSettings & settings, const std::string & scheme,
              bool occlusionApplies)
{
  if (scheme == "hq" || scheme == "fast" || scheme == "hq-levels" || scheme == "fast-levels" || scheme == "fast-exact")
  {
    AddTargeted(runs, settings, scheme, scheme, occlusionApplies);
  }
  else if (scheme == "rece" || scheme == "rece-levels")
  {
    AddTargeted(runs, settings, scheme, scheme, false);
  }
  else if (scheme == "uni")
  {
    runs.push_back(Run("uni", "uni"));
  }
  else if (scheme == "wq")
  {
    for (std::size_t k = 0; k < WaveletQuantizationSettings().size(); ++k)
    {
      RunRecord run = Run("wq" + std::to_string(k + 1), "wq");
      run.quantization = StepsText(WaveletQuantizationSettings()[k]);
      runs.push_back(run);
    }
  }
  else if (scheme == "hq+wq")
  {
    AddTargeted(runs, settings, "hq+wq1", scheme, occlusionApplies, StepsText(WaveletQuantizationSettings()[0]));
  }
  else
  {
    throw std::invalid_argument("unknown scheme '" + scheme +
                                "' (hq, fast, hq-levels, fast-levels, fast-exact, rece, rece-levels, uni, wq, hq+wq)");
  }
}

/** Full and virtually lossless (with and without precision layers where a levels-only scheme runs). */
std::vector<RunRecord>
ReferenceRuns(const ExperimentSettings & settings, bool occlusionApplies)
{
  std::vector<RunRecord> runs{ Run("full", "full"), Run("virtually-lossless", "virtually-lossless") };
  if (std::any_of(settings.schemes.begin(), settings.schemes.end(), [](const std::string & s) { return !UsesPrecisionLayers(s); }))
  {
    runs.push_back(Run("virtually-lossless-levels", "virtually-lossless-levels"));
  }
  for (RunRecord & run : runs)
  {
    run.occlusion = occlusionApplies && run.scheme != "full"; // the search ranks by HQ
  }
  return runs;
}
} // namespace

bool
HasImagePanel(const RunRecord & run, double panelRatio)
{
  return run.scheme != "render" && (run.label == "full" || run.label == "virtually-lossless" || run.scheme == "uni" ||
                                    run.scheme == "wq" || run.targetRatio == panelRatio);
}

std::vector<RunRecord>
PlanRuns(const ExperimentSettings & settings, bool occlusionApplies)
{
  if (settings.ratios.empty())
  {
    throw std::invalid_argument("no ratios to run");
  }
  for (double ratio : settings.ratios)
  {
    if (!(ratio >= 1))
    {
      throw std::invalid_argument("ratio " + Number(ratio) + " is below 1");
    }
  }
  std::vector<RunRecord> runs = ReferenceRuns(settings, occlusionApplies);
  for (const std::string & scheme : settings.schemes)
  {
    AddSchemeRuns(runs, settings, scheme, occlusionApplies);
  }
  // The occlusion gain: the same selections without it.
  for (const char * scheme : { "hq", "fast" })
  {
    const bool asked = std::find(settings.schemes.begin(), settings.schemes.end(), scheme) != settings.schemes.end();
    if (occlusionApplies && settings.occlusionGain && asked)
    {
      AddTargeted(runs, settings, std::string(scheme) + "-no-occlusion", scheme, false);
    }
  }
  for (double step : settings.renderSweep ? settings.sweepSteps : std::vector<double>{})
  {
    for (bool preIntegration : { true, false })
    {
      RunRecord run = Run("step-" + Number(step) + "-pi-" + (preIntegration ? "on" : "off"), "render");
      run.step = step;
      run.preIntegration = preIntegration;
      runs.push_back(run);
    }
  }
  return runs;
}

namespace
{
/** The wall times of a run's stages, round by round. */
struct Rounds
{
  std::vector<double> select, decode, render, adaptive, fixed, total;
  std::vector<double> resident, fromBlocks; ///< the decode into the multiresolution volume, and its first image
};

SelectionRequest
BaseRequest(const ExperimentSettings & settings, const Camera & camera)
{
  SelectionRequest base;
  base.transferFunction = settings.transferFunction;
  base.occlusion = settings.occlusion;
  base.occlusionParameters = settings.occlusionParameters;
  base.viewDirection = glm::normalize(camera.target - camera.eye);
  base.frame = ViewFrame{ camera, settings.render.width, settings.render.height };
  base.renderStep = settings.render.step;
  base.compositing = settings.render.compositing;
  return base;
}

/** \brief One experiment: the lossless sidecar, the volumes and images it compares, and each run's rounds.
 *
 * Visit(k, measure) times every stage of run k once; the first round also measures it and writes
 * its images. */
class ExperimentRunner
{
public:
  ExperimentRunner(const std::string & sidecarPath, const ExperimentSettings & settings, const std::string & directory);

  ExperimentResult Run();

private:
  void Visit(std::size_t k, bool measure);
  void VisitSweep(std::size_t k, bool measure);
  void VisitSelection(std::size_t k, bool measure);
  SelectionOutcome Select(const RunRecord & planned, const SidecarReader & reader, const SelectionRequest & request);
  void Measure(RunRecord & run, const SelectionOutcome & outcome, const RgbaImage & expanded, const RgbaImage & adaptive,
               const RgbaImage & fixed);
  /** The WQ file of these steps, written from the decoded original on first use. */
  const SidecarReader & WqReader(const std::string & steps);
  /** A fresh selection session; "fast-exact" on the meta-data before the file rounded it. */
  LodSelector Selector(const SidecarReader & reader, const std::string & scheme);
  void        RunRounds();

  const ExperimentSettings &                  m_Settings;
  const SidecarReader                         m_Lossless;
  const ImageGeometry &                       m_Geometry;
  const Camera                                m_Camera;
  const SelectionRequest                      m_Base;
  const std::filesystem::path                 m_Folder;
  const Renderer                              m_Renderer;
  ExperimentResult                            m_Result;
  std::vector<RunRecord>                      m_Plan, m_Runs;
  std::vector<Rounds>                         m_Times;
  std::vector<std::int16_t>                   m_Original, m_Decoded;
  std::vector<std::unique_ptr<SidecarReader>> m_Quantized;
  std::vector<BlockMetadata>                  m_ExactMetadata;
  RgbaImage                                   m_Reference, m_SweepReference;
};

const SidecarReader &
Lossless(const SidecarReader & reader)
{
  if (reader.Header().quantization != std::array<std::uint16_t, kReadLevelCount>{ 1, 1, 1, 1, 1 })
  {
    throw std::invalid_argument(reader.Path() + ": the experiment needs a lossless sidecar (this one is quantised)");
  }
  return reader;
}

ExperimentRunner::ExperimentRunner(const std::string & sidecarPath, const ExperimentSettings & settings,
                                   const std::string & directory)
  : m_Settings(settings)
  , m_Lossless(sidecarPath)
  , m_Geometry(Lossless(m_Lossless).Header().geometry)
  , m_Camera(settings.camera.Resolve(m_Geometry))
  , m_Base(BaseRequest(settings, m_Camera))
  , m_Folder(directory)
  , m_Renderer(m_Geometry, m_Lossless.Header().encoding, settings.transferFunction, m_Camera)
  , m_Quantized(WaveletQuantizationSettings().size())
{
  m_Result.occlusionApplies = LodSelector(m_Lossless).OcclusionApplies(m_Base);
  m_Plan = PlanRuns(settings, m_Result.occlusionApplies);
  m_Runs = m_Plan;
  m_Times.resize(m_Plan.size());
  m_Result.name = settings.name;
  m_Result.size = m_Geometry.size;
  m_Result.threads = ThreadCount();
  m_Result.losslessRatio = RatioAgainstTwelveBits(m_Geometry.VoxelCount(), m_Lossless.MetadataBytes() + m_Lossless.DataBytes());
  m_Result.panelRatio = *std::min_element(settings.ratios.begin(), settings.ratios.end(), [&](double a, double b) {
    return std::abs(std::log(a / settings.panelRatio)) < std::abs(std::log(b / settings.panelRatio));
  });
  std::filesystem::create_directories(m_Folder);
  m_Original.resize(m_Geometry.VoxelCount());
  m_Decoded.resize(m_Geometry.VoxelCount());
  m_Lossless.DecodeVolume(Level::L16, m_Original.data());
}

const SidecarReader &
ExperimentRunner::WqReader(const std::string & steps)
{
  const auto & all = WaveletQuantizationSettings();
  for (std::size_t k = 0; k < all.size(); ++k)
  {
    if (StepsText(all[k]) != steps)
    {
      continue;
    }
    if (!m_Quantized[k])
    {
      const sidecar::Header & header = m_Lossless.Header();
      const std::string       path = (m_Folder / (".wq" + std::to_string(k + 1) + ".tfad")).string();
      VolumeDescription       volume{ m_Geometry, header.encoding, header.modality, header.seriesInstanceUID, header.resampled, {} };
      CompressionOptions      options;
      options.quantization = all[k];
      CompressVolume(m_Original.data(), volume, options, path);
      m_Quantized[k] = std::make_unique<SidecarReader>(path);
      std::filesystem::remove(path); // the open reader keeps the data
    }
    return *m_Quantized[k];
  }
  throw std::logic_error("no WQ setting " + steps);
}

LodSelector
ExperimentRunner::Selector(const SidecarReader & reader, const std::string & scheme)
{
  if (scheme != "fast-exact")
  {
    return LodSelector(reader);
  }
  if (m_ExactMetadata.empty())
  {
    const sidecar::Header & header = m_Lossless.Header();
    const VolumeDescription volume{ m_Geometry, header.encoding, header.modality, header.seriesInstanceUID, header.resampled, {} };
    CompressionOptions      options;
    options.layerShifts = header.layerShifts;
    m_ExactMetadata = DescribeBlocksExactly(m_Original.data(), volume, options);
  }
  return LodSelector(reader, m_ExactMetadata);
}

void
ExperimentRunner::Visit(std::size_t k, bool measure)
{
  if (m_Plan[k].scheme == "render")
  {
    VisitSweep(k, measure);
  }
  else
  {
    VisitSelection(k, measure);
  }
}

void
ExperimentRunner::VisitSweep(std::size_t k, bool measure)
{
  const RunRecord & planned = m_Plan[k];
  Rounds &          t = m_Times[k];
  if (measure && m_SweepReference.pixels.empty())
  {
    // Converged: a quarter of the finest step, pre-integrated.
    RenderSettings converged = m_Settings.render;
    converged.step = *std::min_element(m_Settings.sweepSteps.begin(), m_Settings.sweepSteps.end()) / 4;
    converged.preIntegration = true;
    std::vector<double> untimed;
    m_SweepReference = m_Renderer.Render(m_Original, converged, untimed);
    m_Result.sweepReferenceLabel = "step-" + Number(converged.step) + "-pi-on-converged";
    WriteImages(m_Folder, m_Result.sweepReferenceLabel, m_SweepReference, nullptr, nullptr, m_Settings.background);
  }
  RenderSettings sweep = m_Settings.render;
  sweep.step = planned.step;
  sweep.preIntegration = planned.preIntegration;
  const RgbaImage image = m_Renderer.Render(m_Original, sweep, t.render);
  t.total.push_back(t.render.back());
  if (!measure)
  {
    return;
  }
  RunRecord &           run = m_Runs[k];
  const ImageDifference d =
    CompareImages(m_SweepReference.pixels.data(), image.pixels.data(), image.width * image.height, m_Settings.background);
  tfad::Measure(run, d);
  run.achievedRatio = m_Result.losslessRatio;
  run.bytesRead = m_Lossless.MetadataBytes() + m_Lossless.DataBytes();
  run.volumePsnr = std::numeric_limits<double>::infinity();
  WriteImages(m_Folder, run.label, image, &d, nullptr, m_Settings.background);
}

SelectionOutcome
ExperimentRunner::Select(const RunRecord & planned, const SidecarReader & reader, const SelectionRequest & request)
{
  if (request.scheme != LodScheme::VirtuallyLossless)
  {
    return Selector(reader, planned.scheme).Select(request);
  }
  LodSelector                   hq(reader);
  const VirtuallyLosslessResult found =
    SearchVirtuallyLossless(reader, hq, request, m_Camera, m_Settings.render, m_Settings.background);
  SelectionOutcome outcome = found.outcome;
  outcome.note = "HQ's target " + Number(found.ratio) + ":1 found in " + CountText(found.probes, "render");
  return outcome;
}

void
ExperimentRunner::VisitSelection(std::size_t k, bool measure)
{
  const RunRecord &     planned = m_Plan[k];
  Rounds &              t = m_Times[k];
  const SidecarReader & reader = planned.quantization.empty() ? m_Lossless : WqReader(planned.quantization);
  SelectionRequest      request = m_Base;
  request.scheme = SelectionScheme(planned.scheme);
  request.precisionLayers = UsesPrecisionLayers(planned.scheme);
  request.ratio = planned.targetRatio > 0 ? planned.targetRatio : 1;
  request.occlusion = planned.occlusion ? OcclusionMode::On : OcclusionMode::Off;
  SelectionOutcome outcome;
  t.select.push_back(Milliseconds([&] { outcome = Select(planned, reader, request); }));
  std::uint64_t blockBytes = 0;
  t.decode.push_back(Milliseconds([&] { blockBytes = DecodeSelection(reader, outcome.selection, m_Decoded.data()); }));
  const RgbaImage image = m_Renderer.Render(m_Decoded, m_Settings.render, t.render);
  t.total.push_back(t.select.back() + t.decode.back() + t.render.back());
  MultiresolutionVolume resident;
  t.resident.push_back(Milliseconds([&] { UpdateMultiresolutionVolume(reader, outcome.selection, resident); }));
  RenderSettings fixed = m_Settings.render, adaptive = m_Settings.render;
  fixed.adaptiveSampling = false;
  adaptive.adaptiveSampling = true;
  RunRecord & run = m_Runs[k];
  const RgbaImage interblockAdaptive = m_Renderer.Render(resident, adaptive, t.adaptive, &run.interblockAdaptive);
  const RgbaImage interblockFixed = m_Renderer.Render(resident, fixed, t.fixed, &run.interblockFixed);
  t.fromBlocks.push_back(t.select.back() + t.resident.back() + t.fixed.back());
  if (measure)
  {
    run.residentBytes = resident.MemoryBytes();
    run.bytesRead = reader.MetadataBytes() + blockBytes;
    Measure(run, outcome, image, interblockAdaptive, interblockFixed);
  }
}

void
ExperimentRunner::Measure(RunRecord & run, const SelectionOutcome & outcome, const RgbaImage & expanded,
                          const RgbaImage & adaptive, const RgbaImage & fixed)
{
  run.step = m_Settings.render.step;
  run.preIntegration = m_Settings.render.preIntegration;
  run.occlusion = outcome.occlusionUsed;
  run.achievedRatio = outcome.achievedRatio;
  run.distribution = outcome.selection.distribution.FinestFirst();
  run.reducedPrecision = outcome.selection.ReducedPrecisionCount();
  run.note = outcome.note;
  run.volumePsnr = CompareVolumes(m_Original.data(), m_Decoded.data(), m_Original.size()).psnr;
  if (m_Reference.pixels.empty())
  {
    m_Reference = expanded; // the full run comes first
    m_Result.crop = ChooseCrop(m_Reference, m_Settings.background);
  }
  const auto compare = [&](const RgbaImage & other) {
    return CompareImages(m_Reference.pixels.data(), other.pixels.data(), other.width * other.height, m_Settings.background);
  };
  const ImageDifference d = compare(expanded);
  tfad::Measure(run, d);
  for (auto [render, other] : { std::pair{ &run.interblockAdaptive, &adaptive }, std::pair{ &run.interblockFixed, &fixed } })
  {
    const ImageDifference m = compare(*other);
    render->deltaERms = m.rmsDeltaE;
    render->deltaE6 = m.fractionAbove6;
    render->maxDeltaE = m.maxDeltaE;
  }
  WriteImages(m_Folder, run.label, expanded, run.label == "full" ? nullptr : &d,
              HasImagePanel(run, m_Result.panelRatio) ? &m_Result.crop : nullptr,
              m_Settings.background);
}

void
ExperimentRunner::RunRounds()
{
  const unsigned minimumRounds = std::max(1u, m_Settings.repeats);
  const unsigned mostRounds = std::max(minimumRounds, m_Settings.mostRepeats > 0 ? m_Settings.mostRepeats : 2 * minimumRounds);
  // The plotted times decide (a stage of a millisecond spreads widely and matters little).
  const auto spreadLarge = [&] {
    return std::any_of(m_Times.begin(), m_Times.end(), [](const Rounds & t) {
      return Timing::Of(t.total).Spread() > kLargeSpread || Timing::Of(t.adaptive).Spread() > kLargeSpread;
    });
  };
  unsigned round = 0;
  for (; round < minimumRounds || (round < mostRounds && spreadLarge()); ++round)
  {
    for (std::size_t k = 0; k < m_Runs.size(); ++k)
    {
      Visit(k, round == 0);
      if (m_Settings.progress)
      {
        // The rounds asked for fill 90%; rounds added for a large spread the rest.
        const double within = double(k + 1) / double(m_Runs.size());
        m_Settings.progress(round < minimumRounds
                              ? 0.9 * (double(round) + within) / double(minimumRounds)
                              : 0.9 + 0.1 * (double(round - minimumRounds) + within) / double(std::max(1u, mostRounds - minimumRounds)));
      }
    }
  }
  m_Result.rounds = round;
}

ExperimentResult
ExperimentRunner::Run()
{
  m_Result.loadBefore = LoadAverage();
  RunRounds();
  m_Result.loadAfter = LoadAverage();
  for (std::size_t k = 0; k < m_Runs.size(); ++k)
  {
    RunRecord & run = m_Runs[k];
    run.select = Timing::Of(m_Times[k].select);
    run.decode = Timing::Of(m_Times[k].decode);
    run.render = Timing::Of(m_Times[k].render);
    run.total = Timing::Of(m_Times[k].total);
    run.interblockAdaptive.render = Timing::Of(m_Times[k].adaptive);
    run.interblockFixed.render = Timing::Of(m_Times[k].fixed);
    run.residentDecode = Timing::Of(m_Times[k].resident);
    run.fromBlocks = Timing::Of(m_Times[k].fromBlocks);
  }
  m_Result.runs = std::move(m_Runs);
  return std::move(m_Result);
}
} // namespace

ExperimentResult
RunExperiment(const std::string & sidecarPath, const ExperimentSettings & settings, const std::string & directory)
{
  return ExperimentRunner(sidecarPath, settings, directory).Run();
}

} // namespace tfad
