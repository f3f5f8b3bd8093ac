#include "tfadSliceStack.h"
#include "tfadThrownError.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
std::vector<glm::dvec3>
StepAlongZ(std::size_t count, double step, std::size_t skip = 999)
{
  std::vector<glm::dvec3> positions;
  for (std::size_t k = 0; k < count; ++k)
  {
    if (k != skip)
    {
      positions.push_back({ -10, -20, 5 + step * double(k) });
    }
  }
  return positions;
}
} // namespace

TEST(SliceStack, OrdersSlicesAlongTheNormalAndFindsUniformSpacing)
{
  auto positions = StepAlongZ(5, 2.5);
  std::swap(positions[0], positions[3]);
  const auto stack = tfad::AnalyzeSliceStack(positions, { 1, 0, 0 }, { 0, 1, 0 }, 0.5, 0.5, 8, 8);
  EXPECT_EQ(stack.order, (std::vector<std::size_t>{ 3, 1, 2, 0, 4 }));
  EXPECT_DOUBLE_EQ(stack.sliceSpacing, 2.5);
  EXPECT_TRUE(stack.IsUniform());
  EXPECT_FALSE(stack.IsTilted());
  EXPECT_NEAR(stack.tiltDegrees, 0, 1e-12);
}

TEST(SliceStack, DetectsAMissingSlice)
{
  const auto stack = tfad::AnalyzeSliceStack(StepAlongZ(8, 1.25, 4), { 1, 0, 0 }, { 0, 1, 0 }, 1, 1, 4, 4);
  EXPECT_FALSE(stack.IsUniform());
  EXPECT_DOUBLE_EQ(stack.sliceSpacing, 1.25);
  EXPECT_DOUBLE_EQ(stack.largestDeviation, 1.25);
  EXPECT_EQ(stack.deviationAt, 4u);
  EXPECT_EQ(stack.DescribeSpacing(), "slice spacing is not uniform: 3 steps of 1.25 mm, then 1 of 2.5 mm, then 2 of "
                                     "1.25 mm (median 1.25 mm); the 2.5 mm step between slices 3 and 4 looks like 1 "
                                     "missing slice");
}

TEST(SliceStack, DescribesSpacingAsItIsNotAsMissingSlices)
{
  // 4 mm slices, then 7 mm, with one 1.08 mm step between: no slice is missing.
  const std::vector<glm::dvec3> positions{ { 0, 0, 0 },     { 0, 0, 4 },     { 0, 0, 8 },     { 0, 0, 12 },
                                           { 0, 0, 13.08 }, { 0, 0, 20.08 }, { 0, 0, 27.08 }, { 0, 0, 34.08 } };
  const auto stack = tfad::AnalyzeSliceStack(positions, { 1, 0, 0 }, { 0, 1, 0 }, 1, 1, 4, 4);
  EXPECT_EQ(stack.DescribeSpacing(),
            "slice spacing is not uniform: 3 steps of 4 mm, then 1 of 1.08 mm, then 3 of 7 mm (median 4 mm)");
}

TEST(SliceStack, MeasuresGantryTiltFromPositionsAlone)
{
  const double tilt = 16.5 * 3.14159265358979323846 / 180;
  const auto   stack =
    tfad::AnalyzeSliceStack(StepAlongZ(6, 2.5), { 1, 0, 0 }, { 0, std::cos(tilt), std::sin(tilt) }, 0.4, 0.4, 8, 8);
  EXPECT_TRUE(stack.IsTilted());
  EXPECT_TRUE(stack.IsUniform());
  EXPECT_NEAR(stack.tiltDegrees, 16.5, 1e-9);
  EXPECT_NEAR(stack.sliceSpacing, 2.5 * std::cos(tilt), 1e-12);
  EXPECT_NEAR(stack.offsets[5][1], 5 * 2.5 * std::sin(tilt), 1e-12); // sideways along the column axis
}

TEST(SliceStack, RefusesTwoSlicesAtOnePosition)
{
  auto positions = StepAlongZ(3, 1.0);
  positions.push_back(positions[1]);
  tfad::test::ExpectError<tfad::DicomError>(
    [&] { tfad::AnalyzeSliceStack(positions, { 1, 0, 0 }, { 0, 1, 0 }, 1, 1, 4, 4); },
    tfad::DicomErrorCode::InconsistentSeries,
    "two slices lie at the same position (ordered slices 1 and 2)");
  tfad::test::ExpectError<tfad::DicomError>(
    [&] { tfad::AnalyzeSliceStack(StepAlongZ(3, 1.0), { 1, 0, 0 }, { 1, 0, 0 }, 1, 1, 4, 4); },
    tfad::DicomErrorCode::BadAttribute, "ImageOrientationPatient does not hold two orthogonal unit vectors");
  tfad::test::ExpectError<tfad::DicomError>(
    [&] { tfad::AnalyzeSliceStack(StepAlongZ(3, 1.0), { 1, 0, 0 }, { 0, 1, 0 }, 0, 1, 4, 4); },
    tfad::DicomErrorCode::BadAttribute, "PixelSpacing must be positive and finite");
  tfad::test::ExpectError<tfad::DicomError>([&] { tfad::AnalyzeSliceStack({}, { 1, 0, 0 }, { 0, 1, 0 }, 1, 1, 4, 4); },
                                            tfad::DicomErrorCode::NoImages, "no slices");
}

TEST(SliceStack, ResamplingFillsAGapByLinearInterpolation)
{
  // Slices at z = 0, 1, 3 (z = 2 missing) holding the values 0, 10, 30: the ramp z * 10.
  const std::vector<glm::dvec3> positions{ { 0, 0, 0 }, { 0, 0, 1 }, { 0, 0, 3 } };
  const auto stack = tfad::AnalyzeSliceStack(positions, { 1, 0, 0 }, { 0, 1, 0 }, 1, 1, 2, 2);
  const std::vector<std::int16_t> s0(4, 0), s1(4, 10), s3(4, 30);
  const auto volume = tfad::ResampleSliceStack(stack, { s0.data(), s1.data(), s3.data() }, -1);
  ASSERT_EQ(volume.geometry.size, (std::array<std::size_t, 3>{ 2, 2, 4 }));
  EXPECT_EQ(volume.At(1, 1, 0), 0);
  EXPECT_EQ(volume.At(1, 1, 1), 10);
  EXPECT_EQ(volume.At(0, 1, 2), 20);
  EXPECT_EQ(volume.At(1, 0, 3), 30);
}

TEST(SliceStack, ResamplingKeepsPaddingAsPadding)
{
  // Two slices, the second shifted half a pixel sideways (a tilt): every resampled point between
  // the padding half (-2000) and the tissue half (1000) interpolates across their border.
  const std::vector<glm::dvec3> positions{ { 0, 0, 0 }, { 0.5, 0, 1 } };
  const auto                    stack = tfad::AnalyzeSliceStack(positions, { 1, 0, 0 }, { 0, 1, 0 }, 1, 1, 4, 2);
  std::vector<std::int16_t>     slice{ -2000, -2000, 1000, 1000, -2000, -2000, 1000, 1000 };
  const auto blended = tfad::ResampleSliceStack(stack, { slice.data(), slice.data() }, -2000);
  const auto kept = tfad::ResampleSliceStack(stack, { slice.data(), slice.data() }, -2000, std::int16_t(-2000));
  const auto between = [](std::int16_t v) { return v != -2000 && v != 1000; };
  EXPECT_TRUE(std::any_of(blended.voxels.begin(), blended.voxels.end(), between));
  EXPECT_FALSE(std::any_of(kept.voxels.begin(), kept.voxels.end(), between));
}
