#include "tfadRayGeometry.h"

#include <gtest/gtest.h>

TEST(RayGeometry, ALineIsClippedToTheBoxSlabBySlab)
{
  const glm::dvec3 low{ 0, 0, 0 }, high{ 4, 2, 1 };
  // Along x through the middle: in at t = 1, out at t = 5 (origin at x = -1).
  tfad::LineSpan span = tfad::ClipLineToBox({ -1, 1, 0.5 }, { 1, 0, 0 }, low, high);
  EXPECT_DOUBLE_EQ(span.enter, 1);
  EXPECT_DOUBLE_EQ(span.exit, 5);
  // Diagonally in x and y: y leaves first, at t = 2.
  span = tfad::ClipLineToBox({ 0, 0, 0.5 }, { 1, 1, 0 }, low, high);
  EXPECT_DOUBLE_EQ(span.enter, 0);
  EXPECT_DOUBLE_EQ(span.exit, 2);
  // Backwards, and only ahead of the origin: [max(0, -5), -1] is empty.
  EXPECT_TRUE(tfad::ClipLineToBox({ 5, 1, 0.5 }, { 1, 0, 0 }, low, high, { 0, 1e300 }).Empty());
  // Parallel to z beside the box: empty; on its face: inside for every t the other slabs allow.
  EXPECT_TRUE(tfad::ClipLineToBox({ 1, 3, 0 }, { 0, 0, 1 }, low, high).Empty());
  span = tfad::ClipLineToBox({ 1, 2, 0 }, { 0, 0, 1 }, low, high);
  EXPECT_DOUBLE_EQ(span.enter, 0);
  EXPECT_DOUBLE_EQ(span.exit, 1);
}

TEST(RayGeometry, PerpendicularAxesAreOrthonormal)
{
  for (const glm::dvec3 & d : { glm::dvec3{ 1, 0, 0 }, glm::dvec3{ 0, 0, -1 }, glm::normalize(glm::dvec3{ 0.95, 0.2, 0.1 }),
                                glm::normalize(glm::dvec3{ -1, 2, 3 }) })
  {
    const auto [u, v] = tfad::PerpendicularAxes(d);
    EXPECT_NEAR(glm::dot(u, d), 0, 1e-12);
    EXPECT_NEAR(glm::dot(v, d), 0, 1e-12);
    EXPECT_NEAR(glm::dot(u, v), 0, 1e-12);
    EXPECT_NEAR(glm::length(u), 1, 1e-12);
    EXPECT_NEAR(glm::length(v), 1, 1e-12);
  }
}
