#include "tfadImageGeometry.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(ImageGeometry, ProblemsAreNamed)
{
  tfad::ImageGeometry g;
  g.size = { 4, 4, 4 };
  EXPECT_EQ(tfad::GeometryProblem(g), "");
  g.axes[1] = { 0, std::nan(""), 0 };
  EXPECT_EQ(tfad::GeometryProblem(g), "direction [0, nan, 0] is not a finite unit vector");
  g.axes[1] = { 0.1, 1, 0 };
  EXPECT_EQ(tfad::GeometryProblem(g), "direction [0.1, 1, 0] is not a finite unit vector");
  g.axes[1] = { 0.6, 0.8, 0 };
  EXPECT_EQ(tfad::GeometryProblem(g), "directions [1, 0, 0] and [0.6, 0.8, 0] are not orthogonal");
  g.axes[1] = { 0, 1, 0 };
  g.spacing = { 1, 0, 1 };
  EXPECT_EQ(tfad::GeometryProblem(g), "spacing [1, 0, 1] is not positive and finite");
  g.spacing = { 1, 1, 1 };
  g.origin = { 0, 0, INFINITY };
  EXPECT_EQ(tfad::GeometryProblem(g), "origin [0, 0, inf] is not finite");
  // Finite values no CT has: the render would never end.
  g.origin = { 0, 0, 1e300 };
  EXPECT_EQ(tfad::GeometryProblem(g), "origin [0, 0, 1e+300] is more than 1e+06 mm from 0");
  g.origin = { 0, 0, 0 };
  g.spacing = { 1, 1e300, 1 };
  EXPECT_EQ(tfad::GeometryProblem(g), "spacing [1, 1e+300, 1] is outside 0.0001 to 1000 mm");
  g.spacing = { 1, 1e-300, 1 };
  EXPECT_EQ(tfad::GeometryProblem(g), "spacing [1, 1e-300, 1] is outside 0.0001 to 1000 mm");
  g.spacing = { 1, 1, 1 };
  g.size = { 4, 4, 20000 };
  EXPECT_EQ(tfad::GeometryProblem(g), "an extent of 20000 mm along axis 2; at most 10000 mm");
}
