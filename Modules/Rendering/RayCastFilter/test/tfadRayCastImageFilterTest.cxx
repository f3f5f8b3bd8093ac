#include "tfadItkImageAdapters.h"
#include "tfadRayCastImageFilter.h"

#include <itkImageRegionIteratorWithIndex.h>
#include <itkMultiThreaderBase.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using Input = tfad::RayCastImageFilter::InputImageType;

/** A sphere of HU 300 in a 48^3 block of air, with an oblique direction and an offset origin. */
Input::Pointer
Sphere()
{
  auto image = Input::New();
  image->SetRegions(Input::RegionType(Input::SizeType{ { 48, 40, 36 } }));
  Input::SpacingType spacing;
  spacing[0] = 0.8;
  spacing[1] = 0.9;
  spacing[2] = 1.1;
  image->SetSpacing(spacing);
  Input::PointType origin;
  origin[0] = 100;
  origin[1] = -50;
  origin[2] = 20;
  image->SetOrigin(origin);
  image->Allocate();
  for (itk::ImageRegionIteratorWithIndex<Input> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    const auto   i = it.GetIndex();
    const double dx = (double(i[0]) - 24) * 0.8, dy = (double(i[1]) - 20) * 0.9, dz = (double(i[2]) - 18) * 1.1;
    it.Set(static_cast<std::int16_t>(std::sqrt(dx * dx + dy * dy + dz * dz) < 12 ? 1324 : 24)); // stored, intercept -1024
  }
  return image;
}
} // namespace

TEST(RayCastImageFilter, SameImageForOneAndAllThreads)
{
  const auto                   input = Sphere();
  const tfad::TransferFunction tf("s", { { 0, 1, 0.5, 0.25 } }, { { 100, 0 }, { 200, 0.3 } });
  tfad::RenderSettings         settings;
  settings.width = 40;
  settings.height = 30;
  std::vector<std::vector<float>> images;
  for (unsigned threads : { 1u, 4u })
  {
    auto filter = tfad::RayCastImageFilter::New();
    filter->SetInput(input);
    filter->SetTransferFunction(tf);
    filter->SetEncoding(tfad::StoredValueEncoding::UnsignedCT12());
    filter->SetCamera(tfad::Camera::Orbit(tfad::GeometryOf(*input), 20, 10, 0, 1));
    filter->SetSettings(settings);
    filter->SetNumberOfWorkUnits(threads);
    filter->Update();
    const auto * out = filter->GetOutput();
    ASSERT_EQ(out->GetLargestPossibleRegion().GetSize()[0], 40u);
    ASSERT_EQ(out->GetLargestPossibleRegion().GetSize()[1], 30u);
    const float * p = reinterpret_cast<const float *>(out->GetBufferPointer());
    images.emplace_back(p, p + 40 * 30 * 4);
  }
  EXPECT_EQ(images[0], images[1]);
  EXPECT_GT(images[0][4 * (15 * 40 + 20) + 3], 0.5f); // the sphere, in the middle of the picture
  EXPECT_EQ(images[0][3], 0.0f);                       // air in the corner
}
