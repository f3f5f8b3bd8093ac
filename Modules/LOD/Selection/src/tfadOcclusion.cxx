#include "tfadOcclusion.h"

#include "tfadParallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tfad
{
std::vector<BlockOpacity>
EstimateBlockOpacity(const std::vector<BlockMetadata> & metadata, const TransferFunctionContent & content,
                     double renderStep)
{
  std::vector<BlockOpacity> result(metadata.size());
  constexpr int             w = BlockMetadata::kSegmentWidth;
  // Opacity per render sample for every stored value, once.
  std::vector<double> sampleAlpha(std::size_t(content.High() - content.Low() + 1));
  for (int v = content.Low(); v <= content.High(); ++v)
  {
    sampleAlpha[std::size_t(v - content.Low())] = 1 - std::pow(1 - std::min(content.AlphaAt(v), 0.99999), renderStep);
  }
  for (std::size_t b = 0; b < metadata.size(); ++b)
  {
    const BlockMetadata & m = metadata[b];
    double                voxels = 0, nonZero = 0, alphaSum = 0;
    for (std::size_t k = 0; k < m.segmentCount; ++k)
    {
      const HistogramSegment & segment = m.segments[k];
      for (int start = segment.low; start <= segment.high; start += w)
      {
        const int    end = std::min(segment.high, start + w - 1);
        const double count = segment.Height() * double(end - start + 1);
        const double alpha = sampleAlpha[std::size_t(std::clamp((start + end) / 2, content.Low(), content.High()) - content.Low())];
        voxels += count;
        if (alpha > 0)
        {
          nonZero += count;
          alphaSum += count * alpha;
        }
      }
    }
    if (nonZero > 0)
    {
      result[b] = { float(alphaSum / nonZero), float(nonZero / voxels) };
    }
  }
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
                 const glm::dvec3 & viewDirection, const OcclusionParameters & parameters, double renderStep)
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
  const glm::dvec3 helper = std::abs(direction[0]) < 0.9 ? glm::dvec3{ 1, 0, 0 } : glm::dvec3{ 0, 1, 0 };
  const glm::dvec3 u = glm::normalize(glm::cross(direction, helper)), v = glm::cross(direction, u);
  constexpr double rayStep = 0.25, raySpacing = 0.5;
  // Render samples per unit of ray length through a block: n = block side / render step.
  const double samplesPerUnit = 1.0 / (unitsPerMm * renderStep);
  const auto   count = static_cast<long>(std::ceil(radius / raySpacing));
  // Rays go in a fixed number of bands, each with sums of its own added up in order at the
  // end: the weights are the same for any thread count.
  constexpr std::size_t            kBands = 8;
  std::vector<std::vector<double>> lightSums(kBands), sampleCounts(kBands);
  const long                       rows = 2 * count + 1;
  ParallelFor(0, kBands, [&](std::size_t band) {
    std::vector<double> & lightSum = lightSums[band];
    std::vector<double> & samples = sampleCounts[band];
    lightSum.assign(blocks, 0);
    samples.assign(blocks, 0);
    for (long row = long(band) * rows / long(kBands); row < long(band + 1) * rows / long(kBands); ++row)
    {
      const long i = row - count;
      for (long j = -count; j <= count; ++j)
      {
        const glm::dvec3 origin = centre + (double(i) * raySpacing) * u + (double(j) * raySpacing) * v - radius * direction;
        double        light = 1.0;
        std::size_t   current = blocks; // the block the ray is in; none yet
        double        stepsInBlock = 0;
        // Leaving a block attenuates the light by what the ray crossed of it.
        const auto leave = [&] {
          if (current == blocks)
          {
            return;
          }
          const BlockOpacity & o = opacity[current];
          if (o.fractionNonZero > 0 && light > 0)
          {
            light *= Transmittance(o, parameters, samplesPerUnit * rayStep * stepsInBlock);
            light = light < 1e-6 ? 0.0 : light;
          }
          current = blocks;
        };
        // Only the lattice points inside the grid's box matter (blocks in the dark count too).
        double enter = 0, exit = 2 * radius;
        for (int a = 0; a < 3; ++a)
        {
          if (std::abs(direction[a]) < 1e-12)
          {
            if (origin[a] < 0 || origin[a] >= extent[a])
            {
              exit = -1;
            }
            continue;
          }
          const double t0 = -origin[a] / direction[a], t1 = (extent[a] - origin[a]) / direction[a];
          enter = std::max(enter, std::min(t0, t1));
          exit = std::min(exit, std::max(t0, t1));
        }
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
          // I_in is the light entering the block; each step adds it once, which weighs a
          // ray by its path length through the block.
          lightSum[b] += light;
          samples[b] += 1;
          stepsInBlock += 1;
        }
      }
    }
  });
  std::vector<double> lightSum(blocks, 0), samples(blocks, 0);
  for (std::size_t band = 0; band < kBands; ++band)
  {
    for (std::size_t b = 0; b < blocks; ++b)
    {
      lightSum[b] += lightSums[band][b];
      samples[b] += sampleCounts[band][b];
    }
  }
  std::vector<float> weights(blocks, 1.0f);
  for (std::size_t b = 0; b < blocks; ++b)
  {
    if (samples[b] > 0)
    {
      weights[b] = float(lightSum[b] / samples[b]);
    }
  }
  return weights;
}

} // namespace tfad
