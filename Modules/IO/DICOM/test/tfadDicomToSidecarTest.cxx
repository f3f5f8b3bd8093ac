// DICOM series -> .tfad -> volume, bit for bit, for the kinds of series TFAD meets.
#include "tfadPrerequisite.h"
#include "tfadDicomSeriesReader.h"
#include "tfadPhantomSeriesWriter.h"
#include "tfadSidecarReader.h"
#include "tfadSidecarWriter.h"

#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace
{
/** Reads the series, compresses it, decodes the sidecar and expects every voxel back. */
void
ExpectBitExact(const std::string & series, const fs::path & sidecar, tfad::DicomReadOptions options = {})
{
  const tfad::DicomSeries dicom = tfad::ReadDicomSeries(series, options);
  tfad::VolumeDescription volume;
  volume.geometry = tfad::GeometryOf(*dicom.image);
  volume.encoding = dicom.metadata.encoding;
  volume.modality = dicom.metadata.modality;
  volume.seriesInstanceUID = dicom.metadata.seriesInstanceUID;
  tfad::CompressionOptions compression;
  tfad::CompressVolume(dicom.image->GetBufferPointer(), volume, compression, sidecar.string());

  const tfad::SidecarReader reader(sidecar.string());
  const std::size_t         count = volume.geometry.VoxelCount();
  std::vector<std::int16_t> decoded(count);
  reader.DecodeVolume(tfad::Level::L16, decoded.data());
  ASSERT_TRUE(std::equal(decoded.begin(), decoded.end(), dicom.image->GetBufferPointer())) << series;
  EXPECT_EQ(reader.Header().encoding.bitsStored, dicom.metadata.encoding.bitsStored);
  EXPECT_EQ(reader.Header().encoding.isSigned, dicom.metadata.encoding.isSigned);
  EXPECT_EQ(reader.Header().encoding.paddingValue, dicom.metadata.encoding.paddingValue);
  EXPECT_EQ(reader.Header().encoding.rescaleIntercept, dicom.metadata.encoding.rescaleIntercept);
  EXPECT_EQ(reader.Header().seriesInstanceUID, dicom.metadata.seriesInstanceUID);
}
} // namespace

TEST(DicomToSidecar, PhantomsOfOddSizesAndSignedPadding)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  tfad::PhantomSeriesOptions options;
  options.size = { 17, 33, 5 };
  tfad::WritePhantomSeries(tfad::Phantom::Create("abdomen", 3), options, (folder / "odd").string());
  ExpectBitExact((folder / "odd").string(), folder / "odd.tfad");

  options.size = { 40, 36, 19 };
  options.signedPadding = true;
  tfad::WritePhantomSeries(tfad::Phantom::Create("chest", 3), options, (folder / "signed").string());
  ExpectBitExact((folder / "signed").string(), folder / "signed.tfad");

  options.size = { 31, 30, 1 };
  options.signedPadding = false;
  tfad::WritePhantomSeries(tfad::Phantom::Create("heart", 3), options, (folder / "slice").string());
  tfad::DicomReadOptions single;
  single.minimumSlices = 1;
  ExpectBitExact((folder / "slice").string(), folder / "slice.tfad", single);
}

TEST(DicomToSidecar, RealSeriesFromSharedData)
{
  const fs::path data = fs::path(TFAD_SHARED_DATA_DIR);
  if (!fs::exists(data / "dcm_qa_ct"))
  {
    TFAD_PREREQUISITE_MISSING("shared test data dcm_qa_ct is absent (expected under " + data.string() + ")");
  }
  const fs::path folder = tfad::test::FreshTestFolder();
  ExpectBitExact((data / "dcm_qa_ct/philips-s2010").string(), folder / "s2010.tfad");
  ExpectBitExact((data / "dcm_qa_ct/philips-tilt-s3010").string(), folder / "s3010.tfad");
  tfad::DicomReadOptions single;
  single.minimumSlices = 1;
  ExpectBitExact((data / "dcm_qa_12bit/12bitSigned_0x0F0F.dcm").string(), folder / "signed12.tfad", single);
}
