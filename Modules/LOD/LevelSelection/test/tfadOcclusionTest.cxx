#include "tfadOcclusion.h"
#include "tfadThreadCountScope.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

TEST(Occlusion, ABlockBehindAnOpaqueSlabGetsNoLight)
{
  tfad::ImageGeometry geometry;
  geometry.size = { 16, 16, 64 }; // four blocks along z
  const tfad::BlockGrid          grid(geometry.size);
  std::vector<tfad::BlockOpacity> slab(4), clear(4);
  slab[0] = { 0.5f, 1.0f }; // the front block is opaque
  const glm::dvec3 intoScene{ 0, 0, 1 };
  const auto          behind = tfad::OcclusionWeights(grid, geometry, slab, intoScene, {}, 0.5);
  const auto          open = tfad::OcclusionWeights(grid, geometry, clear, intoScene, {}, 0.5);
  EXPECT_LT(behind[3], 1e-3);
  EXPECT_LT(behind[1], 1e-3);
  EXPECT_FLOAT_EQ(behind[0], 1.0f); // the slab itself is lit from the front: its front is seen
  for (float w : open)
  {
    EXPECT_FLOAT_EQ(w, 1.0f);
  }
  // Seen from the other side the slab is at the back: everything in front of it is lit.
  const auto reversed = tfad::OcclusionWeights(grid, geometry, slab, { 0, 0, -1 }, {}, 0.5);
  EXPECT_FLOAT_EQ(reversed[3], 1.0f);
  EXPECT_FLOAT_EQ(reversed[1], 1.0f);
}

TEST(Occlusion, TransmittanceIsEquationSevenForTheRaysThatMeetOpacity)
{
  const tfad::OcclusionParameters paper{ 1.3, 0.5 };
  // A full block: eq. 7 itself, (1 - 1.3 * 0.5)^(0.5 * 20).
  EXPECT_NEAR(tfad::Transmittance({ 0.5f, 1.0f }, paper, 20), std::pow(0.35, 10), 1e-12);
  // Half of it non-transparent: half of the rays pass, the other half meet eq. 7 with n_nz = 10.
  EXPECT_NEAR(tfad::Transmittance({ 0.5f, 0.5f }, paper, 20), 0.5 + 0.5 * std::pow(0.35, 5), 1e-7);
  // Opacity beyond 1 / c_alpha stops every ray that meets it.
  EXPECT_NEAR(tfad::Transmittance({ 0.9f, 0.25f }, paper, 20), 0.75, 1e-7);
  EXPECT_DOUBLE_EQ(tfad::Transmittance({ 0.0f, 0.0f }, paper, 20), 1.0);
}

TEST(Occlusion, BlockOpacityFromTheHistogram)
{
  tfad::StoredValueEncoding identity;
  identity.rescaleIntercept = 0;
  const tfad::TransferFunction      tf("half", { { 0, 1, 1, 1 } }, { { 99, 0 }, { 100, 0.5 } });
  const tfad::TransferFunctionContent content(tf, identity, 0, 1000);
  std::vector<std::int16_t>         values(4096, 50);
  std::fill(values.begin(), values.begin() + 1024, std::int16_t(500)); // a quarter is opaque
  const auto opacity = tfad::EstimateBlockOpacity({ tfad::DescribeValues(values.data(), values.size()) }, content, 1.0);
  EXPECT_NEAR(opacity[0].fractionNonZero, 0.25, 1e-6);
  EXPECT_NEAR(opacity[0].alphaNonZero, 0.5, 1e-6); // per 1 mm sample, the TF's own opacity
}

TEST(Occlusion, TheSameWeightsForAnyThreadCountAndWithAReusedWorkspace)
{
  // A block grid of 8 x 6 x 5 with opacities of every kind, seen obliquely: the light is summed
  // in fixed point per thread, so the totals, and the weights, do not depend on how the rays
  // are split; a workspace kept from another view gives what a fresh one does.
  tfad::ImageGeometry geometry;
  geometry.size = { 128, 96, 80 };
  geometry.spacing = { 0.7, 0.7, 2.5 };
  const tfad::BlockGrid           grid(geometry.size);
  std::vector<tfad::BlockOpacity> opacity(grid.BlockCount());
  for (std::size_t b = 0; b < opacity.size(); ++b)
  {
    opacity[b] = { float((b * 37) % 11) / 20.0f, float((b * 17) % 5) / 4.0f };
  }
  const glm::dvec3 view = glm::normalize(glm::dvec3{ 0.3, 0.8, -0.5 });
  std::vector<float> reference;
  {
    const tfad::test::ThreadCountScope scope(1);
    reference = tfad::OcclusionWeights(grid, geometry, opacity, view, {}, 0.5);
  }
  EXPECT_LT(*std::min_element(reference.begin(), reference.end()), 0.5f); // some blocks lie in shadow
  for (unsigned threads : { 2u, 3u, 8u })
  {
    const tfad::test::ThreadCountScope scope(threads);
    tfad::OcclusionWorkspace           workspace;
    tfad::OcclusionWeights(grid, geometry, opacity, glm::dvec3{ 0, 0, 1 }, {}, 0.5, &workspace);
    EXPECT_EQ(tfad::OcclusionWeights(grid, geometry, opacity, view, {}, 0.5, &workspace), reference) << threads;
  }
}

TEST(Occlusion, HQsWeightIsTheMeanLightOfTheDecodedSamples)
{
  // Three blocks along z, seen along +z at a step of 1 mm: every sample meets one voxel. The
  // middle block stops a fifth of the light per sample, so its k-th sample gets 0.8^k; its
  // weight is the mean of those, raised to the exponent; the block behind gets 0.8^16.
  tfad::StoredValueEncoding identity;
  identity.rescaleIntercept = 0;
  const tfad::TransferFunction        tf("fifth", { { 0, 1, 1, 1 } }, { { 99, 0 }, { 100, 0.2 } });
  const tfad::TransferFunctionContent content(tf, identity, 0, 1000);
  tfad::ImageGeometry                 geometry;
  geometry.size = { 16, 16, 48 };
  const tfad::BlockGrid     grid(geometry.size);
  // The clear blocks in front and behind are transparent: not stored.
  tfad::StepOpacityVolume         opacity({ false, true, false });
  const std::vector<std::int16_t> clear(tfad::kBlockVoxels, 50), tissue(tfad::kBlockVoxels, 500);
  const tfad::StepOpacityTable    perMm(content, 1.0);
  std::vector<std::uint8_t>       clearOpacity(tfad::kBlockVoxels);
  perMm.Apply(clear.data(), clearOpacity.data());
  EXPECT_EQ(clearOpacity[0], 0);
  EXPECT_EQ(opacity.Block(0), nullptr);
  perMm.Apply(tissue.data(), opacity.Block(1));
  EXPECT_EQ(opacity.Block(1)[0], 51); // 0.2 of 255
  std::vector<std::uint8_t> halfStep(tfad::kBlockVoxels);
  tfad::StepOpacityTable(content, 0.5).Apply(tissue.data(), halfStep.data());
  EXPECT_EQ(halfStep[0], 27); // 1 - 0.8^0.5 = 0.1056 of 255

  const double exponent = tfad::OcclusionParameters{}.lightExponent;
  const double middle = std::pow((1 - std::pow(0.8, 16)) / (16 * 0.2), exponent);
  const double behind = std::pow(std::pow(0.8, 16), exponent);
  const auto   front = tfad::DecodedOcclusionWeights(grid, geometry, opacity, { 0, 0, 1 }, exponent, 1.0);
  EXPECT_FLOAT_EQ(front[0], 1.0f);
  EXPECT_NEAR(front[1], middle, 1e-6);
  EXPECT_NEAR(front[2], behind, 1e-6);
  const auto back = tfad::DecodedOcclusionWeights(grid, geometry, opacity, { 0, 0, -1 }, exponent, 1.0);
  EXPECT_FLOAT_EQ(back[2], 1.0f);
  EXPECT_NEAR(back[1], middle, 1e-6);
  EXPECT_NEAR(back[0], behind, 1e-6);
}

TEST(Occlusion, HQsWeightsAreTheSameForAnyThreadCountAndWithTransparentBlocksStored)
{
  tfad::ImageGeometry geometry;
  geometry.size = { 64, 48, 40 };
  geometry.spacing = { 0.7, 0.7, 2.5 };
  const tfad::BlockGrid grid(geometry.size);
  // Every block whose pattern gives 0 is transparent, in `opacity` not stored, in `stored` kept.
  const auto        opacityOf = [](std::size_t b, std::size_t v) { return std::uint8_t((b * 37 % 11) * (v * 7 % 5) * 4); };
  std::vector<bool> mayBeOpaque(grid.BlockCount());
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
  {
    mayBeOpaque[b] = opacityOf(b, 1) != 0;
  }
  tfad::StepOpacityVolume opacity(mayBeOpaque), stored(std::vector<bool>(grid.BlockCount(), true));
  for (std::size_t b = 0; b < grid.BlockCount(); ++b)
    for (std::size_t v = 0; v < tfad::kBlockVoxels; ++v)
    {
      stored.Block(b)[v] = opacityOf(b, v);
      if (mayBeOpaque[b])
      {
        opacity.Block(b)[v] = opacityOf(b, v);
      }
    }
  ASSERT_EQ(std::count(mayBeOpaque.begin(), mayBeOpaque.end(), false), 4); // blocks 0, 11, 22 and 33
  const glm::dvec3   view = glm::normalize(glm::dvec3{ 0.3, 0.8, -0.5 });
  std::vector<float> reference;
  {
    const tfad::test::ThreadCountScope scope(1);
    reference = tfad::DecodedOcclusionWeights(grid, geometry, opacity, view, 0.5, 0.5);
    EXPECT_EQ(tfad::DecodedOcclusionWeights(grid, geometry, stored, view, 0.5, 0.5), reference);
  }
  EXPECT_LT(*std::min_element(reference.begin(), reference.end()), 0.5f);
  for (unsigned threads : { 2u, 3u, 8u })
  {
    const tfad::test::ThreadCountScope scope(threads);
    tfad::OcclusionWorkspace           workspace;
    tfad::DecodedOcclusionWeights(grid, geometry, opacity, glm::dvec3{ 0, 0, 1 }, 0.5, 0.5, &workspace);
    EXPECT_EQ(tfad::DecodedOcclusionWeights(grid, geometry, opacity, view, 0.5, 0.5, &workspace), reference) << threads;
  }
}
