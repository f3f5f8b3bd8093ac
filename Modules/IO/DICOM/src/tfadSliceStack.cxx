#include "tfadSliceStack.h"
#include "tfadDicomError.h"

#include "tfadMemoryLimit.h"
#include "tfadParallel.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
// Positions come as decimal strings with a few digits; below these they are the same.
constexpr double kPositionTolerance = 0.01;   // mm
constexpr double kRelativeSpacingTolerance = 0.01;

/** \brief Adds one slice's bilinear contribution at continuous pixel (x, y), scaled by `share`.
 *
 * Only data counts: pixels equal to `padding` carry no weight, like points outside the slice,
 * so padding never blends with tissue into values that occur nowhere in the source.
 */
void
AccumulateSlice(const std::int16_t * slice, std::size_t columns, std::size_t rows, double x, double y,
                std::optional<std::int16_t> padding, double share, double & sum, double & weight)
{
  constexpr double edge = 1e-6;
  if (x < -edge || y < -edge || x > double(columns - 1) + edge || y > double(rows - 1) + edge)
  {
    return;
  }
  x = std::clamp(x, 0.0, double(columns - 1));
  y = std::clamp(y, 0.0, double(rows - 1));
  const auto   i = std::min(static_cast<std::size_t>(x), columns > 1 ? columns - 2 : 0);
  const auto   j = std::min(static_cast<std::size_t>(y), rows > 1 ? rows - 2 : 0);
  const double fx = columns > 1 ? x - double(i) : 0, fy = rows > 1 ? y - double(j) : 0;
  const std::size_t i1 = columns > 1 ? i + 1 : i, j1 = rows > 1 ? j + 1 : j;
  for (const auto & [index, w] : { std::pair{ j * columns + i, (1 - fx) * (1 - fy) },
                                   std::pair{ j * columns + i1, fx * (1 - fy) },
                                   std::pair{ j1 * columns + i, (1 - fx) * fy }, std::pair{ j1 * columns + i1, fx * fy } })
  {
    if (w > 0 && !(padding && slice[index] == *padding))
    {
      sum += share * w * slice[index];
      weight += share * w;
    }
  }
}
} // namespace

bool
SliceStackGeometry::IsTilted() const
{
  for (const auto & offset : offsets)
  {
    if (std::hypot(offset[0], offset[1]) > kPositionTolerance)
    {
      return true;
    }
  }
  return false;
}

bool
SliceStackGeometry::IsUniform() const
{
  return largestDeviation <= std::max(kPositionTolerance, kRelativeSpacingTolerance * sliceSpacing);
}

ImageGeometry
SliceStackGeometry::NativeGeometry() const
{
  ImageGeometry geometry;
  geometry.size = { columns, rows, order.size() };
  geometry.spacing = { columnSpacing, rowSpacing, sliceSpacing };
  geometry.origin = firstPosition;
  geometry.axes = { rowAxis, columnAxis, normal };
  return geometry;
}

std::string
SliceStackGeometry::DescribeSpacing() const
{
  // Runs of equal steps, as they come: "20 steps of 4 mm, then 1 of 1.08 mm, then 15 of 7 mm".
  struct Run
  {
    double      step;
    std::size_t count;
  };
  std::vector<Run> runs;
  for (std::size_t k = 1; k < heights.size(); ++k)
  {
    const double step = heights[k] - heights[k - 1];
    if (!runs.empty() && std::abs(step - runs.back().step) <= std::max(kPositionTolerance, kRelativeSpacingTolerance * step))
    {
      ++runs.back().count;
    }
    else
    {
      runs.push_back({ step, 1 });
    }
  }
  std::ostringstream text;
  text.precision(4);
  text << "slice spacing is not uniform: ";
  constexpr std::size_t kMostRuns = 6;
  if (runs.size() <= kMostRuns)
  {
    for (std::size_t r = 0; r < runs.size(); ++r)
    {
      text << (r == 0 ? "" : ", then ") << runs[r].count << (r == 0 ? (runs[r].count == 1 ? " step" : " steps") : "")
           << " of " << runs[r].step << " mm";
    }
  }
  else
  {
    const auto [low, high] = std::minmax_element(runs.begin(), runs.end(), [](const Run & a, const Run & b) { return a.step < b.step; });
    text << "steps from " << low->step << " to " << high->step << " mm in " << runs.size() << " runs";
  }
  text << " (median " << sliceSpacing << " mm)";
  const double step = heights[deviationAt] - heights[deviationAt - 1];
  const long   missing = std::lround(step / sliceSpacing) - 1;
  if (missing > 0 && std::abs(step - double(missing + 1) * sliceSpacing) <= kRelativeSpacingTolerance * step + kPositionTolerance)
  {
    text << "; the " << step << " mm step between slices " << deviationAt - 1 << " and " << deviationAt << " looks like "
         << missing << " missing slice" << (missing > 1 ? "s" : "");
  }
  return text.str();
}

namespace
{
/** Refuses an orientation, spacing or position a stack cannot have (written so that NaN fails each test). */
void
RequireValidStack(const std::vector<glm::dvec3> & positions, const glm::dvec3 & rowAxis, const glm::dvec3 & columnAxis,
                  double columnSpacing, double rowSpacing)
{
  if (!(std::abs(glm::length(rowAxis) - 1) <= 1e-3 && std::abs(glm::length(columnAxis) - 1) <= 1e-3 &&
        std::abs(glm::dot(rowAxis, columnAxis)) <= 1e-3))
  {
    throw DicomError(DicomErrorCode::BadAttribute, "ImageOrientationPatient does not hold two orthogonal unit vectors");
  }
  if (!(columnSpacing > 0 && std::isfinite(columnSpacing) && rowSpacing > 0 && std::isfinite(rowSpacing)))
  {
    throw DicomError(DicomErrorCode::BadAttribute, "PixelSpacing must be positive and finite");
  }
  for (const glm::dvec3 & p : positions)
  {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    {
      throw DicomError(DicomErrorCode::BadAttribute, "ImagePositionPatient is not three finite numbers");
    }
  }
}

/** The slice spacing (the lower median of the steps: with a gap among few slices, the regular
 *  step wins) and the largest deviation from it. */
void
MeasureSpacing(SliceStackGeometry & stack)
{
  std::vector<double> steps;
  for (std::size_t k = 1; k < stack.heights.size(); ++k)
  {
    const double step = stack.heights[k] - stack.heights[k - 1];
    if (step < kPositionTolerance)
    {
      throw DicomError(DicomErrorCode::InconsistentSeries, "two slices lie at the same position (ordered slices " + std::to_string(k - 1) +
                               " and " + std::to_string(k) + ")");
    }
    steps.push_back(step);
  }
  std::vector<double> sorted = steps;
  const auto median = sorted.begin() + (sorted.size() - 1) / 2;
  std::nth_element(sorted.begin(), median, sorted.end());
  stack.sliceSpacing = *median;
  for (std::size_t k = 0; k < steps.size(); ++k)
  {
    const double deviation = std::abs(steps[k] - stack.sliceSpacing);
    if (deviation > stack.largestDeviation)
    {
      stack.largestDeviation = deviation;
      stack.deviationAt = k + 1;
    }
  }
}

/** The gantry tilt from the sideways step of the positions; refused beyond what scanners tilt. */
void
MeasureTilt(SliceStackGeometry & stack)
{
  const auto & last = stack.offsets.back();
  stack.tiltDegrees = std::atan2(std::hypot(last[0], last[1]), stack.heights.back()) * 180.0 / 3.14159265358979323846;
  if (stack.tiltDegrees > kMaximumTiltDegrees)
  {
    std::ostringstream text;
    text.precision(4);
    text << "the slice positions step " << std::hypot(last[0], last[1]) << " mm sideways over " << stack.heights.back()
         << " mm, a gantry tilt of " << stack.tiltDegrees << " degrees; more than " << kMaximumTiltDegrees
         << " degrees is refused (wrong ImagePositionPatient?)";
    throw DicomError(DicomErrorCode::InconsistentSeries, text.str());
  }
}
} // namespace

SliceStackGeometry
AnalyzeSliceStack(const std::vector<glm::dvec3> & positions, const glm::dvec3 & rowAxis, const glm::dvec3 & columnAxis,
                  double columnSpacing, double rowSpacing, std::size_t columns, std::size_t rows)
{
  if (positions.empty())
  {
    throw DicomError(DicomErrorCode::NoImages, "no slices");
  }
  RequireValidStack(positions, rowAxis, columnAxis, columnSpacing, rowSpacing);
  SliceStackGeometry stack;
  stack.rowAxis = glm::normalize(rowAxis);
  stack.columnAxis = glm::normalize(columnAxis);
  stack.normal = glm::normalize(glm::cross(rowAxis, columnAxis));
  stack.columnSpacing = columnSpacing;
  stack.rowSpacing = rowSpacing;
  stack.columns = columns;
  stack.rows = rows;
  stack.order.resize(positions.size());
  std::iota(stack.order.begin(), stack.order.end(), std::size_t{ 0 });
  std::stable_sort(stack.order.begin(), stack.order.end(), [&](std::size_t a, std::size_t b) {
    return glm::dot(positions[a], stack.normal) < glm::dot(positions[b], stack.normal);
  });
  stack.firstPosition = positions[stack.order.front()];
  for (std::size_t k : stack.order)
  {
    const glm::dvec3 d = positions[k] - stack.firstPosition;
    stack.heights.push_back(glm::dot(d, stack.normal));
    stack.offsets.push_back({ glm::dot(d, stack.rowAxis), glm::dot(d, stack.columnAxis) });
  }
  if (positions.size() == 1)
  {
    stack.sliceSpacing = 1.0; // nothing to measure; a conventional 1 mm
    return stack;
  }

  MeasureSpacing(stack);
  MeasureTilt(stack);
  return stack;
}

Volume<std::int16_t>
ResampleSliceStack(const SliceStackGeometry & stack, const std::vector<const std::int16_t *> & slices,
                   std::int16_t fill, std::optional<std::int16_t> padding)
{
  double lowRow = 0, highRow = 0, lowColumn = 0, highColumn = 0;
  for (const auto & offset : stack.offsets)
  {
    lowRow = std::min(lowRow, offset[0]);
    highRow = std::max(highRow, offset[0]);
    lowColumn = std::min(lowColumn, offset[1]);
    highColumn = std::max(highColumn, offset[1]);
  }
  // Sizes in double first: positions are decimal strings a file may set to anything.
  const std::array<double, 3> sizes{ double(stack.columns) + std::ceil((highRow - lowRow) / stack.columnSpacing - 1e-6),
                                     double(stack.rows) + std::ceil((highColumn - lowColumn) / stack.rowSpacing - 1e-6),
                                     std::round(stack.heights.back() / stack.sliceSpacing) + 1 };
  for (const double side : sizes)
  {
    if (!(side <= double(kMaximumResampledSide)))
    {
      std::ostringstream text;
      text << std::fixed << std::setprecision(0) << "the resampled grid would be " << sizes[0] << "x" << sizes[1] << "x" << sizes[2]
           << " voxels; at most " << kMaximumResampledSide << " per side (are the slice positions right?)";
      throw DicomError(DicomErrorCode::InconsistentSeries, text.str());
    }
  }
  Volume<std::int16_t> out;
  ImageGeometry &      g = out.geometry;
  const auto           planes = std::size_t(sizes[2]);
  g.size = { std::size_t(sizes[0]), std::size_t(sizes[1]), planes };
  RequireMemory({ g.size[0], g.size[1], g.size[2], sizeof(std::int16_t) },
                "the resampled grid (" + std::to_string(g.size[0]) + "x" + std::to_string(g.size[1]) + "x" +
                  std::to_string(g.size[2]) + ")");
  g.spacing = { stack.columnSpacing, stack.rowSpacing, stack.sliceSpacing };
  g.axes = { stack.rowAxis, stack.columnAxis, stack.normal };
  g.origin = stack.firstPosition + lowRow * stack.rowAxis + lowColumn * stack.columnAxis;
  out.voxels.assign(g.VoxelCount(), fill);

  const std::size_t planeSize = g.size[0] * g.size[1];
  ParallelFor(0, planes, [&](std::size_t w) {
    const double height = double(w) * stack.sliceSpacing;
    // The ordered slices k0 <= k1 whose heights bracket this plane.
    const auto   above = std::lower_bound(stack.heights.begin(), stack.heights.end(), height - 1e-6);
    std::size_t  k1 = std::min<std::size_t>(above - stack.heights.begin(), stack.heights.size() - 1);
    std::size_t  k0 = (stack.heights[k1] > height + 1e-6 && k1 > 0) ? k1 - 1 : k1;
    const double span = stack.heights[k1] - stack.heights[k0];
    const double t = span > 0 ? std::clamp((height - stack.heights[k0]) / span, 0.0, 1.0) : 0.0;
    std::int16_t * plane = out.voxels.data() + w * planeSize;
    for (std::size_t v = 0; v < g.size[1]; ++v)
    {
      for (std::size_t u = 0; u < g.size[0]; ++u)
      {
        double sum = 0, weight = 0;
        for (const auto & [k, share] : { std::pair{ k0, 1 - t }, std::pair{ k1, t } })
        {
          if (share > 0)
          {
            const double x = double(u) + (lowRow - stack.offsets[k][0]) / stack.columnSpacing;
            const double y = double(v) + (lowColumn - stack.offsets[k][1]) / stack.rowSpacing;
            AccumulateSlice(slices[k], stack.columns, stack.rows, x, y, padding, share, sum, weight);
          }
        }
        if (weight > 0.5)
        {
          plane[v * g.size[0] + u] = static_cast<std::int16_t>(std::lround(sum / weight));
        }
      }
    }
  });
  return out;
}

} // namespace tfad
