#include "tfadViewFrame.h"

#include "tfadCoreInTissueSidecar.h"
#include "tfadLodSelector.h"
#include "tfadSelectionDecoding.h"
#include "tfadVirtuallyLosslessSearch.h"
#include "tfadVolumeRenderer.h"

#include <gtest/gtest.h>

#include <random>

namespace
{
tfad::ImageGeometry
Cube(std::size_t side)
{
  tfad::ImageGeometry geometry;
  geometry.size = { side, side, side };
  return geometry;
}

std::size_t
Count(const std::vector<bool> & inside)
{
  return std::size_t(std::count(inside.begin(), inside.end(), true));
}

const tfad::SidecarReader &
Sidecar()
{
  static const tfad::SidecarReader reader(tfad::test::CoreInTissueSidecar("ViewFrame", "core.tfad"));
  return reader;
}

tfad::TransferFunction
TissueAndCore()
{
  return tfad::TransferFunction("tissue and core", { { 0, 0.9, 0.5, 0.4 }, { 300, 1, 0.4, 0.3 }, { 600, 1, 1, 1 } },
                                { { -100, 0 }, { 30, 0.02 }, { 200, 0.05 }, { 500, 0.6 } });
}
} // namespace

TEST(ViewFrame, AnOrthographicFrameKeepsTheBlocksWithinTwoVoxelsOfIt)
{
  // 4 x 4 x 4 blocks seen along +y, the image 29 mm square around (31, 31) in x and z: both in
  // [16.5, 45.5]. Grown by two voxels, block column 0 spans [-2, 17] and reaches into it (by
  // one voxel it would not), column 3 spans [46, 65] and does not (by three it would).
  const tfad::ImageGeometry geometry = Cube(64);
  tfad::ViewFrame           frame;
  frame.camera.eye = { 31, -1000, 31 };
  frame.camera.target = { 31, 31.5, 31 };
  frame.camera.up = { 0, 0, 1 };
  frame.camera.fieldHeight = 29;
  frame.width = frame.height = 100;
  const tfad::BlockGrid   grid(geometry.size);
  const std::vector<bool> inside = tfad::BlocksInFrame(grid, geometry, frame);
  ASSERT_EQ(inside.size(), 64u);
  EXPECT_EQ(Count(inside), 3u * 4u * 3u);
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    const auto c = grid.BlockCoordinates(b);
    EXPECT_EQ(inside[b], c[0] <= 2 && c[2] <= 2) << "block " << b;
  }
  // An image twice as wide widens the frame along x only, to [2, 60]: all four columns.
  frame.width = 200;
  EXPECT_EQ(Count(tfad::BlocksInFrame(grid, geometry, frame)), 4u * 4u * 3u);
}

TEST(ViewFrame, EveryBlockAPixelsRayReachesIsInTheFrame)
{
  // Random cameras of both projections around and inside a 96^3 volume (6^3 blocks): the
  // blocks each pixel's ray reaches (BlocksAlongRay) are all in the frame, and the frame
  // leaves some blocks out (else the test would prove nothing).
  tfad::ImageGeometry geometry = Cube(96);
  geometry.spacing = { 0.8, 0.8, 1.5 };
  const tfad::BlockGrid                  grid(geometry.size);
  std::mt19937                           random(7);
  std::uniform_real_distribution<double> angle(-180, 180), zoom(1.5, 6);
  std::size_t                            leftOut = 0;
  for (int trial = 0; trial < 12; ++trial)
  {
    const auto projection = trial % 2 ? tfad::Camera::Projection::Perspective : tfad::Camera::Projection::Orthographic;
    tfad::ViewFrame frame;
    frame.camera = tfad::Camera::Orbit(geometry, angle(random), angle(random) / 2, angle(random), zoom(random), projection);
    frame.width = 24 + 8 * (trial % 3);
    frame.height = 24;
    const std::vector<bool> inside = tfad::BlocksInFrame(grid, geometry, frame);
    leftOut += grid.BlockCount() - Count(inside);
    const tfad::PixelRays rays(frame.camera, frame.width, frame.height);
    for (std::size_t j = 0; j < frame.height; ++j)
    {
      for (std::size_t i = 0; i < frame.width; ++i)
      {
        for (const std::size_t b : tfad::BlocksAlongRay(geometry, grid, rays(double(i), double(j))))
        {
          ASSERT_TRUE(inside[b]) << "trial " << trial << ", pixel " << i << ", " << j << ", block " << b;
        }
      }
    }
  }
  EXPECT_GT(leftOut, 100u);
}

TEST(ViewFrame, AnEmptyImageIsRefused)
{
  const tfad::ImageGeometry geometry = Cube(16);
  tfad::ViewFrame           frame;
  frame.width = 10;
  try
  {
    tfad::BlocksInFrame(tfad::BlockGrid(geometry.size), geometry, frame);
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument & e)
  {
    EXPECT_STREQ(e.what(), "a view frame needs an image of at least one pixel");
  }
}

TEST(ViewFrame, AFramedSelectionReadsOnlyWhatTheImageShowsAndRendersTheSame)
{
  // Zoomed in, shaded: HQ, Fast and RecE at a ratio low enough that every significant block is
  // read whole either way, and Uni. With the frame they read no block outside it, the blocks
  // inside exactly as without, and the render is the same (to float rounding: the renderer's
  // tables come from what is resident).
  tfad::RenderSettings settings;
  settings.width = settings.height = 48;
  settings.shading = true;
  const tfad::Camera camera = tfad::Camera::Orbit(Sidecar().Header().geometry, 30, 15, 0, 5);
  const auto         render = [&](const tfad::LevelSelection & selection) {
    tfad::MultiresolutionVolume volume;
    tfad::UpdateMultiresolutionVolume(Sidecar(), selection, volume);
    return tfad::VolumeRenderer(volume, Sidecar().Header().geometry, TissueAndCore(), Sidecar().Header().encoding, settings)
      .Render(camera);
  };
  const std::vector<bool> inside =
    tfad::BlocksInFrame(Sidecar().Grid(), Sidecar().Header().geometry, { camera, settings.width, settings.height });
  ASSERT_GT(Count(inside), 0u);
  ASSERT_LT(Count(inside), Sidecar().Grid().BlockCount());
  for (const tfad::LodScheme scheme : { tfad::LodScheme::HighQuality, tfad::LodScheme::Fast,
                                        tfad::LodScheme::ReconstructionError, tfad::LodScheme::Uniform })
  {
    tfad::LodSelector      selector(Sidecar());
    tfad::SelectionRequest request;
    request.scheme = scheme;
    request.ratio = 1.5;
    request.transferFunction = TissueAndCore();
    request.viewDirection = camera.ViewDirection();
    const tfad::SelectionOutcome whole = selector.Select(request);
    request.frame = tfad::ViewFrame{ camera, settings.width, settings.height };
    const tfad::SelectionOutcome framed = selector.Select(request);
    EXPECT_LT(framed.bytes, whole.bytes) << tfad::LodSchemeName(scheme);
    for (std::size_t b = 0; b < inside.size(); ++b)
    {
      if (inside[b])
      {
        EXPECT_EQ(framed.selection.levels[b], whole.selection.levels[b]) << "block " << b;
        EXPECT_EQ(framed.selection.precisions[b], whole.selection.precisions[b]) << "block " << b;
      }
      else
      {
        EXPECT_EQ(framed.selection.levels[b], tfad::Level::Discarded) << "block " << b;
      }
    }
    const tfad::RgbaImage a = render(whole.selection), b = render(framed.selection);
    EXPECT_LE(tfad::CompareImages(a.pixels.data(), b.pixels.data(), a.width * a.height).maxDeltaE, 1e-3);
  }
}

TEST(ViewFrame, AZoomRerunsTheFrameAndTheQueueOnlyATurnOcclusionToo)
{
  tfad::LodSelector      selector(Sidecar());
  tfad::SelectionRequest request;
  request.scheme = tfad::LodScheme::Fast;
  request.occlusion = tfad::OcclusionMode::On;
  request.transferFunction = TissueAndCore();
  const auto view = [&](double azimuth, double zoom) {
    const tfad::Camera camera = tfad::Camera::Orbit(Sidecar().Header().geometry, azimuth, 15, 0, zoom);
    request.viewDirection = camera.ViewDirection();
    request.frame = tfad::ViewFrame{ camera, 48, 48 };
  };
  const auto expect = [&](std::size_t occlusion, std::size_t frame, std::size_t queue) {
    EXPECT_EQ(selector.StageCounts().significance, 1u);
    EXPECT_EQ(selector.StageCounts().occlusion, occlusion);
    EXPECT_EQ(selector.StageCounts().frame, frame);
    EXPECT_EQ(selector.StageCounts().queue, queue);
  };
  view(30, 5);
  selector.Select(request);
  selector.Select(request);
  expect(1, 1, 1);
  view(30, 3); // a zoom: the same direction, another frame
  selector.Select(request);
  expect(1, 2, 2);
  request.frame->width = 96; // a wider image
  selector.Select(request);
  expect(1, 3, 3);
  view(60, 3); // a turn changes both
  selector.Select(request);
  expect(2, 4, 4);
  request.frame.reset(); // no frame: nothing to compute, the queue again
  selector.Select(request);
  expect(2, 4, 5);
}
