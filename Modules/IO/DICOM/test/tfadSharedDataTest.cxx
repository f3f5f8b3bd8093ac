// Real CT from ../shared/data: skipped with a message when the folder is absent.
#include "tfadDicomSeriesReader.h"
#include "tfadDicomTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
tfad::DicomReadOptions
SingleImage()
{
  tfad::DicomReadOptions options;
  options.minimumSlices = 1;
  return options;
}
} // namespace

TEST(SharedData, TwelveBitImagesAreMaskedAndSignExtended)
{
  TFAD_REQUIRE_SHARED_DATA(folder, "dcm_qa_12bit");
  const std::pair<const char *, std::pair<int, int>> cases[] = { { "12bitUnsigned.dcm", { 0, 2908 } },
                                                                 { "12bitUnsigned_0x0F0F.dcm", { 0, 4095 } },
                                                                 { "12bitSigned_0x0F0F.dcm", { -2048, 2047 } } };
  for (const auto & [name, range] : cases)
  {
    const tfad::DicomSeries image = tfad::ReadDicomSeries(folder + "/" + name, SingleImage());
    EXPECT_EQ(image.minimumValue, range.first) << name;
    EXPECT_EQ(image.maximumValue, range.second) << name;
  }
}

TEST(SharedData, PhilipsSeriesReadsWithTheDirfileSkipped)
{
  TFAD_REQUIRE_SHARED_DATA(folder, "dcm_qa_ct/philips-s2010");
  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder, {});
  const auto              size = series.image->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 512u);
  EXPECT_EQ(size[1], 512u);
  EXPECT_EQ(size[2], 28u);
  EXPECT_FALSE(series.resampled);
  ASSERT_EQ(series.notes.size(), 1u);
  EXPECT_EQ(series.notes[0], "skipped DIRFILE: a DICOMDIR (media storage directory), not an image");
  EXPECT_EQ(series.metadata.encoding.bitsStored, 12);
  EXPECT_DOUBLE_EQ(series.metadata.encoding.rescaleIntercept, -1024);
  EXPECT_NEAR(series.image->GetSpacing()[0], 0.451, 0.001);
  EXPECT_NEAR(series.image->GetSpacing()[2], 5.0, 1e-3);
}

TEST(SharedData, TiltedPhilipsSeriesLandsWhereItsPositionsSay)
{
  TFAD_REQUIRE_SHARED_DATA(folder, "dcm_qa_ct/philips-tilt-s3010");
  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder, {});
  ASSERT_TRUE(series.resampled);
  EXPECT_NEAR(series.stack.tiltDegrees, 16.5, 0.05);
  ASSERT_EQ(series.stack.order.size(), 58u);

  const tfad::ImageGeometry g = tfad::GeometryOf(*series.image);
  const auto *              voxels = series.image->GetBufferPointer();
  // For each slice: its centre falls on an output plane (within 0.05 mm), inside the image,
  // and its pixels are found there again; the unshifted placement ITK would use is far off.
  const tfad::DirectoryScan scan = tfad::ScanDicomPath(folder);
  double                    shiftedError = 0, unshiftedError = 0;
  for (std::size_t k = 0; k < series.stack.order.size(); k += 7)
  {
    const tfad::DicomSeries slice =
      tfad::ReadDicomSeries(scan.series.front().slices[series.stack.order[k]].path, SingleImage());
    const tfad::ImageGeometry s = tfad::GeometryOf(*slice.image);
    const glm::dvec3       centre = s.PhysicalPoint(255.5, 255.5, 0);
    const glm::dvec3       index = g.ContinuousIndex(centre);
    EXPECT_LT(std::abs(index[2] - std::round(index[2])) * g.spacing[2], 0.05) << "slice " << k;
    EXPECT_GT(index[1], 0);
    EXPECT_LT(index[1], double(g.size[1] - 1));
    const auto w = static_cast<std::size_t>(std::lround(index[2]));
    const auto uShift = static_cast<long>(std::lround(g.ContinuousIndex(s.origin)[0]));
    const double vShift = g.ContinuousIndex(s.origin)[1];
    for (std::size_t j = 200; j < 312; j += 3)
    {
      for (std::size_t i = 200; i < 312; i += 3)
      {
        const double source = slice.image->GetBufferPointer()[j * 512 + i];
        const auto   u = static_cast<std::size_t>(long(i) + uShift);
        const auto   v = static_cast<std::size_t>(std::lround(double(j) + vShift));
        const auto   vWrong = static_cast<std::size_t>(std::lround(double(j) + g.ContinuousIndex(series.stack.firstPosition)[1]));
        shiftedError += std::abs(source - voxels[(w * g.size[1] + v) * g.size[0] + u]);
        unshiftedError += std::abs(source - voxels[(w * g.size[1] + vWrong) * g.size[0] + u]);
      }
    }
  }
  EXPECT_LT(shiftedError, 0.25 * unshiftedError);
}
