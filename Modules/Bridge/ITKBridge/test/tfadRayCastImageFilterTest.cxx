#include "tfadItkImageAdapters.h"
#include "tfadProgressRecorder.h"
#include "tfadItkMetaData.h"
#include "tfadRayCastImageFilter.h"
#include "tfadVolumeRenderer.h"

#include <itkImageRegionIteratorWithIndex.h>
#include <itkStreamingImageFilter.h>

#include <gtest/gtest.h>

#include <algorithm>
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

const tfad::TransferFunction kTf("s", { { 0, 1, 0.5, 0.25 } }, { { 100, 0 }, { 200, 0.3 } });

/** The filter set up for the sphere at 40 x 30 pixels. */
tfad::RayCastImageFilter::Pointer
SphereFilter(const Input::Pointer & input)
{
  auto filter = tfad::RayCastImageFilter::New();
  filter->SetInput(input);
  filter->SetTransferFunction(kTf);
  filter->SetEncoding(tfad::StoredValueEncoding::UnsignedCT12());
  filter->SetCamera(tfad::Camera::Orbit(tfad::GeometryOf(*input), 20, 10, 0, 1));
  filter->SetSize({ { 40, 30 } });
  return filter;
}

std::vector<float>
Pixels(const tfad::RayCastImageFilter::OutputImageType * image)
{
  const float * p = reinterpret_cast<const float *>(image->GetBufferPointer());
  return { p, p + 4 * image->GetBufferedRegion().GetNumberOfPixels() };
}
} // namespace

TEST(RayCastImageFilter, SameImageForOneAndAllThreads)
{
  const auto                      input = Sphere();
  std::vector<std::vector<float>> images;
  for (unsigned threads : { 1u, 4u })
  {
    auto filter = SphereFilter(input);
    filter->SetNumberOfWorkUnits(threads);
    filter->Update();
    const auto * out = filter->GetOutput();
    ASSERT_EQ(out->GetLargestPossibleRegion().GetSize()[0], 40u);
    ASSERT_EQ(out->GetLargestPossibleRegion().GetSize()[1], 30u);
    images.push_back(Pixels(out));
  }
  EXPECT_EQ(images[0], images[1]);
  EXPECT_GT(images[0][4 * (15 * 40 + 20) + 3], 0.5f); // the sphere, in the middle of the picture
  EXPECT_EQ(images[0][3], 0.0f);                       // air in the corner
}

TEST(RayCastImageFilter, IsTheRenderPipelineOfTheCore)
{
  const auto input = Sphere();
  auto       filter = SphereFilter(input);
  filter->Update();
  tfad::RenderSettings settings;
  settings.width = 40;
  settings.height = 30;
  const tfad::VolumeRenderer renderer(input->GetBufferPointer(), tfad::GeometryOf(*input), kTf,
                                      tfad::StoredValueEncoding::UnsignedCT12(), settings);
  EXPECT_EQ(Pixels(filter->GetOutput()), renderer.Render(tfad::Camera::Orbit(tfad::GeometryOf(*input), 20, 10, 0, 1)).pixels);
}

TEST(RayCastImageFilter, RendersTheRequestedRegionOnly)
{
  const auto input = Sphere();
  auto       full = SphereFilter(input);
  full->Update();
  auto part = SphereFilter(input);
  part->UpdateOutputInformation();
  const tfad::RayCastImageFilter::OutputImageRegionType region({ { 7, 11 } }, { { 20, 9 } });
  part->GetOutput()->SetRequestedRegion(region);
  part->Update();
  EXPECT_EQ(part->GetOutput()->GetBufferedRegion(), region);
  for (itk::ImageRegionIteratorWithIndex<tfad::RayCastImageFilter::OutputImageType> it(part->GetOutput(), region);
       !it.IsAtEnd(); ++it)
  {
    ASSERT_EQ(it.Get(), full->GetOutput()->GetPixel(it.GetIndex())) << it.GetIndex();
  }
}

TEST(RayCastImageFilter, AStreamedRenderAsksTheWholeVolumeAndIsTheRenderMadeAtOnce)
{
  using Output = tfad::RayCastImageFilter::OutputImageType;
  const auto input = Sphere();
  auto       full = SphereFilter(input);
  full->Update();
  // The input asked for a corner only before: any ray may cross any voxel, so the filter asks all.
  input->SetRequestedRegion(Input::RegionType({ { 0, 0, 0 } }, { { 8, 8, 8 } }));
  auto part = SphereFilter(input);
  auto streamer = itk::StreamingImageFilter<Output, Output>::New();
  streamer->SetInput(part->GetOutput());
  streamer->SetNumberOfStreamDivisions(3);
  streamer->Update();
  EXPECT_EQ(input->GetRequestedRegion(), input->GetLargestPossibleRegion());
  EXPECT_LT(part->GetOutput()->GetBufferedRegion().GetNumberOfPixels(), 40u * 30u); // the last piece
  EXPECT_EQ(Pixels(streamer->GetOutput()), Pixels(full->GetOutput()));
}

TEST(RayCastImageFilter, ProgressCountsEachPixelOnceAndTheEncodingComesWithTheImage)
{
  const auto input = Sphere();
  auto       filter = SphereFilter(input);
  const tfad::test::ProgressRecorder recorder(filter);
  filter->SetNumberOfWorkUnits(3);
  filter->Update();
  const std::vector<float> & progress = recorder.Progress();
  ASSERT_FALSE(progress.empty());
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end())) << ::testing::PrintToString(progress);
  EXPECT_EQ(progress.back(), 1.0f);

  // Without SetEncoding the filter takes the one a .tfad read leaves in the dictionary.
  const auto tagged = Sphere();
  tfad::PutVolumeTags(tagged->GetMetaDataDictionary(), { tfad::StoredValueEncoding::UnsignedCT12(), "CT", "" });
  auto fromTags = tfad::RayCastImageFilter::New();
  fromTags->SetInput(tagged);
  fromTags->SetTransferFunction(kTf);
  fromTags->SetCamera(tfad::Camera::Orbit(tfad::GeometryOf(*tagged), 20, 10, 0, 1));
  fromTags->SetSize({ { 40, 30 } });
  fromTags->Update();
  EXPECT_EQ(Pixels(fromTags->GetOutput()), Pixels(filter->GetOutput()));
}
