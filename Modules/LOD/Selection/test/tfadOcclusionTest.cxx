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
