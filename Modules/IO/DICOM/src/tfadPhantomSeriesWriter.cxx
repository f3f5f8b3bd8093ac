#include "tfadPhantomSeriesWriter.h"
#include "tfadDicomError.h"

#include "tfadParallel.h"

#include <atomic>
#include <cmath>
#include <stdexcept>

namespace tfad
{
PhantomScan::PhantomScan(const Phantom & phantom, const PhantomSeriesOptions & options)
  : m_Phantom(phantom)
  , m_Options(options)
  , m_Encoding(options.signedPadding ? StoredValueEncoding::SignedCT16WithPadding() : StoredValueEncoding::UnsignedCT12())
{
  for (std::size_t a = 0; a < 3; ++a)
  {
    if (m_Options.size[a] == 0)
    {
      m_Options.size[a] = phantom.DefaultSize()[a];
    }
  }
  const auto & size = m_Options.size;
  if (size[0] > 65535 || size[1] > 65535)
  {
    throw DicomError(DicomErrorCode::InvalidArgument, "a slice can have at most 65535 rows and columns");
  }
  if (std::abs(options.tiltDegrees) >= 60)
  {
    throw DicomError(DicomErrorCode::InvalidArgument, "gantry tilt must be under 60 degrees");
  }
  const glm::dvec3 fov = phantom.FieldOfView();
  m_Spacing = { fov[0] / double(size[0]), fov[1] / double(size[1]), fov[2] / double(size[2]) };
  const double  tilt = options.tiltDegrees * 3.14159265358979323846 / 180.0;
  const glm::dvec3 columnAxis{ 0, std::cos(tilt), std::sin(tilt) };
  for (std::size_t k = 0; k < size[2]; ++k)
  {
    // Slice centres step along z, as a tilted gantry moves the table: the planes tilt, the steps do not.
    const glm::dvec3 centre{ 0, 0, (double(k) - 0.5 * double(size[2] - 1)) * m_Spacing[2] };
    SliceGrid     grid;
    grid.rowAxis = { 1, 0, 0 };
    grid.columnAxis = columnAxis;
    grid.columnSpacing = m_Spacing[0];
    grid.rowSpacing = m_Spacing[1];
    grid.columns = size[0];
    grid.rows = size[1];
    grid.origin = centre - (0.5 * double(size[0] - 1) * m_Spacing[0]) * grid.rowAxis -
                  (0.5 * double(size[1] - 1) * m_Spacing[1]) * grid.columnAxis;
    m_Grids.push_back(grid);
  }
}

std::vector<std::int16_t>
PhantomScan::RenderSlice(std::size_t k) const
{
  const SliceGrid &  grid = m_Grids[k];
  std::vector<float> hu(grid.columns * grid.rows);
  const double       edgeWidth = std::cbrt(m_Spacing[0] * m_Spacing[1] * m_Spacing[2]);
  m_Phantom.SampleSlice(grid, edgeWidth, hu.data());
  Phantom::AddCorrelatedNoise(hu.data(), grid.columns, grid.rows, m_Options.noiseSigma, m_Options.seed, k);

  std::vector<std::int16_t> stored(hu.size());
  const double              fieldRadius = 0.5 * std::min(double(grid.columns) * grid.columnSpacing,
                                                         double(grid.rows) * grid.rowSpacing);
  for (std::size_t j = 0; j < grid.rows; ++j)
  {
    for (std::size_t i = 0; i < grid.columns; ++i)
    {
      const std::size_t n = j * grid.columns + i;
      const double      x = (double(i) - 0.5 * double(grid.columns - 1)) * grid.columnSpacing;
      const double      y = (double(j) - 0.5 * double(grid.rows - 1)) * grid.rowSpacing;
      if (m_Encoding.paddingValue && std::hypot(x, y) > fieldRadius)
      {
        stored[n] = static_cast<std::int16_t>(*m_Encoding.paddingValue);
      }
      else
      {
        // Real scanners reconstruct nothing below -1024 HU.
        stored[n] = m_Encoding.StoredFromModality(std::max(double(hu[n]), -1024.0));
      }
    }
  }
  return stored;
}

ImageGeometry
PhantomScan::VolumeGeometry() const
{
  if (m_Options.tiltDegrees != 0)
  {
    throw std::logic_error("a tilted scan is not a regular volume");
  }
  ImageGeometry geometry;
  geometry.size = m_Options.size;
  geometry.spacing = m_Spacing;
  geometry.origin = m_Grids[0].origin;
  geometry.axes = { m_Grids[0].rowAxis, m_Grids[0].columnAxis, glm::dvec3{ 0, 0, 1 } };
  return geometry;
}

std::vector<std::int16_t>
PhantomScan::RenderVolume() const
{
  const std::size_t         sliceVoxels = m_Options.size[0] * m_Options.size[1];
  std::vector<std::int16_t> voxels(sliceVoxels * SliceCount());
  std::atomic<std::size_t>  done{ 0 };
  ParallelFor(0, SliceCount(), [&](std::size_t k) {
    const std::vector<std::int16_t> slice = RenderSlice(k);
    std::copy(slice.begin(), slice.end(), voxels.begin() + std::ptrdiff_t(k * sliceVoxels));
    const std::size_t finished = ++done;
    if (m_Options.progress)
    {
      m_Options.progress(double(finished) / double(SliceCount()));
    }
  });
  return voxels;
}

SeriesAttributes
PhantomScan::Attributes() const
{
  SeriesAttributes attributes;
  attributes.encoding = m_Encoding;
  attributes.seriesDescription = m_Phantom.Name() + " phantom, seed " + std::to_string(m_Options.seed);
  attributes.sliceThickness = m_Spacing[2] * std::cos(m_Options.tiltDegrees * 3.14159265358979323846 / 180.0);
  if (m_Options.tiltDegrees != 0)
  {
    attributes.gantryTiltTag = m_Options.tiltDegrees;
  }
  attributes.windowCenter = 40;
  attributes.windowWidth = 400;
  return attributes;
}

WrittenPhantomSeries
WritePhantomSeries(const Phantom & phantom, const PhantomSeriesOptions & options, const std::string & directory)
{
  const PhantomScan scan(phantom, options);
  if (options.gapSlice && *options.gapSlice >= scan.SliceCount())
  {
    throw DicomError(DicomErrorCode::InvalidArgument, "gap slice " + std::to_string(*options.gapSlice) + " is outside the " +
                                std::to_string(scan.SliceCount()) + " slices");
  }
  DicomSeriesWriter        writer(directory, scan.Attributes());
  std::atomic<std::size_t> done{ 0 };
  ParallelFor(0, scan.SliceCount(), [&](std::size_t k) {
    if (options.gapSlice != k)
    {
      writer.WriteSlice(int(k) + 1, scan.Grid(k), scan.RenderSlice(k).data());
    }
    const std::size_t finished = ++done;
    if (options.progress)
    {
      options.progress(double(finished) / double(scan.SliceCount()));
    }
  });
  writer.Commit();
  const SliceGrid & grid = scan.Grid(0);
  return { writer.Attributes(), { grid.columns, grid.rows, scan.SliceCount() },
           scan.SliceCount() - (options.gapSlice ? 1 : 0) };
}

} // namespace tfad
