#include "tfadRayCaster.h"

#include "tfadDisplayColor.h"
#include "tfadParallel.h"
#include "tfadRayGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace tfad
{
namespace
{
constexpr std::size_t kCell = RayCaster::kCellSide;
constexpr double      kInfinity = std::numeric_limits<double>::infinity();
constexpr std::size_t kLargestPacketIndex = std::size_t(1) << 31; // the packets index with int32 lanes
} // namespace

RayCaster::RayCaster(const std::int16_t * volume, const ImageGeometry & geometry, const TransferFunctionTable & table,
                     const RenderSettings & settings)
  : m_Geometry(geometry)
  , m_Table(table)
  , m_Settings(settings)
  , m_Point(table)
  , m_PreIntegrated(table)
  , m_Trilinear(std::in_place, volume, geometry.size)
{
  m_PacketIndexFits = geometry.VoxelCount() < kLargestPacketIndex;
  // A point of a cell interpolates the cell's voxels and the next one along each axis.
  const auto & size = geometry.size;
  MarkEmptyCells([&](const std::array<std::size_t, 3> & cell) {
    std::array<std::size_t, 3> first{}, last{};
    for (std::size_t a = 0; a < 3; ++a)
    {
      first[a] = cell[a] * kCell;
      last[a] = std::min(size[a] - 1, first[a] + kCell);
    }
    ValueRange range;
    for (std::size_t z = first[2]; z <= last[2]; ++z)
      for (std::size_t y = first[1]; y <= last[1]; ++y)
      {
        const std::int16_t * row = volume + (z * size[1] + y) * size[0];
        const auto [low, high] = std::minmax_element(row + first[0], row + last[0] + 1);
        range.Add(*low);
        range.Add(*high);
      }
    return range;
  });
}

unsigned
RayCaster::PacketLanes(unsigned requested)
{
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  static const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  return !avx2 ? 0u : avx512 && requested != 8 ? 16u : 8u;
}

RayCaster::RayCaster(const MultiresolutionVolume & volume, const ImageGeometry & geometry,
                     const TransferFunctionTable & table, const RenderSettings & settings)
  : m_Geometry(geometry)
  , m_Table(table)
  , m_Settings(settings)
  , m_Point(table)
  , m_PreIntegrated(table)
  , m_Interblock(std::in_place, volume, geometry.size)
{
  m_PacketIndexFits = volume.Pool().size() < kLargestPacketIndex && volume.Grid().BlockCount() < kLargestPacketIndex;
  // A point of a cell (an octant of its block) takes values from its block's samples there
  // (OctantRange) and, along each axis where the cell reaches past the point up to which its
  // block is alone, from the blocks after it: their values clamped into their sample boxes from
  // before, so those on their first sample plane along an axis it reaches them by (their first
  // faces' ranges, tighter than the blocks' ranges).
  const auto &                                 counts = volume.Grid().BlockCounts();
  std::vector<std::array<ValueRange, 3>>       firstFaces(volume.Grid().BlockCount());
  ParallelFor(0, firstFaces.size(), [&](std::size_t b) {
    const std::int16_t * samples = volume.Samples(b);
    for (std::size_t a = 0; a < 3; ++a)
    {
      if (!samples)
      {
        firstFaces[b][a].Add(volume.At(b).standIn);
        continue;
      }
      const std::size_t n = Side(volume.LevelOf(b)), row = MultiresolutionVolume::RowLength(volume.LevelOf(b));
      const std::size_t stride[3] = { 1, row, row * row };
      const std::size_t along[2] = { stride[(a + 1) % 3], stride[(a + 2) % 3] };
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < n; ++i)
        {
          firstFaces[b][a].Add(samples[i * along[0] + j * along[1]]);
        }
    }
  });
  MarkEmptyCells([&](const std::array<std::size_t, 3> & cell) {
    std::array<std::size_t, 3> block{}, reach{};
    for (std::size_t a = 0; a < 3; ++a)
    {
      block[a] = cell[a] / 2;
    }
    const std::size_t own = (block[2] * counts[1] + block[1]) * counts[0] + block[0];
    for (std::size_t a = 0; a < 3; ++a)
    {
      const bool blends = double((cell[a] + 1) * kCell) > double(m_Interblock->AloneUpTo(own, a));
      reach[a] = blends && block[a] + 1 < counts[a] ? 1 : 0;
    }
    const auto & r = volume.OctantRange(own, (cell[0] % 2) | (cell[1] % 2) << 1 | (cell[2] % 2) << 2);
    ValueRange   range;
    range.Add(r.low);
    range.Add(r.high);
    for (std::size_t z = block[2]; z <= block[2] + reach[2]; ++z)
      for (std::size_t y = block[1]; y <= block[1] + reach[1]; ++y)
        for (std::size_t x = block[0]; x <= block[0] + reach[0]; ++x)
        {
          const std::size_t axis = x > block[0] ? 0 : y > block[1] ? 1 : 2, after = (z * counts[1] + y) * counts[0] + x;
          if (after != own)
          {
            range.Add(firstFaces[after][axis].low);
            range.Add(firstFaces[after][axis].high);
          }
        }
    return range;
  });
}

template <typename TRangeOfCell>
void
RayCaster::MarkEmptyCells(TRangeOfCell rangeOfCell)
{
  if (!(m_Settings.step > 0))
  {
    throw std::invalid_argument("the sampling step must be positive");
  }
  // Cells with no opacity anywhere in the values a sample inside them can take.
  const auto &                 entries = m_Table.Entries();
  std::vector<std::uint32_t> & opaqueBefore = m_OpaqueBefore;
  opaqueBefore.assign(entries.size() + 1, 0);
  for (std::size_t n = 0; n < entries.size(); ++n)
  {
    opaqueBefore[n + 1] = opaqueBefore[n] + (entries[n].tau > 0 ? 1 : 0);
  }
  for (std::size_t a = 0; a < 3; ++a)
  {
    m_Cells[a] = (m_Geometry.size[a] + kCell - 1) / kCell;
  }
  m_EmptyCell.assign(m_Cells[0] * m_Cells[1] * m_Cells[2], 0);
  m_CellRange.assign(m_EmptyCell.size(), ValueRange{});
  ParallelFor(0, m_Cells[2] * m_Cells[1], [&](std::size_t slab) {
    for (std::size_t cx = 0; cx < m_Cells[0]; ++cx)
    {
      const ValueRange range = rangeOfCell({ cx, slab % m_Cells[1], slab / m_Cells[1] });
      m_CellRange[slab * m_Cells[0] + cx] = range;
      const int        low = std::clamp(range.low, m_Table.Low(), m_Table.High());
      const int        high = std::clamp(range.high, m_Table.Low(), m_Table.High());
      const std::uint32_t opaque =
        opaqueBefore[std::size_t(high - m_Table.Low() + 1)] - opaqueBefore[std::size_t(low - m_Table.Low())];
      m_EmptyCell[slab * m_Cells[0] + cx] = opaque == 0 ? 1 : 0;
    }
  });
  for (std::size_t a = 0; a < 3; ++a)
  {
    m_Macros[a] = (m_Cells[a] + kMacroCells - 1) / kMacroCells;
  }
  m_EmptyMacro.assign(m_Macros[0] * m_Macros[1] * m_Macros[2], 1);
  m_MacroRange.assign(m_EmptyMacro.size(), ValueRange{});
  for (std::size_t cz = 0, cell = 0; cz < m_Cells[2]; ++cz)
    for (std::size_t cy = 0; cy < m_Cells[1]; ++cy)
      for (std::size_t cx = 0; cx < m_Cells[0]; ++cx, ++cell)
      {
        const std::size_t macro = ((cz / kMacroCells) * m_Macros[1] + cy / kMacroCells) * m_Macros[0] + cx / kMacroCells;
        if (!m_EmptyCell[cell])
        {
          m_EmptyMacro[macro] = 0;
        }
        m_MacroRange[macro].Add(m_CellRange[cell].low);
        m_MacroRange[macro].Add(m_CellRange[cell].high);
      }
}

double
RayCaster::LeaveEmpty(const IndexRay & ray, const std::array<std::size_t, 3> & cell) const
{
  const std::array<std::size_t, 3> macro{ cell[0] / kMacroCells, cell[1] / kMacroCells, cell[2] / kMacroCells };
  return m_EmptyMacro[(macro[2] * m_Macros[1] + macro[1]) * m_Macros[0] + macro[0]]
           ? ray.Leave(macro, kCell * kMacroCells, m_Macros)
           : ray.Leave(cell, kCell, m_Cells);
}

/** The cell a sample lies in, what the march knows of it, and of its block. */
struct RayCaster::CellContext
{
  double      cellLeave = -kInfinity; ///< where the ray leaves the cell
  double      emptyLeave = -kInfinity; ///< where it leaves the empty space around an empty cell
  double      blockLeave = -kInfinity;
  std::size_t block = 0;
  unsigned    stride = 1; ///< lattice points per sample in the block (adaptive sampling)
  bool        empty = false;
};

namespace
{
/** A headlight (Phong, two-sided) on a segment at `p`: diffuse from the angle of the gradient
 *  (central differences of the interpolated volume, in physical space) to the ray, specular
 *  along it; flat gradients leave the segment unshaded. */
template <typename TSampler>
void
ShadeSegment(const TSampler & sampler, const ImageGeometry & geometry, const Lighting & light, const glm::dvec3 & p,
             const glm::dvec3 & direction, SegmentColor & segment)
{
  const float      x = float(p[0]), y = float(p[1]), z = float(p[2]);
  const glm::dvec3 gradient =
    0.5 * double(sampler(x + 1, y, z) - sampler(x - 1, y, z)) / geometry.spacing[0] * geometry.axes[0] +
    0.5 * double(sampler(x, y + 1, z) - sampler(x, y - 1, z)) / geometry.spacing[1] * geometry.axes[1] +
    0.5 * double(sampler(x, y, z + 1) - sampler(x, y, z - 1)) / geometry.spacing[2] * geometry.axes[2];
  const double length = glm::length(gradient);
  if (length > RayCaster::kFlatGradient)
  {
    const double cosine = std::abs(glm::dot(gradient, direction)) / length;
    const double shade = light.ambient + light.diffuse * cosine;
    const double specular = light.specular * std::pow(cosine, light.specularPower) * segment.a;
    segment.r = float(segment.r * shade + specular);
    segment.g = float(segment.g * shade + specular);
    segment.b = float(segment.b * shade + specular);
  }
}
} // namespace

bool
RayCaster::Enter(const Ray & ray, IndexRay & indexRay, double & tEnter, double & tExit) const
{
  indexRay.a = m_Geometry.ContinuousIndex(ray.origin);
  indexRay.b = m_Geometry.ContinuousIndex(ray.origin + ray.direction) - indexRay.a;
  for (int axis = 0; axis < 3; ++axis)
  {
    indexRay.inverseB[axis] = std::abs(indexRay.b[axis]) >= 1e-12 ? 1 / indexRay.b[axis] : 0;
  }
  const glm::dvec3 size(m_Geometry.size[0], m_Geometry.size[1], m_Geometry.size[2]);
  // The voxels' outer faces, ahead of the ray's origin.
  const LineSpan span = ClipLineToBox(indexRay.a, indexRay.b, glm::dvec3(-0.5), size - 0.5, { 0, kInfinity });
  tEnter = span.enter;
  tExit = span.exit;
  // A lattice point k * step must stay exact in a double and advance with k: beyond 2^50 steps
  // (a camera or volume the validations let through only by mistake) the march would not end.
  constexpr double kMostSteps = 1125899906842624.0; // 2^50
  return tEnter < tExit && tExit / m_Settings.step < kMostSteps;
}

bool
RayCaster::TransparentBetween(float low, float high) const
{
  // PointClassifier::At reads the entries at and after a value's floor.
  const auto   last = static_cast<long>(m_Table.Entries().size()) - 1;
  const auto   entry = [&](float value) { return std::clamp(long(std::floor(value)) - long(m_Table.Low()), 0L, last); };
  const long   first = entry(low), past = std::min(entry(high) + 1, last);
  return m_OpaqueBefore[std::size_t(past + 1)] == m_OpaqueBefore[std::size_t(first)];
}

std::array<std::size_t, 3>
RayCaster::CellOf(const glm::dvec3 & p) const
{
  std::array<std::size_t, 3> cell{};
  for (int axis = 0; axis < 3; ++axis)
  {
    const auto   c = std::size_t(axis);
    // Truncation is the floor here: a point below 0 lies in the first voxel's outer half.
    const double voxel = std::min(std::max(p[axis], 0.0), double(m_Geometry.size[c] - 1));
    cell[c] = std::size_t(voxel) / kCell;
  }
  return cell;
}

template <typename TSampler>
RayCaster::CellContext
RayCaster::Locate(const TSampler & sampler, const IndexRay & ray, const std::array<std::size_t, 3> & blocks,
                  const glm::dvec3 & p) const
{
  const std::array<std::size_t, 3> cell = CellOf(p);
  const std::array<std::size_t, 3> block{ cell[0] / 2, cell[1] / 2, cell[2] / 2 };
  CellContext                      context;
  context.cellLeave = ray.Leave(cell, kCell, m_Cells);
  context.blockLeave = ray.Leave(block, kBlockSide, blocks);
  context.block = (block[2] * blocks[1] + block[1]) * blocks[0] + block[0];
  context.stride = m_Settings.adaptiveSampling ? sampler.Spacing(context.block) : 1;
  context.empty = m_Settings.emptySpaceSkipping && m_EmptyCell[(cell[2] * m_Cells[1] + cell[1]) * m_Cells[0] + cell[0]];
  context.emptyLeave = context.empty ? LeaveEmpty(ray, cell) : context.cellLeave;
  return context;
}

template <typename TSampler, typename TClassifier>
void
RayCaster::March(const TSampler & sampler, const Ray & ray, const TClassifier & classify, float * pixel) const
{
  IndexRay ray3;
  double   tEnter = 0, tExit = 0;
  if (!Enter(ray, ray3, tEnter, tExit))
  {
    return;
  }
  const std::array<std::size_t, 3> blocks{ (m_Cells[0] + 1) / 2, (m_Cells[1] + 1) / 2, (m_Cells[2] + 1) / 2 };
  const auto locate = [&](const glm::dvec3 & p) { return Locate(sampler, ray3, blocks, p); };
  const auto sample = [&](const CellContext & context, const glm::dvec3 & p) {
    return classify.Prepare(sampler.At(context.block, float(p[0]), float(p[1]), float(p[2])));
  };
  const double step = m_Settings.step;
  const float  stop = float(m_Settings.earlyTermination);
  float        r = 0, g = 0, bl = 0, alpha = 0;
  double       tPrevious = tEnter;
  glm::dvec3   p = ray3.At(tEnter);
  CellContext  context = locate(p);
  auto         previous = sample(context, p);
  auto         k = LatticeBelow(tEnter, step) + 1;
  std::uint64_t samples = 0;
  SpacingCounts bySpacing{}; // kept with adaptive sampling only (AddBySpacing)
  const auto    count = [&] { ++samples, ++bySpacing[std::size_t(__builtin_ctz(context.stride))]; };
  count();
  while (tPrevious < tExit && alpha < stop)
  {
    k = NextLatticePoint(k, context.stride, context.blockLeave, tExit, step);
    const double t = std::min(double(k) * step, tExit);
    p = ray3.At(t);
    if (t >= context.cellLeave)
    {
      context = locate(p);
    }
    count();
    const auto   value = sample(context, p);
    SegmentColor segment = classify.Segment(previous, value, static_cast<float>(t - tPrevious));
    if (m_Settings.shading && segment.a > 0)
    {
      ++m_Gradients;
      ShadeSegment(sampler, m_Geometry, m_Settings.lighting, p, ray.direction, segment);
    }
    const float transparency = 1 - alpha;
    r += transparency * segment.r;
    g += transparency * segment.g;
    bl += transparency * segment.b;
    alpha += transparency * segment.a;
    previous = value;
    tPrevious = t;
    ++k;
    if (context.empty && t < tExit)
    {
      // Jump to the last lattice point inside this cell (or its empty macro-cell): the segment
      // up to there lies where no value has opacity, so it adds nothing.
      const auto last = LatticeBelow(std::min(context.emptyLeave, tExit), step);
      if (last >= k && double(last) * step < tExit)
      {
        k = last;
        tPrevious = double(k) * step;
        p = ray3.At(tPrevious);
        if (tPrevious >= context.cellLeave)
        {
          context = locate(p);
        }
        previous = sample(context, p);
        count();
        ++k;
      }
    }
  }
  m_Samples += samples;
  AddBySpacing(bySpacing);
  pixel[0] = r;
  pixel[1] = g;
  pixel[2] = bl;
  pixel[3] = alpha;
}

namespace
{
/** `extreme` and every 32nd lattice point from `first` on the ray before `tExit`, counted in
 *  `samples`: a subset of a projection's samples, so its extreme is one the ray reaches, and
 *  near the ray's own it lets the full pass skip most cells. */
template <typename TAt>
float
CoarseExtreme(const TAt & at, const IndexRay & ray, long long first, double step, double tExit, bool maximum,
              float extreme, std::uint64_t & samples)
{
  constexpr long long kCoarse = 32;
  for (auto k = first; double(k) * step < tExit; k += kCoarse, ++samples)
  {
    const float value = at(ray.At(double(k) * step));
    extreme = maximum ? std::max(extreme, value) : std::min(extreme, value);
  }
  return extreme;
}
} // namespace

template <typename TSampler>
void
RayCaster::MarchExtremum(const TSampler & sampler, const Ray & ray, float * pixel) const
{
  IndexRay ray3;
  double   tEnter = 0, tExit = 0;
  if (!Enter(ray, ray3, tEnter, tExit))
  {
    return;
  }
  const bool    maximum = m_Settings.compositing == Compositing::Maximum;
  const auto    at = [&](const glm::dvec3 & p) { return sampler(float(p[0]), float(p[1]), float(p[2])); };
  const double  step = m_Settings.step;
  float         extreme = at(ray3.At(tEnter));
  std::uint64_t samples = 1;
  const auto    first = LatticeBelow(tEnter, step) + 1;
  if (m_Settings.emptySpaceSkipping)
  {
    extreme = CoarseExtreme(at, ray3, first, step, tExit, maximum, extreme, samples);
  }
  const auto beaten = [&](const ValueRange & range) { return Beaten(range, extreme, maximum); };
  const ValueRange * range = nullptr; // of the cell the samples lie in, with skipping
  std::size_t        block = 0;       // and its block, which the sampler need not find again
  double             cellLeave = -kInfinity;
  bool               skip = false;
  const std::array<std::size_t, 3> blocks{ (m_Cells[0] + 1) / 2, (m_Cells[1] + 1) / 2, (m_Cells[2] + 1) / 2 };
  for (auto k = first;; ++k)
  {
    const double     t = std::min(double(k) * step, tExit);
    const glm::dvec3 p = ray3.At(t);
    if (m_Settings.emptySpaceSkipping && t >= cellLeave)
    {
      const std::array<std::size_t, 3> c = CellOf(p);
      range = &m_CellRange[(c[2] * m_Cells[1] + c[1]) * m_Cells[0] + c[0]];
      block = (c[2] / 2 * blocks[1] + c[1] / 2) * blocks[0] + c[0] / 2;
      cellLeave = ray3.Leave(c, kCell, m_Cells);
      skip = beaten(*range);
    }
    if (skip)
    {
      // Across the whole macro-cell if none of its cells can change the pixel either.
      const std::array<std::size_t, 3> c = CellOf(p);
      const std::array<std::size_t, 3> macro{ c[0] / kMacroCells, c[1] / kMacroCells, c[2] / kMacroCells };
      if (beaten(m_MacroRange[(macro[2] * m_Macros[1] + macro[1]) * m_Macros[0] + macro[0]]))
      {
        cellLeave = std::max(cellLeave, ray3.Leave(macro, kCell * kMacroCells, m_Macros));
      }
      if (cellLeave >= tExit)
      {
        break;
      }
      k = std::max(k, LatticeBelow(cellLeave, step) - 1); // on to the lattice points at the cell's face
      continue;
    }
    const float value = range ? sampler.At(block, float(p[0]), float(p[1]), float(p[2])) : at(p);
    if (maximum ? value > extreme : value < extreme)
    {
      extreme = value;
      skip = range && beaten(*range);
    }
    ++samples;
    if (t >= tExit)
    {
      break;
    }
  }
  m_Samples += samples;
  ProjectionPixel(extreme, pixel);
}

bool
RayCaster::Beaten(const ValueRange & range, float extreme, bool maximum) const
{
  // Every sample inside a cell lies within the cell's range: once the extreme so far reaches
  // past it, the cell's samples cannot change the pixel; nor can they if every value between the
  // extreme and the far end of the range is transparent, as the pixel then stays transparent
  // (or is decided by a later cell) whatever they are.
  return maximum ? float(range.high) <= extreme || TransparentBetween(extreme, float(range.high))
                 : float(range.low) >= extreme || TransparentBetween(float(range.low), extreme);
}

void
RayCaster::ProjectionPixel(float extreme, float * pixel) const
{
  const TransferFunctionTable::Entry e = m_Point.At(extreme);
  const float                        a = 1.0f - std::exp(-e.tau);
  pixel[0] = e.r * a;
  pixel[1] = e.g * a;
  pixel[2] = e.b * a;
  pixel[3] = a;
}

template <typename TSampler>
void
RayCaster::RenderWith(const TSampler & sampler, const Camera & camera, const PixelRegion & region, float * rgba,
                      std::size_t rowPitch) const
{
  const PixelRays rays(camera, m_Settings.width, m_Settings.height);
  // Packets of rays where the CPU and the effects allow (the packets read the volume themselves).
  // (The packets raise the specular cosine to whole powers only.)
  const bool     composited = m_Settings.compositing == Compositing::Emission;
  const bool     inPackets = !composited || (m_Settings.preIntegration && m_Settings.lighting.specularPower ==
                                                                         std::round(m_Settings.lighting.specularPower));
  const unsigned lanes = m_Settings.rayPackets && inPackets && m_PacketIndexFits ? PacketLanes(m_Settings.packetLanes) : 0;
  if (lanes > 0)
  {
    // From the blocks a packet takes a tile of 4 x 2 or 4 x 4 rays, which stay in the same
    // blocks, and cells, longer than a row of as many (0.70-0.80x its time at 16 lanes); from
    // the full-resolution volume, stored row by row, a row (a tile of 4 x 4 takes 1.2-1.6x).
    const auto        march = lanes == 16 ? avx512::MarchPacket : avx2::MarchPacket;
    const std::size_t tileWidth = m_Interblock ? 4 : lanes, tileHeight = lanes / tileWidth;
    for (std::size_t j = region.y0; j < region.y1; j += tileHeight)
    {
      for (std::size_t i = region.x0; i < region.x1; i += tileWidth)
      {
        Ray         packet[16];
        float *     pixels[16];
        std::size_t count = 0;
        for (std::size_t y = j; y < std::min(j + tileHeight, region.y1); ++y)
        {
          for (std::size_t x = i; x < std::min(i + tileWidth, region.x1); ++x, ++count)
          {
            packet[count] = rays(double(x), double(y));
            pixels[count] = rgba + (y - region.y0) * rowPitch + 4 * (x - region.x0);
            std::fill(pixels[count], pixels[count] + 4, 0.0f);
          }
        }
        march(*this, packet, count, pixels);
      }
    }
    return;
  }
  for (std::size_t j = region.y0; j < region.y1; ++j)
  {
    for (std::size_t i = region.x0; i < region.x1; ++i)
    {
      float *   pixel = rgba + (j - region.y0) * rowPitch + 4 * (i - region.x0);
      const Ray ray = rays(double(i), double(j));
      std::fill(pixel, pixel + 4, 0.0f);
      if (m_Settings.compositing != Compositing::Emission)
      {
        MarchExtremum(sampler, ray, pixel);
      }
      else if (m_Settings.preIntegration)
      {
        March(sampler, ray, m_PreIntegrated, pixel);
      }
      else
      {
        March(sampler, ray, m_Point, pixel);
      }
    }
  }
}

void
RayCaster::Render(const Camera & camera, const PixelRegion & region, float * rgba, std::size_t rowPitch) const
{
  if (m_Interblock)
  {
    RenderWith(*m_Interblock, camera, region, rgba, rowPitch);
  }
  else
  {
    RenderWith(*m_Trilinear, camera, region, rgba, rowPitch);
  }
  if (m_Table.DisplayColors())
  {
    // Composited in display values, as VTK does: the pixel over black, decoded once to linear
    // light (premultiplied still: the decoded value is at most the display value, so at most alpha).
    for (std::size_t j = region.y0; j < region.y1; ++j)
    {
      float * row = rgba + (j - region.y0) * rowPitch;
      for (std::size_t n = 0; n < 4 * (region.x1 - region.x0); n += 4)
      {
        for (std::size_t c = 0; c < 3; ++c)
        {
          row[n + c] = float(SrgbDecode(row[n + c]));
        }
      }
    }
  }
}

} // namespace tfad
