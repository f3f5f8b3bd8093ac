#include "tfadPrerequisite.h"
#include "tfadImageIOFactories.h"

#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>

#include "tfadCommandLineTestSupport.h"
#include "tfadNginxServer.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

using tfad::test::Contains;
using tfad::test::Result;
using tfad::test::Slurp;
using tfad::test::Tfad;

TEST(CommandLine, HelpListsTheSubcommands)
{
  const Result help = Tfad("--help");
  EXPECT_EQ(help.exitCode, 0);
  for (const char * command : { "phantom", "info", "convert" })
  {
    EXPECT_TRUE(Contains(help.out, command)) << command;
  }
  const Result phantomHelp = Tfad("phantom --help");
  EXPECT_EQ(phantomHelp.exitCode, 0);
  EXPECT_TRUE(Contains(phantomHelp.out, "--threads"));
  EXPECT_TRUE(Contains(phantomHelp.out, "--signed-padding"));
  EXPECT_NE(Tfad("").exitCode, 0);
}

TEST(CommandLine, PhantomThenInfoDescribesTheSeries)
{
  const fs::path dicom = tfad::test::FreshTestFolder() / "abdomen";
  const Result   written = Tfad("phantom abdomen -o " + dicom.string() + " --size 20 18 6 --seed 3 --threads 2");
  ASSERT_EQ(written.exitCode, 0) << written.err;
  EXPECT_TRUE(Contains(written.out, "wrote 6 slices of 20x18 (abdomen phantom, seed 3)")) << written.out;

  const Result info = Tfad("info " + dicom.string());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  for (const char * line : { "6 file(s), 1 image series", "Dimensions:           20 x 18 x 6",
                             "Spacing (mm):         18, 20, 50", "Slice normal:         0, 0, 1",
                             "Gantry tilt:          0.00 deg measured from positions (GantryDetectorTilt tag: none)",
                             "Slice spacing:        uniform, 50 mm", "Bits stored:          12 (allocated 16, high bit 11)",
                             "Pixel representation: unsigned (0)", "Rescale:              slope 1, intercept -1024 (HU)",
                             "Padding value:        none", "Modality:             CT", "Window:               centre 40, width 400" })
  {
    EXPECT_TRUE(Contains(info.out, line)) << "missing: " << line << "\n" << info.out;
  }
}

TEST(CommandLine, TiltGapAndPaddingVariantsAreReported)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom chest -o " + (folder / "tilt").string() + " --size 16 16 8 --tilt 12").exitCode, 0);
  const Result tilt = Tfad("info " + (folder / "tilt").string());
  EXPECT_TRUE(Contains(tilt.out, "Gantry tilt:          12.00 deg measured from positions (GantryDetectorTilt tag: 12 deg)"))
    << tilt.out;
  EXPECT_TRUE(Contains(tilt.out, "warning: gantry tilt of 12")) << tilt.out;

  ASSERT_EQ(Tfad("phantom heart -o " + (folder / "gap").string() + " --size 16 16 8 --gap 4").exitCode, 0);
  const Result gap = Tfad("info " + (folder / "gap").string());
  EXPECT_TRUE(Contains(gap.out, "looks like 1 missing slice")) << gap.out;
  const Result strict = Tfad("info --strict " + (folder / "gap").string());
  EXPECT_EQ(strict.exitCode, 1);
  EXPECT_TRUE(Contains(strict.err, "tfad info: error: " + (folder / "gap").string() + ": slice spacing is not uniform"))
    << strict.err;

  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "signed").string() + " --size 16 16 4 --signed-padding").exitCode, 0);
  const Result padded = Tfad("info " + (folder / "signed").string());
  EXPECT_TRUE(Contains(padded.out, "Padding value:        -2000 (stored)")) << padded.out;
  EXPECT_TRUE(Contains(padded.out, "Pixel representation: signed (1)")) << padded.out;
}

TEST(CommandLine, ConvertWritesModalityValuesThroughItk)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 12 10 4").exitCode, 0);
  const Result stored = Tfad("convert " + (folder / "dicom").string() + " --values stored -o " + (folder / "s.nrrd").string());
  ASSERT_EQ(stored.exitCode, 0) << stored.err;
  const Result hu = Tfad("convert " + (folder / "dicom").string() + " -o " + (folder / "hu.nii.gz").string());
  ASSERT_EQ(hu.exitCode, 0) << hu.err;

  tfad::RegisterImageIOFactories();
  using Image = itk::Image<std::int16_t, 3>;
  const auto read = [](const fs::path & path) {
    auto reader = itk::ImageFileReader<Image>::New();
    reader->SetFileName(path.string());
    reader->Update();
    return Image::Pointer(reader->GetOutput());
  };
  const Image::Pointer a = read(folder / "s.nrrd"), b = read(folder / "hu.nii.gz");
  ASSERT_EQ(a->GetLargestPossibleRegion().GetSize()[2], 4u);
  ASSERT_EQ(b->GetLargestPossibleRegion().GetNumberOfPixels(), 480u);
  for (std::size_t n = 0; n < 480; ++n)
  {
    ASSERT_EQ(b->GetBufferPointer()[n], a->GetBufferPointer()[n] - 1024) << n;
  }
  EXPECT_NEAR(b->GetSpacing()[0], 30.0, 1e-4);
}

TEST(CommandLine, ErrorsNameTheFileAndLeaveNothingBehind)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  const Result   missing = Tfad("info " + (folder / "none").string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_EQ(missing.err, "tfad info: error: " + (folder / "none").string() + ": no such file or folder\n");

  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 8 8 2").exitCode, 0);
  const Result format = Tfad("convert " + (folder / "dicom").string() + " -o " + (folder / "out.png").string());
  EXPECT_EQ(format.exitCode, 1);
  EXPECT_TRUE(Contains(format.err, "out.png: unsupported output format")) << format.err;
  EXPECT_FALSE(fs::exists(folder / "out.png"));

  const Result again = Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 8 8 2");
  EXPECT_EQ(again.exitCode, 1);
  EXPECT_TRUE(Contains(again.err, "exists and is not an empty folder")) << again.err;

  EXPECT_NE(Tfad("phantom pelvis -o " + (folder / "p").string()).exitCode, 0);
  EXPECT_FALSE(fs::exists(folder / "p"));
  const Result gap = Tfad("phantom abdomen -o " + (folder / "g").string() + " --size 8 8 2 --gap 5");
  EXPECT_EQ(gap.exitCode, 1);
  EXPECT_TRUE(Contains(gap.err, "gap slice 5 is outside the 2 slices")) << gap.err;
  EXPECT_TRUE(!fs::exists(folder / "g") || fs::is_empty(folder / "g"));
}

TEST(CommandLine, RealSeriesInfo)
{
  const fs::path series = fs::path(TFAD_SHARED_DATA_DIR) / "dcm_qa_ct/philips-s2010";
  if (!fs::exists(series))
  {
    TFAD_PREREQUISITE_MISSING("shared test data dcm_qa_ct is absent");
  }
  const Result info = Tfad("info " + series.string());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_TRUE(Contains(info.out, "note: skipped DIRFILE: a DICOMDIR")) << info.out;
  EXPECT_TRUE(Contains(info.out, "Dimensions:           512 x 512 x 28")) << info.out;
}

TEST(CommandLine, CompressInfoDecompressRestoresTheSeries)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 17 33 5 --signed-padding").exitCode, 0);
  const Result compressed = Tfad("compress " + (folder / "dicom").string() + " --threads 2");
  ASSERT_EQ(compressed.exitCode, 0) << compressed.err;
  EXPECT_TRUE(fs::exists(folder / "dicom.tfad")); // beside the series by default
  EXPECT_TRUE(Contains(compressed.out, "ratio:")) << compressed.out;
  EXPECT_TRUE(Contains(compressed.out, "bits per voxel:")) << compressed.out;

  const Result info = Tfad("info " + (folder / "dicom.tfad").string());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  for (const char * line : { "TFAD sidecar, format version 5", "Dimensions:           17 x 33 x 5",
                             " bytes of patient, study and series attributes", "Grid:                 the source's slices as stored",
                             "Precision layers:     L8 drops 5, 2, 0 bits; L16 drops 6, 3, 0 bits (coarse, fine, exact)",
                             "Stored values:        int16, 16 bits stored, signed", "Padding value:        -2000 (stored)",
                             "Quantization:         none (lossless)", "Blocks:               6 (2 x 3 x 1)", "L16" })
  {
    EXPECT_TRUE(Contains(info.out, line)) << "missing: " << line << "\n" << info.out;
  }

  const Result back = Tfad("decompress " + (folder / "dicom.tfad").string() + " -o " + (folder / "back").string());
  ASSERT_EQ(back.exitCode, 0) << back.err;
  // The series read back from the decompressed DICOM equals the original, voxel for voxel.
  for (const char * name : { "dicom", "back" })
  {
    ASSERT_EQ(Tfad("convert " + (folder / name).string() + " --values stored -o " +
                   (folder / (std::string(name) + ".nrrd")).string())
                .exitCode,
              0);
  }
  tfad::RegisterImageIOFactories();
  const auto read = [](const fs::path & path) {
    auto reader = itk::ImageFileReader<itk::Image<std::int16_t, 3>>::New();
    reader->SetFileName(path.string());
    reader->Update();
    return itk::Image<std::int16_t, 3>::Pointer(reader->GetOutput());
  };
  const auto a = read(folder / "dicom.nrrd"), b = read(folder / "back.nrrd");
  ASSERT_EQ(a->GetLargestPossibleRegion(), b->GetLargestPossibleRegion());
  EXPECT_TRUE(std::equal(a->GetBufferPointer(), a->GetBufferPointer() + 17 * 33 * 5, b->GetBufferPointer()));
  EXPECT_EQ(a->GetOrigin(), b->GetOrigin());
  const Result backInfo = Tfad("info " + (folder / "back").string());
  EXPECT_TRUE(Contains(backInfo.out, "Padding value:        -2000 (stored)")) << backInfo.out;

  // Reduced levels go to image files too, and read only a prefix of the data.
  const Result level = Tfad("decompress " + (folder / "dicom.tfad").string() + " --level 4 -o " + (folder / "l4.nii.gz").string());
  ASSERT_EQ(level.exitCode, 0) << level.err;
  EXPECT_TRUE(Contains(level.out, "at L4")) << level.out;
}

TEST(CommandLine, LossyCompressionAndCodecErrors)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom chest -o " + (folder / "dicom").string() + " --size 24 24 8").exitCode, 0);
  const Result wq = Tfad("compress " + (folder / "dicom").string() + " --quantize 1,1,2,4 -o " + (folder / "wq.tfad").string());
  ASSERT_EQ(wq.exitCode, 0) << wq.err;
  EXPECT_TRUE(Contains(wq.out, "lossy, WQ")) << wq.out;
  EXPECT_TRUE(Contains(Tfad("info " + (folder / "wq.tfad").string()).out, "WQ steps 1,1,2,4 for L2, L4, L8, L16 (lossy)"));
  EXPECT_NE(Tfad("compress " + (folder / "dicom").string() + " --quantize 1,0,2,4").exitCode, 0);

  std::ofstream(folder / "broken.tfad") << "TFAD\r\n\x1a\n...";
  const Result broken = Tfad("decompress " + (folder / "broken.tfad").string() + " -o " + (folder / "out.nrrd").string());
  EXPECT_EQ(broken.exitCode, 1);
  EXPECT_EQ(broken.err, "tfad decompress: error: " + (folder / "broken.tfad").string() +
                          ": header: the file ends inside the header (truncated)\n");
  EXPECT_FALSE(fs::exists(folder / "out.nrrd"));
  const Result missing = Tfad("compress " + (folder / "nothing").string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_EQ(missing.err, "tfad compress: error: " + (folder / "nothing").string() + ": no such file or folder\n");
  EXPECT_FALSE(fs::exists(folder / "nothing.tfad"));
}

TEST(CommandLine, RenderThenDiff)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 48 48 40").exitCode, 0);
  const std::string tf = std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json";
  const std::string scene = std::string(TFAD_SOURCE_DIR) + "/ExampleData/Scenes/abdomen.json";
  const Result      a = Tfad("render " + (folder / "dicom").string() + " --scene " + scene +
                        " --width 64 --height 48 --zoom 1.5 -o " + (folder / "a.exr").string());
  ASSERT_EQ(a.exitCode, 0) << a.err;
  EXPECT_TRUE(Contains(a.out, "rendered 64x48 in")) << a.out;
  EXPECT_TRUE(fs::exists(folder / "a.png"));
  const Result b = Tfad("render " + (folder / "dicom").string() + " --tf " + tf +
                        " --width 64 --height 48 --zoom 1.5 --step 3 --pre-integration off -o " + (folder / "b.exr").string());
  ASSERT_EQ(b.exitCode, 0) << b.err;

  const Result same = Tfad("diff " + (folder / "a.exr").string() + " " + (folder / "a.exr").string());
  ASSERT_EQ(same.exitCode, 0) << same.err;
  EXPECT_TRUE(Contains(same.out, "ΔE_RMS 0.0000")) << same.out;
  EXPECT_TRUE(Contains(same.out, "PSNR   inf dB")) << same.out;
  const Result differ = Tfad("diff " + (folder / "a.exr").string() + " " + (folder / "b.exr").string() + " -o " +
                             (folder / "map.png").string());
  ASSERT_EQ(differ.exitCode, 0) << differ.err;
  EXPECT_FALSE(Contains(differ.out, "ΔE_RMS 0.0000")) << differ.out;
  EXPECT_TRUE(fs::exists(folder / "map.png"));

  const Result noTf = Tfad("render " + (folder / "dicom").string() + " -o " + (folder / "c.exr").string());
  EXPECT_EQ(noTf.exitCode, 1);
  EXPECT_EQ(noTf.err, "tfad render: error: no transfer function: give --tf or a scene with \"transferFunction\"\n");
  const Result badTf = Tfad("render " + (folder / "dicom").string() + " --tf " + (folder / "none.json").string() +
                            " -o " + (folder / "c.exr").string());
  EXPECT_EQ(badTf.exitCode, 1);
  EXPECT_TRUE(Contains(badTf.err, "none.json: cannot open the transfer function")) << badTf.err;
  EXPECT_FALSE(fs::exists(folder / "c.exr"));
  const Result sizes = Tfad("diff " + (folder / "a.exr").string() + " " + (folder / "missing.exr").string());
  EXPECT_EQ(sizes.exitCode, 1);
  EXPECT_TRUE(Contains(sizes.err, "missing.exr: cannot read OpenEXR")) << sizes.err;
}

TEST(CommandLine, SelectAndRenderFromASidecar)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 64 64 48").exitCode, 0);
  ASSERT_EQ(Tfad("compress " + (folder / "dicom").string()).exitCode, 0);
  const std::string tf = std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json";
  const std::string sidecar = (folder / "dicom.tfad").string();
  const Result      select = Tfad("select " + sidecar + " --tf " + tf + " --scheme hq --ratio 10");
  ASSERT_EQ(select.exitCode, 0) << select.err;
  for (const char * part : { "scheme hq, target ratio 10.00", "blocks    L16 ", "discarded ", "ratio     ", "stages    significance" })
  {
    EXPECT_TRUE(Contains(select.out, part)) << part << "\n" << select.out;
  }
  EXPECT_FALSE(Contains(select.out, "; 0 of them at L8 or L16 below exact precision")) << select.out;
  const Result levels = Tfad("select " + sidecar + " --tf " + tf + " --scheme hq --ratio 10 --no-precision-layers");
  ASSERT_EQ(levels.exitCode, 0) << levels.err;
  EXPECT_TRUE(Contains(levels.out, "; 0 of them at L8 or L16 below exact precision")) << levels.out;
  const Result render = Tfad("render " + sidecar + " --tf " + tf + " --scheme virtually-lossless --width 48 --height 48 -o " +
                             (folder / "vl.exr").string());
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_TRUE(Contains(render.out, "scheme virtually-lossless")) << render.out;
  // With a camera the render verifies it: the search's render against the full one.
  std::smatch found;
  ASSERT_TRUE(std::regex_search(render.out, found,
                                std::regex(R"(search    [0-9]+ renders in [0-9.]+ m?s: ([0-9.]+):1 \(HQ's target [0-9.]+:1\) renders within dE_RMS ([0-9.]+), max dE ([0-9.]+) of the full render)")))
    << render.out;
  EXPECT_LE(std::stod(found[2]), 0.1);
  EXPECT_LE(std::stod(found[3]), 10.0);
  // The summary agrees with itself: the ratio found is the one read, and the stages are those of every probe.
  EXPECT_TRUE(Contains(render.out, "  ratio     " + found[1].str() + ":1 against 12 bits per voxel")) << render.out;
  EXPECT_FALSE(Contains(render.out, "stages    significance 0.00 ms")) << render.out;
  EXPECT_TRUE(fs::exists(folder / "vl.png"));
  const Result bad = Tfad("select " + sidecar + " --tf " + tf + " --scheme best");
  EXPECT_NE(bad.exitCode, 0);
  // Through a scene file; a flag overrides the scene.
  std::ofstream(folder / "scene.json") << R"({"volume": "dicom.tfad", "transferFunction": ")" << tf
                                       << R"(", "image": {"width": 48, "height": 48}, "lod": {"scheme": "hq", "ratio": 9}})";
  const Result scene = Tfad("render --scene " + (folder / "scene.json").string() + " -o " + (folder / "scene.exr").string());
  ASSERT_EQ(scene.exitCode, 0) << scene.err;
  EXPECT_TRUE(Contains(scene.out, "scheme hq, target ratio 9.00")) << scene.out;
  const Result flag = Tfad("render --scene " + (folder / "scene.json").string() + " --ratio 12 -o " +
                           (folder / "flag.exr").string());
  ASSERT_EQ(flag.exitCode, 0) << flag.err;
  EXPECT_TRUE(Contains(flag.out, "scheme hq, target ratio 12.00")) << flag.out;
}

TEST(CommandLine, AZoomedViewReadsOnlyWhatItShowsInSelectAndRenderAlike)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 64 64 48").exitCode, 0);
  ASSERT_EQ(Tfad("compress " + (folder / "dicom").string()).exitCode, 0);
  const std::string view = (folder / "dicom.tfad").string() + " --tf " + std::string(TFAD_SOURCE_DIR) +
                           "/ExampleData/TransferFunctions/abdomen.json --scheme hq --ratio 2.5 --width 48 --height 40 ";
  const Result whole = Tfad("select " + view);
  const Result zoomed = Tfad("select " + view + "--zoom 8 --azimuth 20");
  const Result render = Tfad("render " + view + "--zoom 8 --azimuth 20 -o " + (folder / "zoomed.exr").string());
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  ASSERT_EQ(zoomed.exitCode, 0) << zoomed.err;
  ASSERT_EQ(render.exitCode, 0) << render.err;
  const auto line = [](const std::string & out, const std::string & pattern) {
    std::smatch found;
    return std::regex_search(out, found, std::regex(pattern)) ? found[0].str() : std::string();
  };
  const std::string blocks = R"(blocks    L16 [0-9]+, .*discarded [0-9]+ )", bytes = R"(bytes     [0-9]+ )";
  // The frame leaves out most of the 48 blocks, so the view reads everything it shows exactly
  // and still less than the target asks; the render reads what select printed for the view.
  EXPECT_TRUE(Contains(whole.out, "ratio     2.5")) << whole.out;
  EXPECT_TRUE(Contains(zoomed.out, "discarded 36 (of 48")) << zoomed.out;
  EXPECT_TRUE(Contains(zoomed.out, "ratio     7.03:1")) << zoomed.out;
  EXPECT_EQ(line(render.out, blocks), line(zoomed.out, blocks)) << render.out;
  EXPECT_EQ(line(render.out, bytes), line(zoomed.out, bytes)) << render.out;
}

TEST(CommandLine, ASidecarRendersFromItsBlocksAtTheirLevelsOrExpanded)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 64 64 48").exitCode, 0);
  ASSERT_EQ(Tfad("compress " + (folder / "dicom").string()).exitCode, 0);
  const std::string common = "render " + (folder / "dicom.tfad").string() + " --tf " + std::string(TFAD_SOURCE_DIR) +
                             "/ExampleData/TransferFunctions/abdomen.json --width 48 --height 48 ";
  const Result interblock = Tfad(common + "--scheme full -o " + (folder / "interblock.exr").string()); // the default
  const Result expand = Tfad(common + "--scheme full --interpolation expand -o " + (folder / "expand.exr").string());
  ASSERT_EQ(interblock.exitCode, 0) << interblock.err;
  ASSERT_EQ(expand.exitCode, 0) << expand.err;
  // All blocks at L16: both hold the whole volume (64 x 64 x 48 x 2 bytes; the interblock
  // volume 17^3 samples per block, its apron, and 53 bytes of index and value ranges for each of
  // the 48 blocks)
  // and render alike.
  EXPECT_TRUE(Contains(expand.out, "resident  393216 bytes of volume (100.0% of the full volume's)")) << expand.out;
  EXPECT_TRUE(Contains(interblock.out, "resident  474192 bytes")) << interblock.out;
  const Result same = Tfad("diff " + (folder / "expand.exr").string() + " " + (folder / "interblock.exr").string());
  ASSERT_EQ(same.exitCode, 0) << same.err;
  EXPECT_TRUE(Contains(same.out, "ΔE_RMS 0.0000")) << same.out;
  // At 15:1 the interblock volume holds only the selected samples.
  const Result reduced = Tfad(common + "--scheme fast --ratio 15 --interpolation interblock -o " + (folder / "fast.exr").string());
  ASSERT_EQ(reduced.exitCode, 0) << reduced.err;
  EXPECT_FALSE(Contains(reduced.out, "(100.0% of the full volume's)")) << reduced.out;
  EXPECT_NE(Tfad(common + "--interpolation nearest -o " + (folder / "x.exr").string()).exitCode, 0);
}

TEST(CommandLine, ExperimentOnAPhantomSeriesWritesTheReport)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 64 64 48").exitCode, 0);
  const std::string tf = std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json";
  const Result      run = Tfad("experiment " + (folder / "dicom").string() + " --tf " + tf +
                               " --schemes hq,fast,uni --ratios 5,10 --size 64 --repeats 1 --no-sweep -o " +
                               (folder / "report").string());
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const char * part : { "virtually lossless: ", "at equal ΔE_RMS", "report: " })
  {
    EXPECT_TRUE(Contains(run.out, part)) << part << "\n" << run.out;
  }
  // full, VL, HQ and Fast at two ratios, Uni, then HQ and Fast without occlusion: 11 runs (VL on
  // levels alone only beside a levels-only scheme).
  EXPECT_TRUE(Contains(run.out, "(11 runs;")) << run.out;
  EXPECT_TRUE(fs::exists(folder / "report" / "index.html"));
  EXPECT_TRUE(fs::exists(folder / "report" / "volume.tfad")); // the series, compressed for the run

  const Result unknown = Tfad("experiment " + (folder / "dicom").string() + " --tf " + tf + " --schemes hq,best -o " +
                              (folder / "bad").string());
  EXPECT_NE(unknown.exitCode, 0);
  EXPECT_TRUE(Contains(unknown.err, "unknown scheme 'best'")) << unknown.err;
  EXPECT_FALSE(fs::exists(folder / "bad" / "volume.tfad")); // refused before any work
  const Result nothing = Tfad("experiment -o " + (folder / "none").string());
  EXPECT_NE(nothing.exitCode, 0);
  EXPECT_TRUE(Contains(nothing.err, "give INPUT")) << nothing.err;
}

namespace
{
/** A 5 x 4 x 3 image of `fill` with `special` at voxel (2, 1, 1), in the type of `fill`. */
template <typename TPixel>
void
WriteSmallImage(const fs::path & path, TPixel fill, TPixel special)
{
  using Image = itk::Image<TPixel, 3>;
  auto image = Image::New();
  image->SetRegions(typename Image::SizeType{ { 5, 4, 3 } });
  image->Allocate();
  image->FillBuffer(fill);
  image->SetPixel({ { 2, 1, 1 } }, special);
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetFileName(path.string());
  writer->SetInput(image);
  writer->Update();
}
} // namespace

TEST(CommandLine, ImageFilesAreReadInTheirOwnTypeAndRefusedWhereInt16CannotHoldAValue)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  tfad::RegisterImageIOFactories();
  WriteSmallImage<std::uint8_t>(folder / "u8.mha", 7, 255);
  WriteSmallImage<std::uint16_t>(folder / "u16.nrrd", 3, 32767);
  WriteSmallImage<float>(folder / "f.nii.gz", -1024.0f, 3071.0f);
  WriteSmallImage<std::uint16_t>(folder / "big.nrrd", 3, 40000);
  WriteSmallImage<float>(folder / "half.mha", 0.0f, 2.5f);
  for (const auto & [name, special] : std::vector<std::pair<std::string, int>>{ { "u8.mha", 255 }, { "u16.nrrd", 32767 }, { "f.nii.gz", 3071 } })
  {
    const fs::path sidecar = folder / (name + ".tfad"), back = folder / (name + ".back.nrrd");
    ASSERT_EQ(Tfad("compress " + (folder / name).string() + " -o " + sidecar.string()).exitCode, 0) << name;
    ASSERT_EQ(Tfad("decompress " + sidecar.string() + " --values stored -o " + back.string()).exitCode, 0) << name;
    auto reader = itk::ImageFileReader<itk::Image<std::int16_t, 3>>::New();
    reader->SetFileName(back.string());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetPixel({ { 2, 1, 1 } }), special) << name;
    EXPECT_EQ(reader->GetOutput()->GetPixel({ { 0, 0, 0 } }), name == "f.nii.gz" ? -1024 : name == "u8.mha" ? 7 : 3) << name;
  }
  const Result big = Tfad("compress " + (folder / "big.nrrd").string() + " -o " + (folder / "big.tfad").string());
  EXPECT_NE(big.exitCode, 0);
  EXPECT_TRUE(Contains(big.err, "big.nrrd: voxel value 40000.000000 is not an integer that int16 can hold")) << big.err;
  const Result half = Tfad("compress " + (folder / "half.mha").string() + " -o " + (folder / "half.tfad").string());
  EXPECT_NE(half.exitCode, 0);
  EXPECT_TRUE(Contains(half.err, "half.mha: voxel value 2.500000 is not an integer that int16 can hold")) << half.err;
  EXPECT_FALSE(fs::exists(folder / "big.tfad"));
  EXPECT_FALSE(fs::exists(folder / "half.tfad"));
}

TEST(CommandLine, ASidecarOverHttpReadsAsTheFileDoes)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  tfad::test::NginxServer server(folder / "nginx", TFAD_NGINX);
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 64 64 48").exitCode, 0);
  const std::string local = (server.Root() / "x.tfad").string(), url = server.Url("x.tfad");
  ASSERT_EQ(Tfad("compress " + (folder / "dicom").string() + " -o " + local).exitCode, 0);
  const std::string tf = " --tf " + std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json";

  const Result info = Tfad("info " + url);
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_TRUE(Contains(info.out, url + ": TFAD sidecar, format version")) << info.out;
  EXPECT_TRUE(Contains(info.out, "  fetched   ")) << info.out;
  const Result json = Tfad("info --json " + url), localJson = Tfad("info --json " + local);
  ASSERT_EQ(json.exitCode, 0) << json.err;
  auto withoutInput = [](const std::string & text) {
    auto j = nlohmann::json::parse(text);
    j.erase("path");
    j.erase("transfer");
    return j;
  };
  EXPECT_EQ(withoutInput(json.out), withoutInput(localJson.out));
  EXPECT_TRUE(nlohmann::json::parse(localJson.out).at("transfer").is_null());
  const auto transfer = nlohmann::json::parse(json.out).at("transfer");
  // The first 64 KiB, then what of the meta-data lies beyond them (here nothing: the file is small).
  const auto localBytes = nlohmann::json::parse(localJson.out).at("bytes");
  EXPECT_LE(transfer.at("requests").get<int>(), 2);
  EXPECT_GE(transfer.at("bytesFetched"), localBytes.at("metadata"));
  EXPECT_LE(transfer.at("bytesFetched").get<std::uint64_t>(), std::max<std::uint64_t>(65536, localBytes.at("metadata")));
  const Result selectJson = Tfad("select --json " + url + tf);
  ASSERT_EQ(selectJson.exitCode, 0) << selectJson.err;
  // A selection reads the meta-data only: no more than opening fetched.
  EXPECT_EQ(nlohmann::json::parse(selectJson.out).at("transfer"), transfer);

  const Result select = Tfad("select " + url + tf), localSelect = Tfad("select " + local + tf);
  ASSERT_EQ(select.exitCode, 0) << select.err;
  EXPECT_TRUE(Contains(select.out, localSelect.out.substr(0, localSelect.out.find("  stages")))) << select.out;
  for (const std::string interpolation : { "interblock", "expand" })
  {
    const Result remote = Tfad("render " + url + tf + " --width 48 --height 48 --interpolation " + interpolation + " -o " +
                               (folder / ("remote-" + interpolation + ".exr")).string());
    ASSERT_EQ(remote.exitCode, 0) << remote.err;
    EXPECT_TRUE(Contains(remote.out, "  fetched   ")) << remote.out;
    ASSERT_EQ(Tfad("render " + local + tf + " --width 48 --height 48 --interpolation " + interpolation + " -o " +
                   (folder / ("local-" + interpolation + ".exr")).string())
                .exitCode,
              0);
    const Result same = Tfad("diff " + (folder / ("remote-" + interpolation + ".exr")).string() + " " +
                             (folder / ("local-" + interpolation + ".exr")).string());
    EXPECT_TRUE(Contains(same.out, "ΔE_RMS 0.0000")) << same.out;
  }
  // ITK's reader takes the URL too (TFADImageIO).
  tfad::RegisterImageIOFactories();
  const auto read = [](const std::string & name) {
    auto reader = itk::ImageFileReader<itk::Image<std::int16_t, 3>>::New();
    reader->SetFileName(name);
    reader->Update();
    return itk::Image<std::int16_t, 3>::Pointer(reader->GetOutput());
  };
  const auto fromServer = read(url), fromFile = read(local);
  ASSERT_EQ(fromServer->GetLargestPossibleRegion(), fromFile->GetLargestPossibleRegion());
  EXPECT_TRUE(std::equal(fromFile->GetBufferPointer(), fromFile->GetBufferPointer() + 64 * 64 * 48, fromServer->GetBufferPointer()));
  EXPECT_EQ(fromServer->GetSpacing(), fromFile->GetSpacing());

  const Result missing = Tfad("render " + server.Url("missing.tfad") + tf + " -o " + (folder / "m.png").string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_EQ(missing.err, "tfad render: error: " + server.Url("missing.tfad") + ": header: bytes 0-65535: not found (HTTP 404)\n");
  EXPECT_FALSE(fs::exists(folder / "m.png"));
}
