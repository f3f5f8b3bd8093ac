#include "tfadImageGeometry.h"

#include <gtest/gtest.h>

TEST(ImageGeometry, ContinuousIndexInvertsPhysicalPoint)
{
  tfad::ImageGeometry g;
  g.size = { 10, 20, 30 };
  g.spacing = { 0.5, 0.75, 2.5 };
  g.origin = { -10, 5, 100 };
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.axes = { glm::dvec3{ 1, 0, 0 }, glm::dvec3{ 0, c, s }, glm::dvec3{ 0, -s, c } };
  const glm::dvec3 p = g.PhysicalPoint(3.5, 7.25, 11);
  const glm::dvec3 idx = g.ContinuousIndex(p);
  EXPECT_NEAR(idx[0], 3.5, 1e-12);
  EXPECT_NEAR(idx[1], 7.25, 1e-12);
  EXPECT_NEAR(idx[2], 11, 1e-12);
  EXPECT_EQ(g.VoxelCount(), 6000u);
}
