#include "tfadImageIOFactories.h"
#include "tfadTFADImageIO.h"

#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>

#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;

namespace
{
using Image = itk::Image<short, 3>;

Image::Pointer
MakeImage()
{
  auto            image = Image::New();
  Image::SizeType size{ { 19, 21, 7 } };
  image->SetRegions(Image::RegionType(size));
  Image::SpacingType spacing;
  spacing[0] = 0.5;
  spacing[1] = 0.6;
  spacing[2] = 2.0;
  image->SetSpacing(spacing);
  itk::Point<double, 3> origin;
  origin[0] = -40;
  origin[1] = 12;
  origin[2] = 7.5;
  image->SetOrigin(origin);
  Image::DirectionType direction;
  direction.Fill(0);
  direction[0][1] = 1; // index axis 1 along physical x
  direction[1][0] = -1;
  direction[2][2] = 1;
  image->SetDirection(direction);
  image->Allocate();
  std::mt19937                       random(2);
  std::uniform_int_distribution<int> value(-1024, 3071);
  for (std::size_t n = 0; n < image->GetLargestPossibleRegion().GetNumberOfPixels(); ++n)
  {
    image->GetBufferPointer()[n] = static_cast<short>(value(random));
  }
  return image;
}
} // namespace

TEST(TFADImageIO, ItkWriterAndReaderRoundTripLosslessly)
{
  tfad::RegisterImageIOFactories();
  const fs::path path = tfad::test::FreshTestFolder() / "volume.tfad";
  const auto     original = MakeImage();
  auto           writer = itk::ImageFileWriter<Image>::New();
  writer->SetInput(original);
  writer->SetFileName(path.string());
  writer->Update();

  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName(path.string());
  reader->Update();
  const Image * read = reader->GetOutput();
  EXPECT_STREQ(reader->GetImageIO()->GetNameOfClass(), "TFADImageIO");
  ASSERT_EQ(read->GetLargestPossibleRegion(), original->GetLargestPossibleRegion());
  EXPECT_EQ(read->GetSpacing(), original->GetSpacing());
  EXPECT_EQ(read->GetOrigin(), original->GetOrigin());
  EXPECT_EQ(read->GetDirection(), original->GetDirection());
  EXPECT_TRUE(std::equal(read->GetBufferPointer(),
                         read->GetBufferPointer() + read->GetLargestPossibleRegion().GetNumberOfPixels(),
                         original->GetBufferPointer()));
  double slope = 0;
  EXPECT_TRUE(itk::ExposeMetaData<double>(reader->GetImageIO()->GetMetaDataDictionary(), "tfad.RescaleSlope", slope));
  EXPECT_EQ(slope, 1.0);

  // Another pixel type on reading is ITK's conversion of the stored shorts.
  auto floats = itk::ImageFileReader<itk::Image<float, 3>>::New();
  floats->SetFileName(path.string());
  floats->Update();
  EXPECT_EQ(floats->GetOutput()->GetBufferPointer()[5], float(original->GetBufferPointer()[5]));
}

TEST(TFADImageIO, RefusesOtherPixelTypesAndReportsDamage)
{
  tfad::RegisterImageIOFactories();
  const fs::path folder = tfad::test::FreshTestFolder();
  using FloatImage = itk::Image<float, 3>;
  auto image = FloatImage::New();
  image->SetRegions(FloatImage::RegionType(FloatImage::SizeType{ { 4, 4, 4 } }));
  image->Allocate(true);
  auto writer = itk::ImageFileWriter<FloatImage>::New();
  writer->SetInput(image);
  writer->SetFileName((folder / "float.tfad").string());
  try
  {
    writer->Update();
    FAIL() << "no exception";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("TFAD stores scalar int16 (short) values, not float"), std::string::npos)
      << e.GetDescription();
  }
  EXPECT_FALSE(fs::exists(folder / "float.tfad"));

  std::ofstream(folder / "bad.tfad", std::ios::binary) << "TFAD\r\n\x1a\n and then nothing useful";
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName((folder / "bad.tfad").string());
  try
  {
    reader->Update();
    FAIL() << "no exception";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("bad.tfad: header:"), std::string::npos) << e.GetDescription();
  }
}
