#include "tfadLodSelector.h"
#include "tfadProjectionVisibility.h"
#include "tfadSidecarWriter.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace
{
tfad::BlockMetadata
Range(std::int16_t minimum, std::int16_t maximum)
{
  tfad::BlockMetadata m;
  m.minimum = minimum;
  m.maximum = maximum;
  m.average = 0.5f * float(minimum + maximum);
  return m;
}
} // namespace

TEST(ProjectionWeights, ABlockIsHiddenWhereAnotherBlocksRangeLiesBeyondItsExtreme)
{
  // Four blocks in a column along z.
  const tfad::BlockGrid                  grid({ 16, 16, 64 });
  tfad::ImageGeometry                    geometry;
  geometry.size = { 16, 16, 64 };
  const std::vector<tfad::BlockMetadata> metadata{ Range(0, 100), Range(500, 900), Range(200, 300), Range(950, 1000) };
  using W = std::vector<float>;
  // MIP: a block whose maximum lies below another's minimum on its ray never shows: only the top one does.
  EXPECT_EQ(tfad::ProjectionWeights(grid, geometry, metadata, { 0, 0, 1 }, tfad::Compositing::Maximum), (W{ 0, 0, 0, 1 }));
  // Looking the other way round changes nothing: a projection has no front.
  EXPECT_EQ(tfad::ProjectionWeights(grid, geometry, metadata, { 0, 0, -1 }, tfad::Compositing::Maximum), (W{ 0, 0, 0, 1 }));
  // MinIP: the block holding the lowest range.
  EXPECT_EQ(tfad::ProjectionWeights(grid, geometry, metadata, { 0, 0, 1 }, tfad::Compositing::Minimum), (W{ 1, 0, 0, 0 }));
  // Across the column each block is alone on its ray.
  EXPECT_EQ(tfad::ProjectionWeights(grid, geometry, metadata, { 1, 0, 0 }, tfad::Compositing::Maximum), (W{ 1, 1, 1, 1 }));
  // Overlapping ranges hide nothing.
  const std::vector<tfad::BlockMetadata> overlapping{ Range(0, 600), Range(500, 900), Range(200, 700), Range(550, 1000) };
  EXPECT_EQ(tfad::ProjectionWeights(grid, geometry, overlapping, { 0, 0, 1 }, tfad::Compositing::Maximum), (W{ 1, 1, 1, 1 }));
}

TEST(ProjectionWeights, AMipSelectionTakesNoOcclusionAndSkipsHiddenBlocks)
{
  // A bright slab (1000) at the top of a column of dim tissue (200..300), viewed along z.
  const auto folder = std::filesystem::path(TFAD_TEST_OUTPUT_DIR) / "ProjectionSignificance";
  std::filesystem::create_directories(folder);
  std::vector<std::int16_t> voxels;
  for (std::size_t z = 0; z < 64; ++z)
    for (std::size_t y = 0; y < 32; ++y)
      for (std::size_t x = 0; x < 32; ++x)
      {
        voxels.push_back(static_cast<std::int16_t>(z >= 48 ? 1000 + (x * 7 + y * 3 + z) % 5 : 200 + (x * 7 + y * 3 + z) % 101));
      }
  tfad::VolumeDescription volume;
  volume.geometry.size = { 32, 32, 64 };
  volume.encoding.rescaleIntercept = 0; // stored values are HU
  const auto path = (folder / "column.tfad").string();
  tfad::CompressVolume(voxels.data(), volume, {}, path);
  const tfad::SidecarReader reader(path);
  tfad::LodSelector         selector(reader);
  tfad::SelectionRequest    request;
  request.transferFunction = tfad::TransferFunction("ramp", { { 0, 1, 1, 1 } }, { { 100, 0 }, { 1100, 1 } });
  request.scheme = tfad::LodScheme::Fast;
  request.ratio = 4;
  request.occlusion = tfad::OcclusionMode::On;
  request.viewDirection = { 0, 0, 1 };
  request.compositing = tfad::Compositing::Maximum;
  const tfad::SelectionOutcome mip = selector.Select(request);
  EXPECT_FALSE(mip.occlusionUsed);
  // The 12 dim blocks under the slab are hidden on every ray: they stay at L1 (their content
  // keeps them read) while the budget goes to the slab's 4 blocks.
  const tfad::BlockGrid & grid = reader.Grid();
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    const bool slab = grid.BlockCoordinates(b)[2] == 3;
    EXPECT_EQ(mip.selection.levels[b] == tfad::Level::L1, !slab) << b;
  }
  EXPECT_EQ(mip.selection.distribution[tfad::Level::L1], 12u);
  // Seen from the side every block shows: the dim ones rise too.
  request.viewDirection = { 1, 0, 0 };
  const tfad::SelectionOutcome side = selector.Select(request);
  EXPECT_EQ(side.selection.distribution[tfad::Level::L1], 0u);
  EXPECT_EQ(selector.StageCounts().significance, 1u); // the view changed the weights only
  EXPECT_EQ(selector.StageCounts().occlusion, 2u);
}
