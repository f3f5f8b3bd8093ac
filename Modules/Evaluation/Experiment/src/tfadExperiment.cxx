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

  /** Renders once; the time excludes building the pipeline (value range, TF table, empty-space map). */
  template <typename TVolume>
  RgbaImage Render(const TVolume & volume, const RenderSettings & settings, std::vector<double> & milliseconds) const
  {
    const VolumeRenderer renderer(Voxels(volume), m_Geometry, m_TransferFunction, m_Encoding, settings);
    RgbaImage            image;
    milliseconds.push_back(Milliseconds([&] { image = renderer.Render(m_Camera); }));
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
  std::vector<RunRecord> runs{ Run("full", "full"), Run("virtually-lossless", "virtually-lossless") };
  const bool             levelsOnly = std::any_of(settings.schemes.begin(), settings.schemes.end(),
                                                  [](const std::string & s) { return !UsesPrecisionLayers(s); });
  if (levelsOnly)
  {
    runs.push_back(Run("virtually-lossless-levels", "virtually-lossless-levels"));
  }
  for (RunRecord & run : runs)
  {
    run.occlusion = occlusionApplies && run.scheme != "full"; // the search ranks by HQ
  }
  const auto             targeted = [&](const std::string & prefix, const std::string & scheme, bool occlusion) {
    for (double ratio : settings.ratios)
    {
      RunRecord run = Run(prefix + "-" + Number(ratio), scheme, ratio);
      run.occlusion = occlusion;
      runs.push_back(run);
    }
  };
  for (const std::string & scheme : settings.schemes)
  {
    if (scheme == "hq" || scheme == "fast" || scheme == "hq-levels" || scheme == "fast-levels" || scheme == "fast-exact")
    {
      targeted(scheme, scheme, occlusionApplies);
    }
    else if (scheme == "rece" || scheme == "rece-levels")
    {
      targeted(scheme, scheme, false);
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
      const std::size_t first = runs.size();
      targeted("hq+wq1", scheme, occlusionApplies);
      for (std::size_t k = first; k < runs.size(); ++k)
      {
        runs[k].quantization = StepsText(WaveletQuantizationSettings()[0]);
      }
    }
    else
    {
      throw std::invalid_argument("unknown scheme '" + scheme +
                                  "' (hq, fast, hq-levels, fast-levels, fast-exact, rece, rece-levels, uni, wq, hq+wq)");
    }
  }
  // The occlusion gain: the same selections without it.
  if (occlusionApplies && settings.occlusionGain)
  {
    for (const char * scheme : { "hq", "fast" })
    {
      if (std::find(settings.schemes.begin(), settings.schemes.end(), scheme) != settings.schemes.end())
      {
        targeted(std::string(scheme) + "-no-occlusion", scheme, false);
      }
    }
  }
  if (settings.renderSweep)
  {
    for (double step : settings.sweepSteps)
    {
      for (bool preIntegration : { true, false })
      {
        RunRecord run = Run("step-" + Number(step) + "-pi-" + (preIntegration ? "on" : "off"), "render");
        run.step = step;
        run.preIntegration = preIntegration;
        runs.push_back(run);
      }
    }
  }
  return runs;
}

ExperimentResult
RunExperiment(const std::string & sidecarPath, const ExperimentSettings & settings, const std::string & directory)
{
  const SidecarReader lossless(sidecarPath);
  const auto &        header = lossless.Header();
  if (header.quantization != std::array<std::uint16_t, kReadLevelCount>{ 1, 1, 1, 1, 1 })
  {
    throw std::invalid_argument(sidecarPath + ": the experiment needs a lossless sidecar (this one is quantised)");
  }
  const ImageGeometry & geometry = header.geometry;
  const Camera          camera = settings.camera.Resolve(geometry);
  SelectionRequest base;
  base.transferFunction = settings.transferFunction;
  base.occlusion = settings.occlusion;
  base.occlusionParameters = settings.occlusionParameters;
  base.viewDirection = glm::normalize(camera.target - camera.eye);
  base.frame = ViewFrame{ camera, settings.render.width, settings.render.height };
  base.renderStep = settings.render.step;
  base.compositing = settings.render.compositing;
  ExperimentResult result;
  result.occlusionApplies = LodSelector(lossless).OcclusionApplies(base);
  const std::vector<RunRecord> plan = PlanRuns(settings, result.occlusionApplies);
  result.name = settings.name;
  result.size = geometry.size;
  result.threads = ThreadCount();
  result.losslessRatio =
    RatioAgainstTwelveBits(geometry.VoxelCount(), lossless.MetadataBytes() + lossless.DataBytes());
  result.panelRatio = *std::min_element(settings.ratios.begin(), settings.ratios.end(), [&](double a, double b) {
    return std::abs(std::log(a / settings.panelRatio)) < std::abs(std::log(b / settings.panelRatio));
  });

  const std::filesystem::path folder(directory);
  std::filesystem::create_directories(folder);
  const Renderer renderer(geometry, header.encoding, settings.transferFunction, camera);

  std::vector<std::int16_t> original(geometry.VoxelCount()), decoded(geometry.VoxelCount());
  lossless.DecodeVolume(Level::L16, original.data());

  std::vector<std::unique_ptr<SidecarReader>> quantized(WaveletQuantizationSettings().size());
  const auto wqReader = [&](const std::string & steps) -> const SidecarReader & {
    for (std::size_t k = 0; k < quantized.size(); ++k)
    {
      if (StepsText(WaveletQuantizationSettings()[k]) != steps)
      {
        continue;
      }
      if (!quantized[k])
      {
        const std::string path = (folder / (".wq" + std::to_string(k + 1) + ".tfad")).string();
        VolumeDescription volume{ geometry, header.encoding, header.modality, header.seriesInstanceUID, header.resampled, {} };
        CompressionOptions options;
        options.quantization = WaveletQuantizationSettings()[k];
        CompressVolume(original.data(), volume, options, path);
        quantized[k] = std::make_unique<SidecarReader>(path);
        std::filesystem::remove(path); // the open reader keeps the data
      }
      return *quantized[k];
    }
    throw std::logic_error("no WQ setting " + steps);
  };

  // Fast on the meta-data before the file rounded it (format version 1's, exact): what the
  // compact record costs in selection quality.
  std::vector<BlockMetadata> exactMetadata;
  const auto                 selector = [&](const SidecarReader & reader, const std::string & scheme) {
    if (scheme != "fast-exact")
    {
      return LodSelector(reader);
    }
    if (exactMetadata.empty())
    {
      const VolumeDescription volume{ geometry, header.encoding, header.modality, header.seriesInstanceUID, header.resampled, {} };
      CompressionOptions      options;
      options.layerShifts = header.layerShifts;
      exactMetadata = DescribeBlocksExactly(original.data(), volume, options);
    }
    return LodSelector(reader, exactMetadata);
  };

  // The wall times of each run's stages, round by round.
  struct Rounds
  {
    std::vector<double> select, decode, render, adaptive, fixed, total;
  };
  std::vector<Rounds> times(plan.size());
  std::vector<RunRecord> runs = plan;
  RgbaImage           reference, sweepReference;
  // One visit of run k: times every stage as planned; with `measure` (the first round) also
  // compares, counts and writes the images into its record.
  const auto visit = [&](std::size_t k, bool measure) {
    const RunRecord & planned = plan[k];
    RunRecord &       run = runs[k];
    Rounds &          t = times[k];
    if (planned.scheme == "render")
    {
      if (measure && sweepReference.pixels.empty())
      {
        // Converged: a quarter of the finest step, pre-integrated.
        RenderSettings converged = settings.render;
        converged.step = *std::min_element(settings.sweepSteps.begin(), settings.sweepSteps.end()) / 4;
        converged.preIntegration = true;
        std::vector<double> untimed;
        sweepReference = renderer.Render(original, converged, untimed);
        result.sweepReferenceLabel = "step-" + Number(converged.step) + "-pi-on-converged";
        WriteImages(folder, result.sweepReferenceLabel, sweepReference, nullptr, nullptr, settings.background);
      }
      RenderSettings sweep = settings.render;
      sweep.step = planned.step;
      sweep.preIntegration = planned.preIntegration;
      const RgbaImage image = renderer.Render(original, sweep, t.render);
      t.total.push_back(t.render.back());
      if (!measure)
      {
        return;
      }
      const ImageDifference d =
        CompareImages(sweepReference.pixels.data(), image.pixels.data(), image.width * image.height, settings.background);
      Measure(run, d);
      run.achievedRatio = result.losslessRatio;
      run.bytesRead = lossless.MetadataBytes() + lossless.DataBytes();
      run.volumePsnr = std::numeric_limits<double>::infinity();
      WriteImages(folder, run.label, image, &d, nullptr, settings.background);
      return;
    }
    const SidecarReader & reader = planned.quantization.empty() ? lossless : wqReader(planned.quantization);
    SelectionRequest      request = base;
    request.scheme = SelectionScheme(planned.scheme);
    request.precisionLayers = UsesPrecisionLayers(planned.scheme);
    request.ratio = planned.targetRatio > 0 ? planned.targetRatio : 1;
    request.occlusion = planned.occlusion ? OcclusionMode::On : OcclusionMode::Off;
    SelectionOutcome outcome;
    t.select.push_back(Milliseconds([&] {
      if (request.scheme != LodScheme::VirtuallyLossless)
      {
        outcome = selector(reader, planned.scheme).Select(request);
        return;
      }
      LodSelector                   hq(reader);
      const VirtuallyLosslessResult found =
        SearchVirtuallyLossless(reader, hq, request, camera, settings.render, settings.background);
      outcome = found.outcome;
      outcome.note = "HQ's target " + Number(found.ratio) + ":1 found in " + CountText(found.probes, "render");
    }));
    std::uint64_t blockBytes = 0;
    t.decode.push_back(Milliseconds([&] { blockBytes = DecodeSelection(reader, outcome.selection, decoded.data()); }));
    const RgbaImage image = renderer.Render(decoded, settings.render, t.render);
    t.total.push_back(t.select.back() + t.decode.back() + t.render.back());
    MultiresolutionVolume resident;
    UpdateMultiresolutionVolume(reader, outcome.selection, resident);
    RenderSettings fixed = settings.render, adaptive = settings.render;
    fixed.adaptiveSampling = false;
    adaptive.adaptiveSampling = true;
    const RgbaImage interblockAdaptive = renderer.Render(resident, adaptive, t.adaptive);
    const RgbaImage interblockFixed = renderer.Render(resident, fixed, t.fixed);
    if (!measure)
    {
      return;
    }
    run.residentBytes = resident.MemoryBytes();
    run.step = settings.render.step;
    run.preIntegration = settings.render.preIntegration;
    run.occlusion = outcome.occlusionUsed;
    run.achievedRatio = outcome.achievedRatio;
    run.bytesRead = reader.MetadataBytes() + blockBytes;
    run.distribution = outcome.selection.distribution.FinestFirst();
    run.reducedPrecision = outcome.selection.ReducedPrecisionCount();
    run.note = outcome.note;
    run.volumePsnr = CompareVolumes(original.data(), decoded.data(), original.size()).psnr;
    if (reference.pixels.empty())
    {
      reference = image; // the full run comes first
      result.crop = ChooseCrop(reference, settings.background);
    }
    const auto compare = [&](const RgbaImage & other) {
      return CompareImages(reference.pixels.data(), other.pixels.data(), other.width * other.height, settings.background);
    };
    const ImageDifference d = compare(image);
    Measure(run, d);
    for (auto [render, other] : { std::pair{ &run.interblockAdaptive, &interblockAdaptive },
                                  std::pair{ &run.interblockFixed, &interblockFixed } })
    {
      const ImageDifference m = compare(*other);
      render->deltaERms = m.rmsDeltaE;
      render->deltaE6 = m.fractionAbove6;
      render->maxDeltaE = m.maxDeltaE;
    }
    const bool panel = run.label == "full" || run.label == "virtually-lossless" || run.scheme == "uni" ||
                       run.scheme == "wq" || run.targetRatio == result.panelRatio;
    WriteImages(folder, run.label, image, run.label == "full" ? nullptr : &d, panel ? &result.crop : nullptr,
                settings.background);
  };

  const unsigned minimumRounds = std::max(1u, settings.repeats);
  const unsigned mostRounds = std::max(minimumRounds, settings.mostRepeats > 0 ? settings.mostRepeats : 2 * minimumRounds);
  // The plotted times decide (a stage of a millisecond spreads widely and matters little).
  const auto spreadLarge = [&] {
    return std::any_of(times.begin(), times.end(), [](const Rounds & t) {
      return Timing::Of(t.total).Spread() > kLargeSpread || Timing::Of(t.adaptive).Spread() > kLargeSpread;
    });
  };
  result.loadBefore = LoadAverage();
  unsigned round = 0;
  for (; round < minimumRounds || (round < mostRounds && spreadLarge()); ++round)
  {
    for (std::size_t k = 0; k < runs.size(); ++k)
    {
      visit(k, round == 0);
      if (settings.progress)
      {
        // The rounds asked for fill 90%; rounds added for a large spread the rest.
        const double within = double(k + 1) / double(runs.size());
        settings.progress(round < minimumRounds
                            ? 0.9 * (double(round) + within) / double(minimumRounds)
                            : 0.9 + 0.1 * (double(round - minimumRounds) + within) / double(std::max(1u, mostRounds - minimumRounds)));
      }
    }
  }
  result.loadAfter = LoadAverage();
  result.rounds = round;
  for (std::size_t k = 0; k < runs.size(); ++k)
  {
    RunRecord & run = runs[k];
    run.select = Timing::Of(times[k].select);
    run.decode = Timing::Of(times[k].decode);
    run.render = Timing::Of(times[k].render);
    run.total = Timing::Of(times[k].total);
    run.interblockAdaptive.render = Timing::Of(times[k].adaptive);
    run.interblockFixed.render = Timing::Of(times[k].fixed);
  }
  result.runs = std::move(runs);
  return result;
}

} // namespace tfad
