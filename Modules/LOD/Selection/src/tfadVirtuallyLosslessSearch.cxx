#include "tfadVirtuallyLosslessSearch.h"

#include "tfadSelectionDecoding.h"
#include "tfadVolumeRenderer.h"
#include "tfadRayGeometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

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
      const double      inside = std::clamp(p[int(axis)], 0.0, double(geometry.size[axis] - 1));
      const std::size_t below = std::size_t(inside), above = std::min(below + 1, geometry.size[axis] - 1);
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

VirtuallyLosslessResult
SearchVirtuallyLossless(const SidecarReader & reader, LodSelector & selector, SelectionRequest request,
                        const Camera & camera, const RenderSettings & settings, const std::array<double, 3> & background,
                        const VirtuallyLosslessLimits & limits, const ProgressCallback & progress)
{
  if (!(limits.rmsDeltaE > 0) || !(limits.maxDeltaE > 0))
  {
    throw std::invalid_argument("virtually lossless: the limits must be positive");
  }
  const auto            start = std::chrono::steady_clock::now();
  const ImageGeometry & geometry = reader.Header().geometry;
  const auto &          tf = request.transferFunction;

  VirtuallyLosslessResult result;
  MultiresolutionVolume   volume;
  // Every selection's stages count: the first one measures HQ's significance, the later ones reuse it.
  double     significanceMs = 0, occlusionMs = 0, queueMs = 0;
  const auto select = [&] {
    SelectionOutcome outcome = selector.Select(request);
    significanceMs += outcome.significanceMs, occlusionMs += outcome.occlusionMs, queueMs += outcome.queueMs;
    return outcome;
  };
  const auto report = [&](double fraction) {
    if (progress)
    {
      progress(fraction);
    }
  };
  const auto              render = [&](const SelectionOutcome & outcome) {
    UpdateMultiresolutionVolume(reader, outcome.selection, volume);
    ++result.probes;
    return VolumeRenderer(volume, geometry, tf, reader.Header().encoding, settings).Render(camera);
  };

  request.scheme = LodScheme::Full;
  const SelectionOutcome full = select();
  const RgbaImage        reference = render(full);
  report(0.1);
  const std::size_t      pixels = settings.width * settings.height;

  request.scheme = LodScheme::HighQuality;
  const PixelRays rays(camera, settings.width, settings.height);
  const double    rmsLimit = limits.rmsDeltaE, maxLimit = limits.maxDeltaE;
  // The pixels above the ΔE limit are few: the blocks their rays reach are read exactly, and
  // the probe is rendered again (they also carry much of the RMS; beyond twice its limit a
  // probe is not repaired).
  const auto probe = [&](double ratio) {
    request.ratio = ratio;
    Probe p;
    p.outcome = select();
    for (unsigned repair = 0;; ++repair)
    {
      const RgbaImage image = render(p.outcome);
      p.difference = CompareImages(reference.pixels.data(), image.pixels.data(), pixels, background);
      p.feasible = p.difference.rmsDeltaE <= rmsLimit && p.difference.maxDeltaE <= maxLimit;
      if (p.feasible || p.difference.rmsDeltaE > 2 * rmsLimit || repair == limits.repairs)
      {
        break;
      }
      LevelSelection & selection = p.outcome.selection;
      std::size_t      raised = 0;
      for (std::size_t n = 0; n < p.difference.deltaE.size(); ++n)
      {
        if (p.difference.deltaE[n] <= maxLimit)
        {
          continue;
        }
        const Ray ray = rays(double(n % settings.width), double(n / settings.width));
        for (std::size_t block : BlocksAlongRay(geometry, reader.Grid(), ray))
        {
          const BlockState state = selection.StateOf(block);
          if (state.level == Level::Discarded || state == BlockState{ Level::L16, kExactPrecision })
          {
            continue;
          }
          selection.dataBytes += reader.PrefixLength(block, Level::L16, kExactPrecision) -
                                 reader.PrefixLength(block, state.level, state.precision);
          selection.Set(block, { Level::L16, kExactPrecision });
          ++raised;
        }
      }
      if (raised == 0)
      {
        break;
      }
      selection.Count();
      p.outcome.bytes = reader.MetadataBytes() + selection.dataBytes;
      p.outcome.achievedRatio = RatioAgainstTwelveBits(geometry.VoxelCount(), p.outcome.bytes);
    }
    p.difference.deltaE.clear();
    return p;
  };

  // The lossless ratio is virtually lossless by definition; double until a probe fails.
  Probe  best;
  best.outcome = full;
  best.feasible = true;
  double low = full.achievedRatio, high = 0;
  constexpr double kHighestRatio = 4096;
  int              doublings = 0; // each takes half of what is left of 40% of the progress; the bisections the last half
  for (double ratio = 2 * low; ratio <= kHighestRatio; ratio *= 2)
  {
    Probe p = probe(ratio);
    report(0.1 + 0.4 * (1 - std::pow(0.5, ++doublings)));
    if (!p.feasible)
    {
      high = ratio;
      break;
    }
    best = std::move(p);
    low = ratio;
  }
  for (unsigned k = 0; high > 0 && k < limits.bisections; ++k)
  {
    const double middle = std::sqrt(low * high);
    Probe        p = probe(middle);
    report(0.5 + 0.5 * double(k + 1) / double(limits.bisections));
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
  result.outcome = std::move(best.outcome);
  result.outcome.significanceMs = significanceMs;
  result.outcome.occlusionMs = occlusionMs;
  result.outcome.queueMs = queueMs;
  report(1);
  result.ratio = low; // HQ's target; the repairs may have read more
  result.probe = std::move(best.difference);
  result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

} // namespace tfad
