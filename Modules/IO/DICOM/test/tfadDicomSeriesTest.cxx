#include "tfadDicomSeriesReader.h"
#include "tfadThrownError.h"
#include "tfadDicomTestSupport.h"
#include "tfadPhantomSeriesWriter.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcvrsh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

namespace fs = std::filesystem;

namespace
{
using tfad::test::FreshTestFolder;

tfad::PhantomSeriesOptions
SmallScan(std::size_t x, std::size_t y, std::size_t z)
{
  tfad::PhantomSeriesOptions options;
  options.size = { x, y, z };
  options.seed = 11;
  return options;
}

/** The message of reading `path`, which must fail with `code`. */
std::string
ReadError(const std::string & path, tfad::DicomErrorCode code, tfad::DicomReadOptions options = {})
{
  const auto thrown = tfad::test::ThrownError<tfad::DicomError>([&] { tfad::ReadDicomSeries(path, options); });
  if (!thrown)
  {
    return "no error";
  }
  EXPECT_EQ(int(thrown->first), int(code)) << thrown->second;
  return thrown->second;
}

void
EditDicom(const fs::path & file, const std::function<void(DcmDataset &)> & edit)
{
  DcmFileFormat format;
  ASSERT_TRUE(format.loadFile(file.string().c_str()).good());
  edit(*format.getDataset());
  ASSERT_TRUE(format.saveFile(file.string().c_str(), EXS_LittleEndianExplicit).good());
}

/** Every voxel of a read series against the scan that wrote it. */
void
ExpectSameVoxels(const tfad::DicomSeries & series, const tfad::PhantomScan & scan)
{
  const auto size = series.image->GetLargestPossibleRegion().GetSize();
  ASSERT_EQ(size[2], scan.SliceCount());
  const std::int16_t * voxels = series.image->GetBufferPointer();
  for (std::size_t k = 0; k < scan.SliceCount(); ++k)
  {
    const std::vector<std::int16_t> expected = scan.RenderSlice(k);
    ASSERT_TRUE(std::equal(expected.begin(), expected.end(), voxels + k * expected.size())) << "slice " << k;
  }
}
} // namespace

TEST(DicomSeries, PhantomRoundTripKeepsEveryVoxelAndTheGeometry)
{
  const auto           folder = FreshTestFolder("abdomen");
  const tfad::Phantom  phantom = tfad::Phantom::Create("abdomen", 11);
  const auto           options = SmallScan(17, 33, 5);
  const tfad::PhantomScan scan(phantom, options);
  const auto           attributes = tfad::WritePhantomSeries(phantom, options, folder.string());

  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder.string(), {});
  ExpectSameVoxels(series, scan);
  EXPECT_FALSE(series.resampled);
  EXPECT_TRUE(series.warnings.empty());
  EXPECT_TRUE(series.notes.empty());
  const tfad::ImageGeometry g = tfad::GeometryOf(*series.image);
  EXPECT_EQ(g.size, (std::array<std::size_t, 3>{ 17, 33, 5 }));
  EXPECT_NEAR(g.spacing[0], 360.0 / 17, 1e-6);
  EXPECT_NEAR(g.spacing[1], 360.0 / 33, 1e-6);
  EXPECT_NEAR(g.spacing[2], 300.0 / 5, 1e-6);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(g.origin[a], scan.Grid(0).origin[a], 1e-6);
    EXPECT_NEAR(g.axes[a][a], 1.0, 1e-12);
  }
  EXPECT_EQ(series.metadata.seriesInstanceUID, attributes.attributes.seriesInstanceUID);
  EXPECT_EQ(series.metadata.modality, "CT");
  EXPECT_EQ(series.metadata.encoding.bitsStored, 12);
  EXPECT_FALSE(series.metadata.encoding.isSigned);
  EXPECT_DOUBLE_EQ(series.metadata.encoding.rescaleIntercept, -1024);
  EXPECT_DOUBLE_EQ(series.metadata.encoding.rescaleSlope, 1);
  EXPECT_GE(series.minimumValue, 0);
  EXPECT_LE(series.maximumValue, 4095);
}

TEST(DicomSeries, SignedSeriesWithPaddingSurvivesUnchanged)
{
  const auto          folder = FreshTestFolder("signed");
  const tfad::Phantom phantom = tfad::Phantom::Create("chest", 3);
  auto                options = SmallScan(24, 20, 6);
  options.signedPadding = true;
  const tfad::PhantomScan scan(phantom, options);
  tfad::WritePhantomSeries(phantom, options, folder.string());

  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder.string(), {});
  ExpectSameVoxels(series, scan);
  EXPECT_TRUE(series.metadata.encoding.isSigned);
  EXPECT_EQ(series.metadata.encoding.bitsStored, 16);
  ASSERT_TRUE(series.metadata.encoding.paddingValue.has_value());
  EXPECT_EQ(*series.metadata.encoding.paddingValue, -2000);
  EXPECT_EQ(series.minimumValue, -2000);
  EXPECT_EQ(series.image->GetBufferPointer()[0], -2000); // a corner lies outside the circular field of view
}

TEST(DicomSeries, TiltedSlicesLandWhereTheirPositionsSay)
{
  // One bright pixel at the centre of each slice of a tilted stack: after resampling, its
  // centroid must sit where ImagePositionPatient puts it.
  const auto               folder = FreshTestFolder("tilted");
  tfad::SeriesAttributes   attributes;
  attributes.gantryTiltTag = 16.5;
  const double             tilt = 16.5 * 3.14159265358979323846 / 180;
  const std::size_t        n = 41, slices = 9;
  std::vector<glm::dvec3> expected;
  {
    tfad::DicomSeriesWriter writer(folder.string(), attributes);
    for (std::size_t k = 0; k < slices; ++k)
    {
      tfad::SliceGrid grid;
      grid.columns = grid.rows = n;
      grid.columnSpacing = 0.5;
      grid.rowSpacing = 0.6;
      grid.columnAxis = { 0, std::cos(tilt), std::sin(tilt) };
      grid.origin = { -10, -12, 2.5 * double(k) };
      std::vector<std::int16_t> pixels(n * n, 0);
      pixels[20 * n + 20] = 3000;
      writer.WriteSlice(int(k) + 1, grid, pixels.data());
      expected.push_back(grid.PixelCentre(20, 20));
    }
    writer.Commit();
  }
  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder.string(), {});
  ASSERT_TRUE(series.resampled);
  ASSERT_EQ(series.warnings.size(), 1u);
  EXPECT_NE(series.warnings[0].find("gantry tilt of 16.5"), std::string::npos) << series.warnings[0];
  EXPECT_NEAR(series.stack.tiltDegrees, 16.5, 1e-3);

  const tfad::ImageGeometry g = tfad::GeometryOf(*series.image);
  ASSERT_EQ(g.size[2], slices);
  for (std::size_t k = 0; k < slices; ++k)
  {
    double       sum = 0, x = 0, y = 0;
    const auto * plane = series.image->GetBufferPointer() + k * g.size[0] * g.size[1];
    for (std::size_t v = 0; v < g.size[1]; ++v)
    {
      for (std::size_t u = 0; u < g.size[0]; ++u)
      {
        const double w = plane[v * g.size[0] + u];
        sum += w;
        x += w * double(u);
        y += w * double(v);
      }
    }
    ASSERT_GT(sum, 0) << "slice " << k;
    const glm::dvec3 centroid = g.PhysicalPoint(x / sum, y / sum, double(k));
    EXPECT_LT(glm::length(centroid - expected[k]), 0.05) << "slice " << k;
  }
}

TEST(DicomSeries, TiltedPhantomIsDetectedAndResampled)
{
  const auto          folder = FreshTestFolder("tilted-phantom");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  auto                options = SmallScan(32, 32, 12);
  options.tiltDegrees = 20;
  const tfad::PhantomScan scan(phantom, options);
  tfad::WritePhantomSeries(phantom, options, folder.string());
  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder.string(), {});
  EXPECT_TRUE(series.resampled);
  EXPECT_NEAR(series.stack.tiltDegrees, 20, 1e-3);
  // Each slice's centre pixel is found again at its own physical position.
  const tfad::ImageGeometry g = tfad::GeometryOf(*series.image);
  for (std::size_t k = 0; k < scan.SliceCount(); ++k)
  {
    const glm::dvec3 index = g.ContinuousIndex(scan.Grid(k).PixelCentre(16, 16));
    EXPECT_NEAR(index[2], double(k), 0.05 / g.spacing[2]);
    const auto u = static_cast<std::size_t>(std::lround(index[0]));
    const auto v = static_cast<std::size_t>(std::lround(index[1]));
    EXPECT_NEAR(index[0], double(u), 1e-6);
    EXPECT_NEAR(index[1], double(v), 0.5);
  }
}

TEST(DicomSeries, MissingSliceIsDetectedResampledOrRefused)
{
  const auto          folder = FreshTestFolder("gap");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  auto                options = SmallScan(16, 16, 8);
  options.gapSlice = 3;
  tfad::WritePhantomSeries(phantom, options, folder.string());
  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder.string(), {});
  EXPECT_TRUE(series.resampled);
  EXPECT_EQ(series.image->GetLargestPossibleRegion().GetSize()[2], 8u);
  ASSERT_EQ(series.warnings.size(), 1u);
  EXPECT_NE(series.warnings[0].find("looks like 1 missing slice"), std::string::npos) << series.warnings[0];

  tfad::DicomReadOptions strict;
  strict.strict = true;
  const std::string error = ReadError(folder.string(), tfad::DicomErrorCode::InconsistentSeries, strict);
  EXPECT_NE(error.find("slice spacing is not uniform"), std::string::npos) << error;
  EXPECT_NE(error.find("refused (--strict)"), std::string::npos) << error;
}

TEST(DicomSeries, FolderErrorsSayWhatIsWrong)
{
  const auto empty = FreshTestFolder("empty");
  EXPECT_EQ(ReadError(empty.string(), tfad::DicomErrorCode::NoImages), empty.string() + ": the folder is empty");
  EXPECT_EQ(ReadError((empty / "nothing").string(), tfad::DicomErrorCode::NotFound), (empty / "nothing").string() + ": no such file or folder");

  const auto text = FreshTestFolder("text");
  std::ofstream(text / "notes.txt") << "not a DICOM file\n";
  std::ofstream(text / "b.bin") << std::string(300, '\x7f');
  const std::string error = ReadError(text.string(), tfad::DicomErrorCode::NoImages);
  EXPECT_EQ(error.rfind(text.string() + ": no DICOM images among 2 file(s)", 0), 0u) << error;
}

TEST(DicomSeries, NonImageFilesAreSkippedWithANote)
{
  const auto          folder = FreshTestFolder("mixed");
  const tfad::Phantom phantom = tfad::Phantom::Create("heart", 1);
  tfad::WritePhantomSeries(phantom, SmallScan(12, 10, 3), folder.string());
  std::ofstream(folder / "README.txt") << "scan notes\n";
  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder.string(), {});
  ASSERT_EQ(series.notes.size(), 1u);
  EXPECT_EQ(series.notes[0].rfind("skipped README.txt: not a readable DICOM file", 0), 0u) << series.notes[0];
}

TEST(DicomSeries, TruncatedSliceIsNamed)
{
  const auto          folder = FreshTestFolder("truncated");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  tfad::WritePhantomSeries(phantom, SmallScan(20, 20, 4), folder.string());
  const fs::path victim = folder / "IM00003.dcm";
  fs::resize_file(victim, fs::file_size(victim) - 100);
  const std::string error = ReadError(folder.string(), tfad::DicomErrorCode::Damaged);
  EXPECT_NE(error.find("IM00003.dcm"), std::string::npos) << error;
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
}

TEST(DicomSeries, ShortPixelDataIsRefusedNamingTheFileBeforeAnythingIsDecoded)
{
  // A well-formed file whose PixelData holds half the rows x columns x 2 bytes it needs:
  // decoding it would read past the element (a heap overflow found by the first round of bad input).
  const auto          folder = FreshTestFolder("short-pixel-data");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  tfad::WritePhantomSeries(phantom, SmallScan(32, 32, 4), folder.string());
  EditDicom(folder / "IM00002.dcm", [](DcmDataset & ds) {
    const std::vector<Uint16> half(32 * 16, 1000);
    ASSERT_TRUE(ds.putAndInsertUint16Array(DCM_PixelData, half.data(), static_cast<unsigned long>(half.size())).good());
  });
  const std::string error = ReadError(folder.string(), tfad::DicomErrorCode::Damaged);
  EXPECT_NE(error.find("IM00002.dcm: the pixel data holds 1024 bytes; rows x columns x bits allocated need 2048"),
            std::string::npos)
    << error;
}

TEST(DicomSeries, SeveralSeriesDefaultToTheLargestOrTheOneAskedFor)
{
  const auto          folder = FreshTestFolder("two");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  const auto small = tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 3), (folder / "a").string());
  const auto large = tfad::WritePhantomSeries(phantom, SmallScan(10, 12, 5), (folder / "b").string());
  for (const char * sub : { "a", "b" })
  {
    for (const auto & file : fs::directory_iterator(folder / sub))
    {
      fs::rename(file.path(), folder / (std::string(sub) + file.path().filename().string()));
    }
    fs::remove(folder / sub);
  }
  const tfad::DicomSeries chosen = tfad::ReadDicomSeries(folder.string(), {});
  EXPECT_EQ(chosen.metadata.seriesInstanceUID, large.attributes.seriesInstanceUID);
  ASSERT_EQ(chosen.notes.size(), 1u);
  EXPECT_NE(chosen.notes[0].find("the one with the most slices (5)"), std::string::npos) << chosen.notes[0];

  tfad::DicomReadOptions pick;
  pick.seriesUID = small.attributes.seriesInstanceUID;
  EXPECT_EQ(tfad::ReadDicomSeries(folder.string(), pick).image->GetLargestPossibleRegion().GetSize()[0], 8u);
  pick.seriesUID = "1.2.3";
  EXPECT_EQ(ReadError(folder.string(), tfad::DicomErrorCode::NoSuchSeries, pick), folder.string() + ": no series with UID 1.2.3");
}

TEST(DicomSeries, ConflictingSizesInOneSeriesAreRefused)
{
  const auto          folder = FreshTestFolder("conflict");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  const auto first = tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 3), folder.string());
  const auto other = FreshTestFolder("other");
  tfad::WritePhantomSeries(phantom, SmallScan(9, 8, 3), other.string());
  fs::rename(other / "IM00002.dcm", folder / "X00002.dcm");
  EditDicom(folder / "X00002.dcm", [&](DcmDataset & ds) {
    ds.putAndInsertString(DCM_SeriesInstanceUID, first.attributes.seriesInstanceUID.c_str());
  });
  const std::string error = ReadError(folder.string(), tfad::DicomErrorCode::InconsistentSeries);
  EXPECT_NE(error.find("slices of conflicting sizes"), std::string::npos) << error;
  EXPECT_NE(error.find("8x8 in IM00001.dcm, 9x8 in X00002.dcm"), std::string::npos) << error;
}

TEST(DicomSeries, UnsupportedImagesGetClearErrors)
{
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  const auto          edited = [&](const char * name, tfad::DicomErrorCode code,
                              const std::function<void(DcmDataset &)> & edit) {
    const auto folder = FreshTestFolder(name);
    tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 3), folder.string());
    for (const char * file : { "IM00001.dcm", "IM00002.dcm", "IM00003.dcm" })
    {
      EditDicom(folder / file, edit);
    }
    return ReadError(folder.string(), code);
  };
  EXPECT_NE(edited("colour", tfad::DicomErrorCode::Unsupported, [](DcmDataset & ds) {
              ds.putAndInsertUint16(DCM_SamplesPerPixel, 3);
              ds.putAndInsertString(DCM_PhotometricInterpretation, "RGB");
            }).find("colour images are not supported (SamplesPerPixel 3, RGB)"),
            std::string::npos);
  EXPECT_NE(edited("frames", tfad::DicomErrorCode::Unsupported, [](DcmDataset & ds) { ds.putAndInsertString(DCM_NumberOfFrames, "2"); })
              .find("multi-frame images are not supported (2 frames)"),
            std::string::npos);
  const std::string wide = edited("wide", tfad::DicomErrorCode::Unsupported, [](DcmDataset & ds) {
    ds.putAndInsertUint16(DCM_BitsStored, 16);
    ds.putAndInsertUint16(DCM_HighBit, 15);
    ds.putAndInsertString(DCM_RescaleIntercept, "0");
    std::vector<Uint16> pixels(64, 40000);
    pixels[0] = 0;
    ds.putAndInsertUint16Array(DCM_PixelData, pixels.data(), 64);
  });
  EXPECT_NE(wide.find("stored values range from 0 to 40000, which int16 cannot hold"), std::string::npos) << wide;
  // Found by tfadFuzzDicomFolder: shifts by these were undefined behaviour.
  EXPECT_NE(edited("high-bit", tfad::DicomErrorCode::BadAttribute, [](DcmDataset & ds) { ds.putAndInsertUint16(DCM_HighBit, 39); })
              .find("Bits Stored 12 and High Bit 39 do not fit in Bits Allocated 16"),
            std::string::npos);
  EXPECT_NE(edited("bits-stored", tfad::DicomErrorCode::BadAttribute, [](DcmDataset & ds) { ds.putAndInsertUint16(DCM_BitsStored, 171); })
              .find("Bits Stored 171 and High Bit 11 do not fit in Bits Allocated 16"),
            std::string::npos);

  const auto single = FreshTestFolder("single");
  tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 1), single.string());
  EXPECT_NE(ReadError(single.string(), tfad::DicomErrorCode::InconsistentSeries).find("has 1 slice(s); a volume needs at least 2"), std::string::npos);
  tfad::DicomReadOptions one;
  one.minimumSlices = 1;
  EXPECT_EQ(tfad::ReadDicomSeries(single.string(), one).image->GetLargestPossibleRegion().GetSize()[2], 1u);

  const auto noPixels = FreshTestFolder("nopixels");
  tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 2), noPixels.string());
  for (const char * name : { "IM00001.dcm", "IM00002.dcm" })
  {
    EditDicom(noPixels / name, [](DcmDataset & ds) { delete ds.remove(DCM_PixelData); });
  }
  const std::string error = ReadError(noPixels.string(), tfad::DicomErrorCode::NoImages);
  EXPECT_NE(error.find("no DICOM images among 2 file(s) (skipped IM00001.dcm: DICOM without pixel data"),
            std::string::npos)
    << error;
}

TEST(DicomSeries, InstanceNumbersShowSlicesMissingAtTheEnds)
{
  const auto          folder = FreshTestFolder("ends");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  tfad::WritePhantomSeries(phantom, SmallScan(16, 16, 8), folder.string());
  EXPECT_TRUE(tfad::ReadDicomSeries(folder.string(), {}).warnings.empty());
  // The last slices gone, numbering from 1 without a gap: nothing can tell (documented).
  fs::remove(folder / "IM00008.dcm");
  EXPECT_TRUE(tfad::ReadDicomSeries(folder.string(), {}).warnings.empty());
  fs::remove(folder / "IM00001.dcm");
  fs::remove(folder / "IM00002.dcm");
  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder.string(), {});
  ASSERT_EQ(series.warnings.size(), 1u);
  EXPECT_EQ(series.warnings[0], "instance numbers run from 3 to 7 over 5 slices: slices before number 3 may be "
                                "missing (an incompletely copied or written series?)");
}

TEST(DicomSeries, MalformedDecimalsAbsurdPositionsAndBitsOutsideBitsStoredAreNotTakenSilently)
{
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  const auto          edited = [&](const char * name, const std::function<void(DcmDataset &, int)> & edit) {
    const auto folder = FreshTestFolder(name);
    tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 3), folder.string());
    for (int k = 1; k <= 3; ++k)
    {
      char file[32];
      std::snprintf(file, sizeof file, "IM%05d.dcm", k);
      EditDicom(folder / file, [&](DcmDataset & ds) { edit(ds, k); });
    }
    return folder;
  };
  const auto nanSlope = edited("nan-slope", [](DcmDataset & ds, int) { ds.putAndInsertString(DCM_RescaleSlope, "nan"); });
  EXPECT_EQ(ReadError(nanSlope.string(), tfad::DicomErrorCode::BadAttribute),
            (nanSlope / "IM00001.dcm").string() + ": RescaleSlope 'nan' is not a finite decimal number");
  // Finite, but HU of 1e308 per stored value are infinities in float.
  const auto hugeSlope = edited("huge-slope", [](DcmDataset & ds, int) { ds.putAndInsertString(DCM_RescaleSlope, "1e308"); });
  const std::string huge = ReadError(hugeSlope.string(), tfad::DicomErrorCode::BadAttribute);
  EXPECT_NE(huge.find("IM00001.dcm: rescale slope 1e+308, intercept "), std::string::npos) << huge;
  EXPECT_NE(huge.find(": the slope must be 1e-09 to 1e+06 in magnitude"), std::string::npos) << huge;
  const auto representation = edited("representation", [](DcmDataset & ds, int) { ds.putAndInsertUint16(DCM_PixelRepresentation, 2); });
  const std::string two = ReadError(representation.string(), tfad::DicomErrorCode::BadAttribute);
  EXPECT_NE(two.find("IM0000"), std::string::npos) << two;
  EXPECT_NE(two.find(".dcm: PixelRepresentation 2 is neither 0 (unsigned) nor 1 (two's complement)"), std::string::npos) << two;
  const auto badPosition = edited("bad-position", [](DcmDataset & ds, int) {
    ds.putAndInsertString(DCM_ImagePositionPatient, "0\\1e999\\0");
  });
  EXPECT_NE(ReadError(badPosition.string(), tfad::DicomErrorCode::BadAttribute).find("ImagePositionPatient '1e999' is not a finite decimal number"),
            std::string::npos);

  // Slices stepping 1e7 mm sideways per 1 mm: an 89.99999 degree "tilt" whose grid would need terabytes.
  const auto sideways = edited("sideways", [](DcmDataset & ds, int k) {
    ds.putAndInsertString(DCM_ImagePositionPatient, (std::to_string(1e7 * k) + "\\0\\" + std::to_string(k)).c_str());
  });
  EXPECT_NE(ReadError(sideways.string(), tfad::DicomErrorCode::InconsistentSeries).find("degrees; more than 45 degrees is refused"), std::string::npos)
    << ReadError(sideways.string(), tfad::DicomErrorCode::InconsistentSeries);
  // Evenly placed except one slice 1e6 mm away: the uniform grid would have 10^6 planes.
  const auto far = edited("far", [](DcmDataset & ds, int k) {
    ds.putAndInsertString(DCM_ImagePositionPatient, ("0\\0\\" + std::to_string(k == 3 ? 1e6 : double(k))).c_str());
  });
  EXPECT_NE(ReadError(far.string(), tfad::DicomErrorCode::InconsistentSeries).find("the resampled grid would be 8x8x1000000 voxels; at most 65535 per side"),
            std::string::npos)
    << ReadError(far.string(), tfad::DicomErrorCode::InconsistentSeries);

  // 12 bits stored, an overlay bit (15) set in 5 voxels of each slice: ignored, and said.
  const auto overlay = edited("overlay", [](DcmDataset & ds, int) {
    const Uint16 * cells = nullptr;
    ASSERT_TRUE(ds.findAndGetUint16Array(DCM_PixelData, cells).good());
    std::vector<Uint16> pixels(cells, cells + 64);
    for (int n = 0; n < 5; ++n)
    {
      pixels[std::size_t(n)] |= 0x8000;
    }
    ds.putAndInsertUint16Array(DCM_PixelData, pixels.data(), 64);
  });
  const tfad::DicomSeries series = tfad::ReadDicomSeries(overlay.string(), {});
  ASSERT_EQ(series.warnings.size(), 1u);
  EXPECT_EQ(series.warnings[0], "15 voxels have bits set outside Bits Stored (12 bits, High Bit 11): ignored as DICOM "
                                "requires (overlay planes or vendor data in the unused bits)");
}

TEST(DicomSeries, ADamagedMetaInformationGroupIsRefusedBeforeGdcmAbortsOnIt)
{
  // Found by tfadFuzzDicomFolder: an invalid VR (here "]I") in group 0002 made GDCM assert.
  const auto          folder = FreshTestFolder("bad-meta");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 2), folder.string());
  const fs::path victim = folder / "IM00001.dcm";
  std::fstream   file(victim, std::ios::in | std::ios::out | std::ios::binary);
  std::string    bytes((std::istreambuf_iterator<char>(file)), {});
  const auto     at = bytes.find(std::string("\x02\x00\x12\x00UI", 6));
  ASSERT_NE(at, std::string::npos);
  file.seekp(std::streamoff(at + 4));
  file.write("]I", 2);
  file.close();
  EXPECT_EQ(ReadError(folder.string(), tfad::DicomErrorCode::Damaged),
            victim.string() + ": damaged DICOM file (invalid VR in the meta information at (0002,0012))");
}

TEST(DicomSeries, AttributesWithUnexpectedVrsDoNotReachGdcm)
{
  // Found by tfadFuzzDicomFolder: GDCM asserted (aborting the process) on a RescaleSlope stored as
  // SH instead of DS. The pixels are decoded from a stream of validated attributes only.
  const auto          folder = FreshTestFolder("odd-vr");
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 2), folder.string());
  for (const char * name : { "IM00001.dcm", "IM00002.dcm" })
  {
    EditDicom(folder / name, [](DcmDataset & ds) {
      auto * slope = new DcmShortString(DcmTag(DCM_RescaleSlope, EVR_SH));
      slope->putString("1");
      ASSERT_TRUE(ds.insert(slope, true).good());
    });
  }
  const tfad::DicomSeries series = tfad::ReadDicomSeries(folder.string(), {});
  EXPECT_EQ(series.image->GetLargestPossibleRegion().GetSize()[2], 2u);
  EXPECT_EQ(series.metadata.encoding.rescaleSlope, 1.0);
}

TEST(PhantomSeries, ScansThatDicomCannotHoldAreRefusedBeforeAnythingIsWritten)
{
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  const auto          folder = FreshTestFolder("refused-phantom") / "series";
  tfad::PhantomSeriesOptions tilted = SmallScan(8, 8, 4);
  tilted.tiltDegrees = 60;
  tfad::test::ExpectError<tfad::DicomError>([&] { tfad::WritePhantomSeries(phantom, tilted, folder.string()); },
                                            tfad::DicomErrorCode::InvalidArgument, "gantry tilt must be under 60 degrees");
  tfad::PhantomSeriesOptions gap = SmallScan(8, 8, 4);
  gap.gapSlice = 4;
  tfad::test::ExpectError<tfad::DicomError>([&] { tfad::WritePhantomSeries(phantom, gap, folder.string()); },
                                            tfad::DicomErrorCode::InvalidArgument, "gap slice 4 is outside the 4 slices");
  EXPECT_FALSE(fs::exists(folder));
}

TEST(DicomSeries, ATransferSyntaxGdcmCannotDecodeIsRefusedNotAborted)
{
  // Deflated Explicit VR Little Endian (pydicom writes it): GDCM aborts on its pixel data.
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  const auto          folder = FreshTestFolder("deflated");
  tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 3), folder.string());
  for (const char * name : { "IM00001.dcm", "IM00002.dcm", "IM00003.dcm" })
  {
    DcmFileFormat format;
    ASSERT_TRUE(format.loadFile((folder / name).string().c_str()).good());
    ASSERT_TRUE(format.saveFile((folder / name).string().c_str(), EXS_DeflatedLittleEndianExplicit).good());
  }
  const std::string error = ReadError(folder.string(), tfad::DicomErrorCode::Unsupported);
  EXPECT_NE(error.find(".dcm: the transfer syntax 1.2.840.10008.1.2.1.99 (Deflated Explicit VR Little Endian) is not "
                       "supported; convert the series to explicit VR little endian (dcmconv +te) first"),
            std::string::npos)
    << error;
}

TEST(DicomSeries, TextInALatinCharacterSetIsReadAsUtf8)
{
  const tfad::Phantom phantom = tfad::Phantom::Create("abdomen", 1);
  const auto          folder = FreshTestFolder("latin1");
  tfad::WritePhantomSeries(phantom, SmallScan(8, 8, 2), folder.string());
  for (const char * name : { "IM00001.dcm", "IM00002.dcm" })
  {
    EditDicom(folder / name, [](DcmDataset & ds) {
      ds.putAndInsertString(DCM_SpecificCharacterSet, "ISO_IR 100");
      ds.putAndInsertString(DCM_SeriesDescription, "T\xEAte et cr\xE2ne"); // Latin-1: "Tête et crâne"
    });
  }
  const tfad::DirectoryScan scan = tfad::ScanDicomPath(folder.string());
  ASSERT_EQ(scan.series.size(), 1u);
  EXPECT_EQ(scan.series.front().slices.front().seriesDescription, "T\xC3\xAAte et cr\xC3\xA2ne");
}
