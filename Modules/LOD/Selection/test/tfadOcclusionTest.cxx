#include "tfadOcclusion.h"

#include <gtest/gtest.h>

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
