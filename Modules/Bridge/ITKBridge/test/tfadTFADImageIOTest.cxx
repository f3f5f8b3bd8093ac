#include "tfadCamera.h"
#include "tfadItkImageAdapters.h"
#include "tfadItkMetaData.h"
#include "tfadRayCastImageFilter.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"
#include "tfadTFADImageIO.h"

#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImageRegionConstIteratorWithIndex.h>
#include <itkMetaDataObject.h>

#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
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

// No test here registers a factory: linking TFAD::ITKBridge registers TFADImageIO.
TEST(TFADImageIO, ItkWriterAndReaderRoundTripLosslessly)
{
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

namespace
{
/** A CT-like sidecar of 37 x 35 x 20 voxels with all of its tags set. */
fs::path
TaggedSidecar(const fs::path & folder)
{
  tfad::VolumeDescription volume;
  volume.geometry.size = { 37, 35, 20 };
  volume.geometry.spacing = { 0.7, 0.8, 2.5 };
  volume.geometry.origin = { -12, 4, 30 };
  volume.encoding = tfad::StoredValueEncoding::UnsignedCT12();
  volume.encoding.paddingValue = 0;
  volume.modality = "CT";
  volume.seriesInstanceUID = "1.2.826.0.1.3680043.2.1125.42";
  std::vector<std::int16_t> voxels(37 * 35 * 20);
  for (std::size_t n = 0; n < voxels.size(); ++n)
  {
    voxels[n] = static_cast<std::int16_t>((n * 7919) % 4096);
  }
  const fs::path path = folder / "tagged.tfad";
  tfad::CompressVolume(voxels.data(), volume, {}, path.string());
  return path;
}
} // namespace

TEST(TFADImageIO, ReadsAChosenLevelWithTheSpacingOfItsSamples)
{
  const fs::path            path = TaggedSidecar(tfad::test::FreshTestFolder());
  const tfad::SidecarReader sidecar(path.string());
  for (const tfad::Level level : { tfad::Level::L8, tfad::Level::L2 })
  {
    auto io = tfad::TFADImageIO::New();
    io->SetReadLevel(level);
    io->StoredValuesOn(); // compared with the sidecar's own decode
    auto reader = itk::ImageFileReader<Image>::New();
    reader->SetImageIO(io);
    reader->SetFileName(path.string());
    reader->Update();
    const Image *     read = reader->GetOutput();
    const auto        expected = sidecar.SizeAt(level);
    const double      r = double(16 / tfad::Side(level));
    const auto        size = read->GetLargestPossibleRegion().GetSize();
    EXPECT_EQ(size[0], expected[0]);
    EXPECT_EQ(size[2], expected[2]);
    EXPECT_DOUBLE_EQ(read->GetSpacing()[0], 0.7 * r);
    EXPECT_DOUBLE_EQ(read->GetSpacing()[2], 2.5 * r);
    EXPECT_EQ(read->GetOrigin()[1], 4.0);
    std::vector<std::int16_t> samples(expected[0] * expected[1] * expected[2]);
    sidecar.DecodeRegion(level, { 0, 0, 0 }, expected, samples.data());
    EXPECT_TRUE(std::equal(samples.begin(), samples.end(), read->GetBufferPointer())) << tfad::LevelName(level);
    int side = 0;
    EXPECT_TRUE(itk::ExposeMetaData<int>(read->GetMetaDataDictionary(), "tfad.Level", side));
    EXPECT_EQ(side, int(tfad::Side(level)));
  }
  EXPECT_THROW(tfad::TFADImageIO::New()->SetReadLevel(tfad::Level::Discarded), itk::ExceptionObject);
}

TEST(TFADImageIO, ARequestedRegionDecodesOnlyTheBlocksItTouches)
{
  const fs::path path = TaggedSidecar(tfad::test::FreshTestFolder());
  auto           whole = itk::ImageFileReader<Image>::New();
  whole->SetFileName(path.string());
  whole->Update();

  // 5 x 4 x 3 voxels inside block (1, 0, 0): one of the volume's 3 x 3 x 2 blocks.
  auto io = tfad::TFADImageIO::New();
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetImageIO(io);
  reader->SetFileName(path.string());
  reader->UpdateOutputInformation();
  const Image::RegionType region({ { 18, 6, 9 } }, { { 5, 4, 3 } });
  reader->GetOutput()->SetRequestedRegion(region);
  reader->Update();
  const Image * part = reader->GetOutput();
  EXPECT_EQ(part->GetBufferedRegion(), region);
  for (itk::ImageRegionConstIteratorWithIndex<Image> it(part, region); !it.IsAtEnd(); ++it)
  {
    ASSERT_EQ(it.Get(), whole->GetOutput()->GetPixel(it.GetIndex())) << it.GetIndex();
  }
  const tfad::SidecarReader sidecar(path.string());
  EXPECT_EQ(io->GetBytesRead(), sidecar.MetadataBytes() + sidecar.PrefixLength(1, tfad::Level::L16));
}

TEST(TFADImageIO, AReadWriteRoundTripKeepsTheSidecarsTags)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  const fs::path path = TaggedSidecar(folder);
  auto           reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName(path.string());
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetInput(reader->GetOutput());
  writer->SetFileName((folder / "again.tfad").string());
  writer->Update();
  const tfad::SidecarReader a(path.string()), b((folder / "again.tfad").string());
  const auto &              ea = a.Header().encoding;
  const auto &              eb = b.Header().encoding;
  EXPECT_EQ(eb.bitsStored, 12);
  EXPECT_EQ(eb.highBit, ea.highBit);
  EXPECT_EQ(eb.isSigned, ea.isSigned);
  EXPECT_EQ(eb.rescaleSlope, ea.rescaleSlope);
  EXPECT_EQ(eb.rescaleIntercept, -1024.0);
  EXPECT_EQ(eb.rescaleType, "HU");
  EXPECT_EQ(eb.paddingValue, std::optional<int>(0));
  EXPECT_EQ(b.Header().modality, "CT");
  EXPECT_EQ(b.Header().seriesInstanceUID, "1.2.826.0.1.3680043.2.1125.42");
  EXPECT_EQ(b.Header().fingerprint, a.Header().fingerprint); // the same voxels
}

namespace
{
/** The stored values TaggedSidecar writes, in its own words: (n * 7919) mod 4096. */
short
TaggedStored(std::size_t n)
{
  return static_cast<short>((n * 7919) % 4096);
}

Image::Pointer
ReadTagged(const fs::path & path, bool storedValues)
{
  auto io = tfad::TFADImageIO::New();
  io->SetStoredValues(storedValues);
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetImageIO(io);
  reader->SetFileName(path.string());
  reader->Update();
  return reader->GetOutput();
}
} // namespace

TEST(TFADImageIO, GivesModalityValuesAsGdcmImageIODoesAndStoredValuesOnRequest)
{
  const fs::path path = TaggedSidecar(tfad::test::FreshTestFolder());
  const auto     modality = ReadTagged(path, false);
  const auto     stored = ReadTagged(path, true);
  // 12-bit unsigned CT, slope 1, intercept -1024: Hounsfield units in short.
  for (std::size_t n = 0; n < 37 * 35 * 20; n += 97)
  {
    ASSERT_EQ(modality->GetBufferPointer()[n], TaggedStored(n) - 1024) << n;
    ASSERT_EQ(stored->GetBufferPointer()[n], TaggedStored(n)) << n;
  }
  std::string values;
  EXPECT_TRUE(itk::ExposeMetaData<std::string>(modality->GetMetaDataDictionary(), "tfad.Values", values));
  EXPECT_EQ(values, "modality");
  EXPECT_TRUE(itk::ExposeMetaData<std::string>(stored->GetMetaDataDictionary(), "tfad.Values", values));
  EXPECT_EQ(values, "stored");
  // The values' encoding: modality values need no rescale, and the padding value is in HU too.
  const tfad::StoredValueEncoding e = tfad::EncodingOf(modality->GetMetaDataDictionary());
  EXPECT_EQ(e.rescaleSlope, 1.0);
  EXPECT_EQ(e.rescaleIntercept, 0.0);
  EXPECT_EQ(e.paddingValue, std::optional<int>(-1024));
  EXPECT_EQ(tfad::EncodingOf(stored->GetMetaDataDictionary()).rescaleIntercept, -1024.0);
}

TEST(TFADImageIO, TheEnvironmentAsksAPluginForStoredValues)
{
  const fs::path path = TaggedSidecar(tfad::test::FreshTestFolder());
  ::setenv("TFAD_IMAGEIO_VALUES", "stored", 1);
  const auto io = tfad::TFADImageIO::New();
  ::unsetenv("TFAD_IMAGEIO_VALUES");
  EXPECT_TRUE(io->GetStoredValues());
  EXPECT_FALSE(tfad::TFADImageIO::New()->GetStoredValues());
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetImageIO(io);
  reader->SetFileName(path.string());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetBufferPointer()[5], TaggedStored(5));
}

TEST(TFADImageIO, AFractionalSlopeGivesFloatsThatWriteBackExactly)
{
  const fs::path          folder = tfad::test::FreshTestFolder();
  tfad::VolumeDescription volume;
  volume.geometry.size = { 20, 18, 17 };
  volume.encoding = tfad::StoredValueEncoding::UnsignedCT12();
  volume.encoding.rescaleSlope = 0.5;
  volume.encoding.rescaleIntercept = -100.25;
  std::vector<std::int16_t> voxels(20 * 18 * 17);
  for (std::size_t n = 0; n < voxels.size(); ++n)
  {
    voxels[n] = static_cast<std::int16_t>((n * 31) % 4096);
  }
  const fs::path path = folder / "fraction.tfad";
  tfad::CompressVolume(voxels.data(), volume, {}, path.string());

  using FloatImage = itk::Image<float, 3>;
  auto reader = itk::ImageFileReader<FloatImage>::New();
  reader->SetFileName(path.string());
  reader->Update();
  EXPECT_EQ(reader->GetImageIO()->GetComponentType(), itk::IOComponentEnum::FLOAT);
  for (std::size_t n = 0; n < voxels.size(); n += 13)
  {
    ASSERT_EQ(reader->GetOutput()->GetBufferPointer()[n], float(0.5 * voxels[n] - 100.25)) << n;
  }
  auto writer = itk::ImageFileWriter<FloatImage>::New();
  writer->SetInput(reader->GetOutput());
  writer->SetFileName((folder / "again.tfad").string());
  writer->Update();
  EXPECT_EQ(tfad::SidecarReader((folder / "again.tfad").string()).Header().fingerprint,
            tfad::SidecarReader(path.string()).Header().fingerprint);

  // A value that no stored value gives is refused, not rounded.
  reader->GetOutput()->GetBufferPointer()[0] += 0.125f;
  writer->SetFileName((folder / "off.tfad").string());
  EXPECT_THROW(writer->Update(), itk::ExceptionObject);
  EXPECT_FALSE(fs::exists(folder / "off.tfad"));
}

TEST(TFADImageIO, ModalityAndStoredValuesRenderAlikeWithTheEncodingTheyCarry)
{
  const fs::path path = TaggedSidecar(tfad::test::FreshTestFolder());
  std::vector<std::vector<float>> renders;
  for (const bool stored : { false, true })
  {
    const auto image = ReadTagged(path, stored);
    auto       filter = tfad::RayCastImageFilter::New(); // no SetEncoding: the dictionary's
    filter->SetInput(image);
    filter->SetTransferFunction(tfad::TransferFunction("t", { { 0, 1, 1, 1 } }, { { 0, 0 }, { 2000, 0.2 } }));
    filter->SetCamera(tfad::Camera::Orbit(tfad::GeometryOf(*image), 20, 10, 0, 1));
    filter->SetSize({ { 24, 20 } });
    filter->Update();
    const float * rgba = reinterpret_cast<const float *>(filter->GetOutput()->GetBufferPointer());
    renders.emplace_back(rgba, rgba + 24 * 20 * 4);
  }
  ASSERT_EQ(renders[0].size(), renders[1].size());
  double largest = 0;
  for (std::size_t n = 0; n < renders[0].size(); ++n)
  {
    largest = std::max(largest, double(std::abs(renders[0][n] - renders[1][n])));
  }
  // The TF's table is built over another value range: float rounding (measured 3.5e-6), where a
  // second rescale would move every value by 1024 HU.
  EXPECT_LT(largest, 1e-5);
  EXPECT_GT(*std::max_element(renders[0].begin(), renders[0].end()), 0.05f); // not both blank
}
