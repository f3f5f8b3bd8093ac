#include "tfadVirtuallyLosslessSearch.h"

#include "tfadRayGeometry.h"
#include "tfadSelectionDecoding.h"
#include "tfadVolumeRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace tfad
{
namespace
{
/** One probe: an HQ selection (with its repairs) and what its render showed. */
struct Probe
{
  SelectionOutcome outcome;
  ImageDifference  difference;
  bool             feasible = false;
};
} // namespace

std::vector<std::size_t>
BlocksAlongRay(const ImageGeometry & geometry, const BlockGrid & grid, const Ray & ray)
{
  const glm::dvec3 a = geometry.ContinuousIndex(ray.origin);
  const glm::dvec3 b = geometry.ContinuousIndex(ray.origin + ray.direction) - a;
  const glm::dvec3 size(geometry.size[0], geometry.size[1], geometry.size[2]);
  const LineSpan   inside = ClipLineToBox(a, b, glm::dvec3(-0.5), size - 0.5);
  if (inside.Empty())
  {
    return {};
  }
  const double enter = inside.enter, leave = inside.exit;
  std::vector<std::size_t> blocks;
  const double             step = 0.5 / std::max({ std::abs(b[0]), std::abs(b[1]), std::abs(b[2]) });
  const auto &             counts = grid.BlockCounts();
  for (double t = enter; t <= leave; t += step)
  {
    const glm::dvec3 p = a + t * b;
    std::array<std::size_t, 3> lowBlock{}, highBlock{};
    for (std::size_t axis = 0; axis < 3; ++axis)
    {
      const double      clamped = std::clamp(p[int(axis)], 0.0, double(geometry.size[axis] - 1));
      const std::size_t below = std::size_t(clamped), above = std::min(below + 1, geometry.size[axis] - 1);
      lowBlock[axis] = below / kBlockSide;
      highBlock[axis] = above / kBlockSide;
    }
    for (std::size_t z = lowBlock[2]; z <= highBlock[2]; ++z)
      for (std::size_t y = lowBlock[1]; y <= highBlock[1]; ++y)
        for (std::size_t x = lowBlock[0]; x <= highBlock[0]; ++x)
          blocks.push_back((z * counts[1] + y) * counts[0] + x);
  }
  std::sort(blocks.begin(), blocks.end());
  blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
  return blocks;
}

namespace
{
/** \brief The search's state: the selector, the reference render, and the counts it reports. */
class Search
{
public:
  Search(const SidecarReader & reader, LodSelector & selector, SelectionRequest request, const Camera & camera,
         const RenderSettings & settings, const std::array<double, 3> & background,
         const VirtuallyLosslessLimits & limits, const ProgressCallback & progress)
    : m_Reader(reader), m_Selector(selector), m_Request(std::move(request)), m_Camera(camera), m_Settings(settings)
    , m_Background(background), m_Limits(limits), m_Progress(progress), m_Rays(camera, settings.width, settings.height)
  {}

  VirtuallyLosslessResult Run();

private:
  /** A selection of the request; every selection's stage times count toward the result's. */
  SelectionOutcome Select();
  RgbaImage        Render(const SelectionOutcome & outcome);
  /** HQ at `ratio`, rendered, and repaired where a few pixels are beyond max ΔE. */
  Probe            ProbeAt(double ratio);
  /** Reads every block the rays of the pixels above max ΔE reach at L16 exact; how many it raised. */
  std::size_t      RepairBadPixels(Probe & probe);
  void             Report(double fraction) const;

  const SidecarReader &           m_Reader;
  LodSelector &                   m_Selector;
  SelectionRequest                m_Request;
  const Camera &                  m_Camera;
  const RenderSettings &          m_Settings;
  const std::array<double, 3> &   m_Background;
  const VirtuallyLosslessLimits & m_Limits;
  const ProgressCallback &        m_Progress;
  const PixelRays                 m_Rays;
  MultiresolutionVolume           m_Volume;
  RgbaImage                       m_Reference;
  unsigned                        m_Probes = 0;
  double                          m_SignificanceMs = 0, m_OcclusionMs = 0, m_QueueMs = 0;
};

SelectionOutcome
Search::Select()
{
  SelectionOutcome outcome = m_Selector.Select(m_Request);
  m_SignificanceMs += outcome.significanceMs, m_OcclusionMs += outcome.occlusionMs, m_QueueMs += outcome.queueMs;
  return outcome;
}

RgbaImage
Search::Render(const SelectionOutcome & outcome)
{
  UpdateMultiresolutionVolume(m_Reader, outcome.selection, m_Volume);
  ++m_Probes;
  return VolumeRenderer(m_Volume, m_Reader.Header().geometry, m_Request.transferFunction, m_Reader.Header().encoding, m_Settings)
    .Render(m_Camera);
}

void
Search::Report(double fraction) const
{
  if (m_Progress)
  {
    m_Progress(fraction);
  }
}

std::size_t
Search::RepairBadPixels(Probe & p)
{
  LevelSelection & selection = p.outcome.selection;
  std::size_t      raised = 0;
  for (std::size_t n = 0; n < p.difference.deltaE.size(); ++n)
  {
    if (p.difference.deltaE[n] <= m_Limits.maxDeltaE)
    {
      continue;
    }
    const Ray ray = m_Rays(double(n % m_Settings.width), double(n / m_Settings.width));
    for (std::size_t block : BlocksAlongRay(m_Reader.Header().geometry, m_Reader.Grid(), ray))
    {
      const BlockState state = selection.StateOf(block);
      if (state.level == Level::Discarded || state == BlockState{ Level::L16, kExactPrecision })
      {
        continue;
      }
      selection.dataBytes += m_Reader.PrefixLength(block, Level::L16, kExactPrecision) -
                             m_Reader.PrefixLength(block, state.level, state.precision);
      selection.Set(block, { Level::L16, kExactPrecision });
      ++raised;
    }
  }
  if (raised > 0)
  {
    selection.Count();
    p.outcome.bytes = m_Reader.MetadataBytes() + selection.dataBytes;
    p.outcome.achievedRatio = RatioAgainstTwelveBits(m_Reader.Header().geometry.VoxelCount(), p.outcome.bytes);
  }
  return raised;
}

Probe
Search::ProbeAt(double ratio)
{
  // The pixels above the ΔE limit are few: the blocks their rays reach are read exactly, and
  // the probe is rendered again (they also carry much of the RMS; beyond twice its limit a
  // probe is not repaired).
  m_Request.ratio = ratio;
  Probe p;
  p.outcome = Select();
  for (unsigned repair = 0;; ++repair)
  {
    const RgbaImage image = Render(p.outcome);
    p.difference = CompareImages(m_Reference.pixels.data(), image.pixels.data(), m_Settings.width * m_Settings.height, m_Background);
    p.feasible = p.difference.rmsDeltaE <= m_Limits.rmsDeltaE && p.difference.maxDeltaE <= m_Limits.maxDeltaE;
    if (p.feasible || p.difference.rmsDeltaE > 2 * m_Limits.rmsDeltaE || repair == m_Limits.repairs || RepairBadPixels(p) == 0)
    {
      break;
    }
  }
  p.difference.deltaE.clear();
  return p;
}

VirtuallyLosslessResult
Search::Run()
{
  const auto start = std::chrono::steady_clock::now();
  m_Request.scheme = LodScheme::Full;
  const SelectionOutcome full = Select();
  m_Reference = Render(full);
  Report(0.1);
  m_Request.scheme = LodScheme::HighQuality;
  // The lossless ratio is virtually lossless by definition; double until a probe fails.
  Probe best;
  best.outcome = full;
  best.feasible = true;
  double           low = full.achievedRatio, high = 0;
  constexpr double kHighestRatio = 4096;
  int              doublings = 0; // each takes half of what is left of 40% of the progress; the bisections the last half
  for (double ratio = 2 * low; ratio <= kHighestRatio; ratio *= 2)
  {
    Probe p = ProbeAt(ratio);
    Report(0.1 + 0.4 * (1 - std::pow(0.5, ++doublings)));
    if (!p.feasible)
    {
      high = ratio;
      break;
    }
    best = std::move(p);
    low = ratio;
  }
  for (unsigned k = 0; high > 0 && k < m_Limits.bisections; ++k)
  {
    const double middle = std::sqrt(low * high);
    Probe        p = ProbeAt(middle);
    Report(0.5 + 0.5 * double(k + 1) / double(m_Limits.bisections));
    if (p.feasible)
    {
      best = std::move(p);
      low = middle;
    }
    else
    {
      high = middle;
    }
  }
  VirtuallyLosslessResult result;
  result.outcome = std::move(best.outcome);
  result.outcome.significanceMs = m_SignificanceMs;
  result.outcome.occlusionMs = m_OcclusionMs;
  result.outcome.queueMs = m_QueueMs;
  result.ratio = low; // HQ's target; the repairs may have read more
  result.probe = std::move(best.difference);
  result.probes = m_Probes;
  result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  Report(1);
  return result;
}
} // namespace

VirtuallyLosslessResult
SearchVirtuallyLossless(const SidecarReader & reader, LodSelector & selector, SelectionRequest request,
                        const Camera & camera, const RenderSettings & settings, const std::array<double, 3> & background,
                        const VirtuallyLosslessLimits & limits, const ProgressCallback & progress)
{
  if (!(limits.rmsDeltaE > 0) || !(limits.maxDeltaE > 0))
  {
    throw std::invalid_argument("virtually lossless: the limits must be positive");
  }
  return Search(reader, selector, std::move(request), camera, settings, background, limits, progress).Run();
}

} // namespace tfad
