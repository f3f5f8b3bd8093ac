#include "tfadShapes.h"

#include <gtest/gtest.h>

TEST(Shapes, CapsuleDistanceIsExact)
{
  const auto capsule = tfad::MakeCapsule({ 0, 0, 0 }, { 10, 0, 0 }, 2);
  EXPECT_DOUBLE_EQ(capsule->SignedDistance({ 5, 0, 0 }), -2);
  EXPECT_DOUBLE_EQ(capsule->SignedDistance({ 5, 3, 4 }), 3);
  EXPECT_DOUBLE_EQ(capsule->SignedDistance({ -3, 0, 0 }), 1);
  const tfad::Box box = capsule->Bounds();
  EXPECT_DOUBLE_EQ(box.lower[0], -2);
  EXPECT_DOUBLE_EQ(box.upper[0], 12);
}

TEST(Shapes, EllipsoidDistanceIsExactOnTheAxesAndSignedElsewhere)
{
  const auto ellipsoid = tfad::MakeEllipsoid({ 1, 2, 3 }, { 10, 5, 2 });
  EXPECT_NEAR(ellipsoid->SignedDistance({ 12, 2, 3 }), 1.0, 0.15);
  EXPECT_NEAR(ellipsoid->SignedDistance({ 1, 6, 3 }), -1.0, 0.15);
  EXPECT_NEAR(ellipsoid->SignedDistance({ 1, 2, 5 }), 0.0, 1e-12);
  EXPECT_LT(ellipsoid->SignedDistance({ 1, 2, 3 }), 0);
  EXPECT_GT(ellipsoid->SignedDistance({ 20, 20, 20 }), 0);
}

TEST(Shapes, RotatedEllipsoidBoundsContainItsAxes)
{
  const auto      ellipsoid = tfad::MakeEllipsoid({ 0, 0, 0 }, { 10, 1, 1 }, 90);
  const tfad::Box box = ellipsoid->Bounds();
  EXPECT_NEAR(box.upper[1], 10, 1e-9); // the long axis now points along y
  EXPECT_NEAR(box.upper[0], 1, 1e-9);
  EXPECT_NEAR(ellipsoid->SignedDistance({ 0, 9.5, 0 }), -0.5, 0.05);
}

TEST(Shapes, EllipticCylinderIsCappedInZ)
{
  const auto cylinder = tfad::MakeEllipticCylinder(0, 0, 4, 2, -1, 1);
  EXPECT_DOUBLE_EQ(cylinder->SignedDistance({ 0, 0, 3 }), 2);
  EXPECT_NEAR(cylinder->SignedDistance({ 5, 0, 0 }), 1, 1e-12);
  EXPECT_LT(cylinder->SignedDistance({ 0, 0, 0 }), 0);
}
