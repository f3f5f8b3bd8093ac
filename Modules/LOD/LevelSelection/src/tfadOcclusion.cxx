#include "tfadOcclusion.h"

#include "tfadParallel.h"
#include "tfadRayGeometry.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <utility>

namespace tfad
{
namespace
{
constexpr double kLightUnit = 4294967296.0; // 2^32: a step's light to 2^-32

/** The opacity of one render step of a value whose TF opacity per mm is `alphaPerMm`. */
double
StepAlpha(double alphaPerMm, double renderStep)
{
  return 1 - std::pow(1 - std::min(alphaPerMm, 0.99999), renderStep);
}

/** \brief The weights of a sweep of rays: for each ray (i, j), i and j in [-count, count],
 *  `march(i, j, light, steps)` adds each step's light (in kLightUnit) and count to its block.
 *
 * Rays go in bands of rows, four per thread (rows through tissue take longer than rows through
 * air, so one band per thread left one thread waiting), each with sums of its own per block: the
 * light in fixed point and the steps, integers, so their total is the same in any order and the
 * weights the same for any thread count. A block's weight is its light over its steps, raised to
 * `exponent`; 1 where no ray stepped.
 */
template <typename TMarch>
std::vector<float>
MeanLightOfRays(std::size_t blocks, long count, OcclusionWorkspace * workspace, double exponent, const TMarch & march)
{
  const std::size_t    bands = std::min<std::size_t>(4 * ThreadCount(), 32);
  OcclusionWorkspace   local;
  OcclusionWorkspace & work = workspace ? *workspace : local;
  work.light.assign(bands * blocks, 0); // reuses the workspace's pages: a viewpoint change faults none
  work.steps.assign(bands * blocks, 0);
  const long rows = 2 * count + 1;
  ParallelFor(0, bands, [&](std::size_t band) {
    std::uint64_t * light = work.light.data() + band * blocks;
    std::uint32_t * steps = work.steps.data() + band * blocks;
    for (long row = long(band) * rows / long(bands); row < long(band + 1) * rows / long(bands); ++row)
      for (long column = -count; column <= count; ++column)
        march(row - count, column, light, steps);
  });
  std::vector<float> weights(blocks, 1.0f);
  ParallelFor(0, blocks, [&](std::size_t b) {
    std::uint64_t lightSum = 0, stepSum = 0;
    for (std::size_t band = 0; band < bands; ++band)
    {
      lightSum += work.light[band * blocks + b];
      stepSum += work.steps[band * blocks + b];
    }
    if (stepSum > 0)
    {
      weights[b] = float(std::pow(double(lightSum) / kLightUnit / double(stepSum), exponent));
    }
  });
  return weights;
}

/** Where origin + t direction (t >= 0) is inside the box [low, high): {enter, exit}, exit < enter if never. */
std::pair<double, double>
Crossing(const glm::dvec3 & origin, const glm::dvec3 & direction, const glm::dvec3 & low, const glm::dvec3 & high)
{
  const LineSpan span = ClipLineToBox(origin, direction, low, high, { 0, std::numeric_limits<double>::infinity() });
  return { span.enter, span.exit };
}
} // namespace

std::vector<BlockOpacity>
EstimateBlockOpacity(const std::vector<BlockMetadata> & metadata, const TransferFunctionContent & content,
                     double renderStep)
{
  std::vector<BlockOpacity> result(metadata.size());
  // Over the stored values: the opacity per render sample summed, and the values with any,
  // so a histogram segment (its count spread evenly over its values) takes O(1).
  const auto          values = std::size_t(content.High() - content.Low() + 1);
  std::vector<double> alphaBefore(values + 1, 0.0), opaqueBefore(values + 1, 0.0);
  for (std::size_t n = 0; n < values; ++n)
  {
    const double alpha = StepAlpha(content.AlphaAt(content.Low() + int(n)), renderStep);
    alphaBefore[n + 1] = alphaBefore[n] + alpha;
    opaqueBefore[n + 1] = opaqueBefore[n] + (alpha > 0 ? 1.0 : 0.0);
  }
  const auto index = [&](int stored) { return std::size_t(std::clamp(stored, content.Low(), content.High()) - content.Low()); };
  ParallelFor(0, metadata.size(), [&](std::size_t b) {
    const BlockMetadata & m = metadata[b];
    if (content.Classify(m.minimum, m.maximum) == BlockClass::NoContent)
    {
      return; // transparent: nothing to pass or stop
    }
    double voxels = 0, nonZero = 0, alphaSum = 0;
    for (std::size_t k = 0; k < m.segmentCount; ++k)
    {
      const HistogramSegment & segment = m.segments[k];
      const std::size_t        low = index(segment.low), high = index(segment.high) + 1;
      voxels += double(segment.count);
      nonZero += segment.Height() * (opaqueBefore[high] - opaqueBefore[low]);
      alphaSum += segment.Height() * (alphaBefore[high] - alphaBefore[low]);
    }
    if (nonZero > 0)
    {
      result[b] = { float(alphaSum / nonZero), float(nonZero / voxels) };
    }
  });
  return result;
}

double
Transmittance(const BlockOpacity & o, const OcclusionParameters & parameters, double samples)
{
  const double base = std::max(0.0, 1 - parameters.cAlpha * double(o.alphaNonZero));
  const double throughOpaque = std::pow(base, parameters.cN * samples * double(o.fractionNonZero));
  return 1 - double(o.fractionNonZero) + double(o.fractionNonZero) * throughOpaque;
}

std::vector<float>
OcclusionWeights(const BlockGrid & grid, const ImageGeometry & geometry, const std::vector<BlockOpacity> & opacity,
                 const glm::dvec3 & viewDirection, const OcclusionParameters & parameters, double renderStep,
                 OcclusionWorkspace * workspace)
{
  const std::size_t blocks = grid.BlockCount();
  // Work in block-index space, where a block is a unit cube; mm only for the sample counts.
  glm::dvec3 direction{};
  for (int a = 0; a < 3; ++a)
  {
    direction[a] = glm::dot(viewDirection, geometry.axes[a]) / (double(kBlockSide) * geometry.spacing[a]); // blocks per mm
  }
  const double unitsPerMm = glm::length(direction);
  direction = glm::normalize(direction);
  const auto & counts = grid.BlockCounts();
  const glm::dvec3 extent{ double(counts[0]), double(counts[1]), double(counts[2]) };
  const glm::dvec3 centre = 0.5 * extent;
  const double  radius = 0.5 * glm::length(extent);
  // An orthonormal frame for the plane of ray origins.
  const std::pair<glm::dvec3, glm::dvec3> axes = PerpendicularAxes(direction);
  const glm::dvec3                        u = axes.first, v = axes.second;
  constexpr double rayStep = 0.25, raySpacing = 0.5;
  // Render samples per unit of ray length through a block: n = block side / render step.
  const double samplesPerUnit = 1.0 / (unitsPerMm * renderStep);
  const auto   count = static_cast<long>(std::ceil(radius / raySpacing));
  return MeanLightOfRays(blocks, count, workspace, 1.0, [&](long i, long j, std::uint64_t * light, std::uint32_t * steps) {
    const glm::dvec3 origin = centre + (double(i) * raySpacing) * u + (double(j) * raySpacing) * v - radius * direction;
    double        incoming = 1.0;
    std::size_t   current = blocks; // the block the ray is in; none yet
    std::uint32_t stepsInBlock = 0;
    // I_in is the light entering a block; each step through it adds it once, which weighs
    // a ray by its path length through the block. Leaving, the ray adds its steps and
    // is attenuated by what it crossed.
    const auto leave = [&] {
      if (current == blocks)
      {
        return;
      }
      light[current] += std::uint64_t(incoming * kLightUnit) * stepsInBlock;
      steps[current] += stepsInBlock;
      const BlockOpacity & o = opacity[current];
      if (o.fractionNonZero > 0 && incoming > 0)
      {
        incoming *= Transmittance(o, parameters, samplesPerUnit * rayStep * double(stepsInBlock));
        incoming = incoming < 1e-6 ? 0.0 : incoming;
      }
      current = blocks;
    };
    // Only the lattice points inside the grid's box matter (blocks in the dark count too).
    const auto [enter, exit] = Crossing(origin, direction, glm::dvec3{}, extent);
    for (double t = std::ceil(enter / rayStep) * rayStep; t <= exit; t += rayStep)
    {
      const glm::dvec3 p = origin + t * direction;
      if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] >= extent[0] || p[1] >= extent[1] || p[2] >= extent[2])
      {
        leave();
        continue;
      }
      const std::size_t b = (std::size_t(p[2]) * counts[1] + std::size_t(p[1])) * counts[0] + std::size_t(p[0]);
      if (b != current)
      {
        leave();
        current = b;
        stepsInBlock = 0;
      }
      stepsInBlock += 1;
    }
    leave();
  });
}

StepOpacityTable::StepOpacityTable(const TransferFunctionContent & content, double renderStep)
  : m_Low(content.Low())
  , m_High(content.High())
  , m_ByValue(std::size_t(content.High() - content.Low() + 1))
{
  for (std::size_t n = 0; n < m_ByValue.size(); ++n)
  {
    m_ByValue[n] = static_cast<std::uint8_t>(std::lround(255 * StepAlpha(content.AlphaAt(m_Low + int(n)), renderStep)));
  }
}

void
StepOpacityTable::Apply(const std::int16_t * voxels, std::uint8_t * opacity) const
{
  for (std::size_t v = 0; v < kBlockVoxels; ++v)
  {
    opacity[v] = m_ByValue[std::size_t(std::clamp<int>(voxels[v], m_Low, m_High) - m_Low)];
  }
}

StepOpacityVolume::StepOpacityVolume(const std::vector<bool> & mayBeOpaque)
  : m_SlotOf(mayBeOpaque.size(), kTransparent)
{
  std::uint32_t slots = 0;
  for (std::size_t b = 0; b < mayBeOpaque.size(); ++b)
  {
    if (mayBeOpaque[b])
    {
      m_SlotOf[b] = slots++;
    }
  }
  m_Voxels.assign(std::size_t(slots) * kBlockVoxels, 0);
}

namespace
{
/** The voxel nearest to a continuous index, clamped into the volume. */
std::array<std::size_t, 3>
NearestVoxel(const glm::dvec3 & p, const std::array<std::size_t, 3> & size)
{
  std::array<std::size_t, 3> voxel{};
  for (std::size_t axis = 0; axis < 3; ++axis)
  {
    // std::lround, which is a library call, for what the clamp keeps: halves away from zero for
    // p >= 0 (p - its truncation is exact there); every p < 0 clamps to 0 either way.
    const double x = p[int(axis)];
    const long   truncated = long(x);
    const long   nearest = truncated + long(x - double(truncated) >= 0.5);
    voxel[axis] = std::size_t(std::clamp<long>(nearest, 0, long(size[axis]) - 1));
  }
  return voxel;
}

/** \brief The steps of one of HQ's rays: step n is at start + (first + n step) perMm in
 *  continuous index, n < Count(), in the voxel nearest to it.
 *
 * Where a ray's light does not change (a transparent block, or no light left) it needs only the
 * number of its steps in the block; StepsInBlock finds it without visiting them.
 */
class RaySteps
{
public:
  RaySteps(const glm::dvec3 & start, const glm::dvec3 & perMm, std::pair<double, double> span, double step,
           const std::array<std::size_t, 3> & size, const std::array<std::size_t, 3> & blockCounts)
    : m_Start(start)
    , m_PerMm(perMm)
    , m_First(std::ceil(span.first / step) * step)
    , m_Step(step)
    , m_Size(size)
    , m_Counts(blockCounts)
  {
    // The steps with first + n step < exit; the estimate may be a rounding off.
    const double estimate = std::ceil((span.second - m_First) / step);
    m_Count = estimate > 0 ? std::size_t(estimate) : 0;
    while (m_Count > 0 && T(m_Count - 1) >= span.second)
      --m_Count;
    while (T(m_Count) < span.second)
      ++m_Count;
  }

  std::size_t                Count() const { return m_Count; }
  std::array<std::size_t, 3> VoxelAt(std::size_t n) const { return NearestVoxel(m_Start + T(n) * m_PerMm, m_Size); }
  std::size_t                BlockOf(const std::array<std::size_t, 3> & voxel) const
  {
    return ((voxel[2] / kBlockSide) * m_Counts[1] + voxel[1] / kBlockSide) * m_Counts[0] + voxel[0] / kBlockSide;
  }

  /** How many steps from n on (n included) lie in the block of step n's voxel, `voxel`. */
  std::size_t StepsInBlock(std::size_t n, const std::array<std::size_t, 3> & voxel) const
  {
    // Where the ray crosses a face of the block towards a neighbour: voxels round to nearest,
    // so the faces lie half a voxel before the next block's first voxel.
    double leave = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      const std::size_t low = voxel[std::size_t(a)] / kBlockSide * kBlockSide; // the block's first voxel
      if (m_PerMm[a] > 0 && low + kBlockSide < m_Size[std::size_t(a)])
        leave = std::min(leave, (double(low + kBlockSide) - 0.5 - m_Start[a]) / m_PerMm[a]);
      else if (m_PerMm[a] < 0 && low > 0)
        leave = std::min(leave, (double(low) - 0.5 - m_Start[a]) / m_PerMm[a]);
    }
    const double estimate = std::ceil((leave - m_First) / m_Step);
    std::size_t  end = estimate <= double(n)       ? n + 1
                       : estimate < double(m_Count) ? std::size_t(estimate)
                                                    : m_Count;
    // The estimate may be a rounding off; a ray's blocks follow one another (its voxels are
    // monotone along each axis), so checking the ends makes it exact.
    const std::size_t block = BlockOf(voxel);
    while (end > n + 1 && BlockOf(VoxelAt(end - 1)) != block)
      --end;
    while (end < m_Count && BlockOf(VoxelAt(end)) == block)
      ++end;
    return end - n;
  }

private:
  double T(std::size_t n) const { return m_First + double(n) * m_Step; }

  glm::dvec3                 m_Start, m_PerMm;
  double                     m_First, m_Step;
  std::array<std::size_t, 3> m_Size, m_Counts;
  std::size_t                m_Count = 0;
};
/** Adds a ray's light and steps to the blocks it passes (in kLightUnit): each step adds the light
 *  that reaches it, then the voxel's opacity attenuates it. */
void
MarchDecodedRay(const RaySteps & ray, const StepOpacityVolume & stepOpacity, const std::array<double, 256> & passes,
                std::size_t blocks, std::uint64_t * light, std::uint32_t * steps)
{
  double               transmittance = 1;
  // The block's light and steps are summed here while the ray stays in it, and added to the
  // shared sums when it leaves: a read-modify-write of memory per step chained step to step.
  std::size_t          current = blocks;
  const std::uint8_t * opacity = nullptr; // the current block's, nullptr where transparent
  std::uint64_t        lightInBlock = 0;
  std::uint32_t        stepsInBlock = 0;
  const auto           leave = [&] {
    if (current != blocks)
    {
      light[current] += lightInBlock;
      steps[current] += stepsInBlock;
    }
  };
  for (std::size_t n = 0; n < ray.Count();)
  {
    const std::array<std::size_t, 3> voxel = ray.VoxelAt(n);
    const std::size_t                block = ray.BlockOf(voxel);
    if (block != current)
    {
      leave();
      current = block;
      opacity = stepOpacity.Block(block);
      lightInBlock = 0;
      stepsInBlock = 0;
    }
    const std::uint64_t stepLight = std::uint64_t(transmittance * kLightUnit);
    if (transmittance == 0 || !opacity) // the light stays as it is to the block's end
    {
      const std::size_t rest = ray.StepsInBlock(n, voxel);
      lightInBlock += stepLight * rest;
      stepsInBlock += std::uint32_t(rest);
      n += rest;
      continue;
    }
    lightInBlock += stepLight;
    stepsInBlock += 1;
    const std::size_t inBlock =
      ((voxel[2] % kBlockSide) * kBlockSide + voxel[1] % kBlockSide) * kBlockSide + voxel[0] % kBlockSide;
    transmittance *= passes[opacity[inBlock]];
    transmittance = transmittance < 1e-6 ? 0.0 : transmittance;
    ++n;
  }
  leave();
}
} // namespace

std::vector<float>
DecodedOcclusionWeights(const BlockGrid & grid, const ImageGeometry & geometry, const StepOpacityVolume & stepOpacity,
                        const glm::dvec3 & viewDirection, double lightExponent, double renderStep,
                        OcclusionWorkspace * workspace)
{
  const std::size_t blocks = grid.BlockCount();
  const auto &      counts = grid.BlockCounts();
  // Rays laid out in mm (thick slices would space index-space rays far apart), marched in
  // continuous index: a ray's point at t mm is start + t perMm.
  glm::dvec3 perMm{};
  for (int a = 0; a < 3; ++a)
  {
    perMm[a] = glm::dot(viewDirection, geometry.axes[a]) / geometry.spacing[a];
  }
  glm::dvec3 low{ -0.5, -0.5, -0.5 }, high{};
  for (int a = 0; a < 3; ++a)
  {
    high[a] = double(geometry.size[std::size_t(a)]) - 0.5;
  }
  const glm::dvec3 corner = geometry.PhysicalPoint(low[0], low[1], low[2]);
  const glm::dvec3 centre = 0.5 * (corner + geometry.PhysicalPoint(high[0], high[1], high[2]));
  const double     radius = 0.5 * glm::length(geometry.PhysicalPoint(high[0], high[1], high[2]) - corner);
  const std::pair<glm::dvec3, glm::dvec3> axes = PerpendicularAxes(viewDirection);
  const glm::dvec3                        u = axes.first, v = axes.second;
  const double     spacing = kDecodedRaySpacing * std::min({ geometry.spacing[0], geometry.spacing[1], geometry.spacing[2] });
  const auto       count = static_cast<long>(std::ceil(radius / spacing));
  std::array<double, 256> passes{};
  for (std::size_t q = 0; q < passes.size(); ++q)
  {
    passes[q] = 1 - double(q) / 255;
  }
  return MeanLightOfRays(blocks, count, workspace, lightExponent,
                         [&](long row, long column, std::uint64_t * light, std::uint32_t * steps) {
    const glm::dvec3 start = geometry.ContinuousIndex(centre + (double(row) * spacing) * u +
                                                      (double(column) * spacing) * v - radius * viewDirection);
    const RaySteps ray(start, perMm, Crossing(start, perMm, low, high), renderStep, geometry.size, counts);
    MarchDecodedRay(ray, stepOpacity, passes, blocks, light, steps);
  });
}

} // namespace tfad
