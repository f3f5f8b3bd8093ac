// The classes of bad input and faults, each through the real executable: a clear error
// naming the file, exit 1, and nothing under a final name.
#include "tfadPrerequisite.h"
#include "tfadCommandLineTestSupport.h"
#include "tfadCrc32c.h"
#include "tfadSidecarFormat.h"
#include "tfadTestFolder.h"

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <tuple>

namespace fs = std::filesystem;

using tfad::test::Contains;
using tfad::test::Result;
using tfad::test::Tfad;

namespace
{
const std::string kTransferFunction = std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json";

/** A small phantom series and its sidecar in a fresh folder. */
fs::path
PhantomAndSidecar()
{
  const fs::path folder = tfad::test::FreshTestFolder();
  EXPECT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 48 40 36").exitCode, 0);
  EXPECT_EQ(Tfad("compress " + (folder / "dicom").string() + " -o " + (folder / "v.tfad").string()).exitCode, 0);
  return folder;
}

std::size_t
EntryCount(const fs::path & folder)
{
  return std::size_t(std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}
} // namespace

TEST(BadInput, AFullDiskIsAnErrorAndLeavesNoFile)
{
  // A file size limit stands in for a full disk: writes past it fail (EFBIG). 30 KiB holds
  // a part of each volume file, 2 KiB a part of one slice (48 x 40 x 2 bytes).
  const fs::path folder = PhantomAndSidecar();
  const fs::path out = folder / "out";
  fs::create_directory(out);
  for (const char * name : { "x.mha", "x.nii", "x.nii.gz", "x.nrrd", "series" })
  {
    const Result result =
      Tfad("decompress " + (folder / "v.tfad").string() + " -o " + (out / name).string(),
           name == std::string("series") ? "ulimit -f 2;" : "ulimit -f 30;");
    EXPECT_EQ(result.exitCode, 1) << name;
    EXPECT_TRUE(Contains(result.err, "tfad decompress: error: " + (out / name).string())) << result.err;
    EXPECT_EQ(EntryCount(out), 0u) << name;
  }
  const Result render = Tfad("render " + (folder / "v.tfad").string() + " --tf " + kTransferFunction + " -o " +
                               (out / "r.exr").string() + " --width 300 --height 300",
                             "ulimit -f 30;");
  EXPECT_EQ(render.exitCode, 1);
  EXPECT_EQ(EntryCount(out), 0u);
  // An experiment that fails half-way (its images past the limit) leaves no report, no images
  // and no empty folder; nor does one with a bad flag.
  const std::string report = (out / "report").string();
  const Result experiment = Tfad("experiment " + (folder / "v.tfad").string() + " --tf " + kTransferFunction + " -o " + report +
                                   " --schemes fast --ratios 15 --repeats 1 --no-sweep --size 64",
                                 "ulimit -f 30;");
  EXPECT_EQ(experiment.exitCode, 1) << experiment.err;
  EXPECT_TRUE(Contains(experiment.err, "tfad experiment: error: ")) << experiment.err;
  EXPECT_EQ(EntryCount(out), 0u);
  const Result badFlag = Tfad("experiment " + (folder / "v.tfad").string() + " --tf " + kTransferFunction + " -o " + report +
                              " --schemes best");
  EXPECT_NE(badFlag.exitCode, 0);
  EXPECT_EQ(EntryCount(out), 0u);
}

TEST(BadInput, TruncatedImageFilesAreRefused)
{
  const fs::path folder = PhantomAndSidecar();
  for (const char * name : { "x.mha", "x.nii", "x.nii.gz", "x.nrrd" })
  {
    const fs::path whole = folder / name;
    ASSERT_EQ(Tfad("decompress " + (folder / "v.tfad").string() + " -o " + whole.string()).exitCode, 0);
    fs::resize_file(whole, fs::file_size(whole) * 4 / 10);
    for (const std::string command : { "compress", "render" })
    {
      const Result result = Tfad(command + " " + whole.string() + " -o " + (folder / "cut").string() +
                                 (command == "render" ? ".exr --tf " + kTransferFunction : ".tfad"));
      EXPECT_EQ(result.exitCode, 1) << name << " " << command;
      EXPECT_TRUE(Contains(result.err, "tfad " + command + ": error: " + whole.string() + ": ")) << result.err;
      EXPECT_FALSE(fs::exists(folder / "cut.tfad"));
      EXPECT_FALSE(fs::exists(folder / "cut.exr"));
    }
  }
}

TEST(BadInput, ViewParametersOutsideTheirRangesAreRefusedOnTheCommandLineAndInScenes)
{
  const fs::path    folder = PhantomAndSidecar();
  const std::string render = "render " + (folder / "v.tfad").string() + " --tf " + kTransferFunction + " -o " +
                             (folder / "r.exr").string() + " ";
  // Usage errors (exit 2) from the flags' own checks, the rest (exit 1) from the scene's validation.
  for (const auto & [flags, exitCode, message] :
       { std::tuple{ "--azimuth nan", 2, "--azimuth: 'nan' is not a finite number\nRun 'tfad render --help' for the options." },
         std::tuple{ "--azimuth ''", 2, "--azimuth: '' is not a finite number\nRun 'tfad render --help' for the options." },
         std::tuple{ "--elevation ''", 2, "--elevation: '' is not a finite number\nRun 'tfad render --help' for the options." },
         std::tuple{ "--roll ''", 2, "--roll: '' is not a finite number\nRun 'tfad render --help' for the options." },
         std::tuple{ "--zoom nan", 2, "--zoom: 'nan' is not a positive number\nRun 'tfad render --help' for the options." },
         std::tuple{ "--step 1e-300", 1, "step 1e-300: must be a number from 0.01 to 100" },
         std::tuple{ "--step -1", 2, "--step: '-1' is not a positive number\nRun 'tfad render --help' for the options." },
         std::tuple{ "--ratio nan", 1, "lod.ratio nan: must be a number from 1 to 1e+06" } })
  {
    const Result result = Tfad(render + flags);
    EXPECT_EQ(result.exitCode, exitCode) << flags;
    EXPECT_EQ(result.err, std::string("tfad render: error: ") + message + "\n");
  }
  for (const char * background : { "--background 0,'',1", "--background ''" })
  {
    const Result result = Tfad(render + background);
    EXPECT_EQ(result.exitCode, 2) << background;
    EXPECT_EQ(result.err.rfind("tfad render: error: --background: ", 0), 0u) << result.err;
  }
  std::ofstream(folder / "scene.json") << R"({"camera": {"viewAngle": 180, "projection": "perspective"}})";
  const Result scene = Tfad(render + "--scene " + (folder / "scene.json").string());
  EXPECT_EQ(scene.err, "tfad render: error: " + (folder / "scene.json").string() +
                         ": camera.viewAngle 180: must be a number from 1 to 170\n");
  const Result select = Tfad("select " + (folder / "v.tfad").string() + " --tf " + kTransferFunction + " --elevation inf");
  EXPECT_EQ(select.exitCode, 2);
  EXPECT_EQ(select.err, "tfad select: error: --elevation: 'inf' is not a finite number\nRun 'tfad select --help' for the options.\n");
  EXPECT_FALSE(fs::exists(folder / "r.exr"));
  EXPECT_FALSE(fs::exists(folder / "r.png"));
}

TEST(BadInput, RenderOutputsAreChosenByExtensionAndAppearTogetherOrNotAtAll)
{
  const fs::path    folder = PhantomAndSidecar();
  const std::string render = "render " + (folder / "v.tfad").string() + " --tf " + kTransferFunction +
                             " --width 64 --height 64 -o ";
  const Result      unreachable = Tfad(render + (folder / "x.exr").string() + " --png " + (folder / "no" / "x.png").string());
  // The folder is checked before the work.
  EXPECT_EQ(unreachable.exitCode, 1);
  EXPECT_EQ(unreachable.err, "tfad render: error: " + (folder / "no" / "x.png").string() + ": the folder " +
                               (folder / "no").string() + " does not exist\n");
  EXPECT_TRUE(unreachable.out.empty()) << unreachable.out;
  EXPECT_FALSE(fs::exists(folder / "x.exr"));

  const Result png = Tfad(render + (folder / "r.png").string());
  EXPECT_EQ(png.exitCode, 0) << png.err;
  EXPECT_TRUE(Contains(png.out, "wrote " + (folder / "r.png").string() + "\n")) << png.out;
  EXPECT_EQ(std::ifstream(folder / "r.png", std::ios::binary).get(), 0x89); // the PNG signature, not EXR's
  EXPECT_FALSE(fs::exists(folder / "r.exr"));

  const Result jpeg = Tfad(render + (folder / "x.jpg").string());
  EXPECT_EQ(jpeg.err, "tfad render: error: " + (folder / "x.jpg").string() +
                        ": unknown image format '.jpg' (use .exr, or .png for a PNG alone)\n");
  EXPECT_FALSE(fs::exists(folder / "x.jpg"));
}

TEST(BadInput, AKilledSeriesWriteLeavesNoSeriesAndTheNextRunClearsItsRemains)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  const fs::path series = folder / "big";
  // Killed a moment after it starts writing slices: nothing may appear under the final name.
  // Killed once its first slice is written (600 slices take seconds more): no fixed delay.
  const Result killed = Tfad("phantom abdomen -o " + series.string() + " --size 256 256 600 & pid=$!; "
                             "while [ -z \"$(ls " + folder.string() + "/.big.part*/ 2>/dev/null)\" ]; do sleep 0.01; done; "
                             "kill -9 $pid; wait $pid; echo; true;", "");
  (void)killed;
  EXPECT_FALSE(fs::exists(series));
  ASSERT_EQ(EntryCount(folder), 1u); // the hidden temporary folder of the killed run
  EXPECT_TRUE(Contains(fs::directory_iterator(folder)->path().filename().string(), ".big.part"));
  ASSERT_EQ(Tfad("phantom abdomen -o " + series.string() + " --size 16 16 4").exitCode, 0);
  EXPECT_EQ(EntryCount(folder), 1u);
  EXPECT_EQ(EntryCount(series), 4u);
  // The folders above a new series are made, as before the series became atomic.
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "new" / "deep").string() + " --size 16 16 2").exitCode, 0);
  EXPECT_EQ(EntryCount(folder / "new" / "deep"), 2u);
}

TEST(BadInput, AlteredSidecarHeadersAndAbsurdSizesAreRefused)
{
  const fs::path folder = PhantomAndSidecar();
  const Result   limited = Tfad("decompress " + (folder / "v.tfad").string() + " -o " + (folder / "x.nii").string(),
                                "TFAD_MEMORY_LIMIT=100K");
  EXPECT_EQ(limited.err, "tfad decompress: error: " + (folder / "v.tfad").string() +
                           ": the volume needs 135 KiB (48 x 40 x 36 x 2 bytes), more than the memory limit of 100 KiB "
                           "(the machine's memory or address-space limit, or TFAD_MEMORY_LIMIT)\n");
  EXPECT_FALSE(fs::exists(folder / "x.nii"));
  // A render's multiresolution volume is held to the limit too.
  const std::string tf = std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json";
  const Result rendered = Tfad("render " + (folder / "v.tfad").string() + " --scheme full --tf " + tf + " -o " +
                                (folder / "r.exr").string(), "TFAD_MEMORY_LIMIT=100K");
  EXPECT_EQ(rendered.exitCode, 1);
  EXPECT_TRUE(Contains(rendered.err, ": the selected blocks' samples needs ")) << rendered.err;
  EXPECT_TRUE(Contains(rendered.err, "more than the memory limit of 100 KiB")) << rendered.err;
  EXPECT_FALSE(fs::exists(folder / "r.exr"));
  // Fields forged consistently, the header's CRC recomputed: a WQ step on the lossless file, and
  // the z size 36 -> 33 (the same three block layers). Both are refused on opening.
  for (const auto & [offset, value] : { std::pair<std::size_t, std::uint16_t>{ 272, 2 }, { 24, 33 } })
  {
    std::string bytes;
    {
      std::ifstream in(folder / "v.tfad", std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::memcpy(bytes.data() + offset, &value, sizeof(value));
    const std::uint32_t crc = tfad::Crc32c(bytes.data(), tfad::sidecar::kHeaderSize - 4);
    std::memcpy(bytes.data() + tfad::sidecar::kHeaderSize - 4, &crc, sizeof(crc));
    const fs::path forged = folder / ("forged-" + std::to_string(offset) + ".tfad");
    std::ofstream(forged, std::ios::binary) << bytes;
    const std::string refusal = forged.string() + ": tables: checksum mismatch (the section, or the header fields it is "
                                                  "bound to, changed)\n";
    const Result info = Tfad("info " + forged.string());
    EXPECT_EQ(info.exitCode, 1) << offset;
    EXPECT_EQ(info.err, "tfad info: error: " + refusal) << offset;
    const Result render = Tfad("render " + forged.string() + " --scheme full --tf " + tf + " -o " + (folder / "f.png").string());
    EXPECT_EQ(render.err, "tfad render: error: " + refusal) << offset;
    EXPECT_FALSE(fs::exists(folder / "f.png"));
  }
  // A header announcing 4096^3 voxels (16.7 million blocks) is refused before the reader makes
  // its per-block index and meta-data (9 GiB): above the memory limit by its size, below it by
  // the binding, which the tables' CRC checks before the index is inflated.
  std::string bytes;
  {
    std::ifstream in(folder / "v.tfad", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (const std::size_t axis : { 0, 1, 2 })
  {
    const std::uint32_t side = 4096;
    const double        spacing = 1.0; // mm: an extent a CT can have
    std::memcpy(bytes.data() + 16 + 4 * axis, &side, sizeof(side));
    std::memcpy(bytes.data() + 28 + 8 * axis, &spacing, sizeof(spacing));
  }
  const std::uint32_t blocks = 256u * 256u * 256u, crc = 0;
  std::memcpy(bytes.data() + 284, &blocks, sizeof(blocks));
  std::memcpy(bytes.data() + tfad::sidecar::kHeaderSize - 4, &crc, sizeof(crc));
  const std::uint32_t headerCrc = tfad::Crc32c(bytes.data(), tfad::sidecar::kHeaderSize - 4);
  std::memcpy(bytes.data() + tfad::sidecar::kHeaderSize - 4, &headerCrc, sizeof(headerCrc));
  std::ofstream(folder / "huge.tfad", std::ios::binary) << bytes;
  const Result huge = Tfad("info " + (folder / "huge.tfad").string(), "TFAD_MEMORY_LIMIT=1G");
  EXPECT_EQ(huge.exitCode, 1);
  EXPECT_TRUE(Contains(huge.err, "huge.tfad: header: the block index and meta-data (16777216 blocks) needs ")) << huge.err;
  EXPECT_TRUE(Contains(huge.err, "more than the memory limit of 1 GiB")) << huge.err;
  EXPECT_TRUE(Contains(huge.err, "TFAD_MEMORY_LIMIT")) << huge.err;
  const Result forged = Tfad("info " + (folder / "huge.tfad").string(), "TFAD_MEMORY_LIMIT=16G");
  EXPECT_EQ(forged.err, "tfad info: error: " + (folder / "huge.tfad").string() +
                          ": tables: checksum mismatch (the section, or the header fields it is bound to, changed)\n");
}

TEST(BadInput, MessagesHaveOneFormAndSayWhy)
{
  const fs::path folder = PhantomAndSidecar();
  std::ofstream(folder / "damaged.tfad") << "TFAX and then nothing a sidecar would hold";
  for (const std::string command : { "info", "decompress", "render" })
  {
    const std::string output = command == "info"     ? ""
                               : command == "render" ? " -o " + (folder / "x.exr").string() + " --tf " + kTransferFunction
                                                     : " -o " + (folder / "x.nii").string();
    const Result      result = Tfad(command + " " + (folder / "damaged.tfad").string() + output);
    EXPECT_EQ(result.err, "tfad " + command + ": error: " + (folder / "damaged.tfad").string() +
                            ": header: bad magic: not a .tfad file\n")
      << command;
  }
  const Result create = Tfad("compress " + (folder / "dicom").string() + " -o " + (folder / "none" / "x.tfad").string());
  EXPECT_EQ(create.err, "tfad compress: error: " + (folder / "none" / "x.tfad").string() + ": the folder " +
                          (folder / "none").string() + " does not exist\n");
  const Result unknown = Tfad("bogus");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_EQ(unknown.err, "tfad: 'bogus' is not a tfad command; the commands are phantom, info, convert, compress, "
                         "decompress, render, diff, select, experiment.\n");
}

namespace
{
/** One attribute of a DICOM file, as DCMTK reads it. */
std::string
Attribute(const fs::path & file, const DcmTagKey & tag)
{
  DcmFileFormat format;
  OFString      value;
  EXPECT_TRUE(format.loadFile(file.string().c_str()).good()) << file;
  format.getDataset()->findAndGetOFStringArray(tag, value);
  return value.c_str();
}

/** David Clunie's IOD checker (dicom3tools): warnings may stay, errors may not. */
void
ExpectNoIodErrors(const fs::path & file)
{
  const Result check = tfad::test::Shell("dciodvfy " + file.string());
  EXPECT_EQ(check.exitCode, 0) << "dciodvfy (dicom3tools) is missing: scripts/setup.sh installs it";
  EXPECT_FALSE(Contains(check.err, "Error")) << file << ":\n" << check.err;
}
} // namespace


TEST(BadInput, DecompressedSeriesCarryTheSourceIdentityUnderNewUidsAndPassTheIodCheck)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  for (const std::string variant : { "straight", "tilted" })
  {
    const fs::path source = folder / variant, out = folder / (variant + "-back");
    ASSERT_EQ(Tfad("phantom abdomen -o " + source.string() + " --size 24 24 6" + (variant == "tilted" ? " --tilt 12" : ""))
                .exitCode,
              0);
    ASSERT_EQ(Tfad("compress " + source.string() + " -o " + (folder / (variant + ".tfad")).string()).exitCode, 0);
    const Result back = Tfad("decompress " + (folder / (variant + ".tfad")).string() + " -o " + out.string());
    ASSERT_EQ(back.exitCode, 0) << back.err;
    const fs::path a = source / "IM00001.dcm", b = out / "IM00001.dcm";
    for (const DcmTagKey & same : { DCM_PatientName, DCM_PatientID, DCM_StudyInstanceUID, DCM_FrameOfReferenceUID,
                                    DCM_StudyDescription })
    {
      EXPECT_EQ(Attribute(b, same), Attribute(a, same)) << variant << " " << DcmTag(same).getTagName();
    }
    for (const DcmTagKey & fresh : { DCM_SeriesInstanceUID, DCM_SOPInstanceUID })
    {
      EXPECT_NE(Attribute(b, fresh), Attribute(a, fresh)) << variant << " " << DcmTag(fresh).getTagName();
    }
    if (variant == "tilted")
    {
      EXPECT_EQ(Attribute(b, DCM_ImageType), "DERIVED\\SECONDARY\\AXIAL");
      EXPECT_EQ(Attribute(b, DCM_DerivationDescription),
                "TFAD lossless of the slices resampled onto an orthogonal grid from series " +
                  Attribute(a, DCM_SeriesInstanceUID));
      // Each plane names its nearest source slice: the first plane the first, the last the last.
      for (const char * name : { "IM00001.dcm", "IM00006.dcm" })
      {
        DcmFileFormat format;
        ASSERT_TRUE(format.loadFile((out / name).string().c_str()).good());
        DcmItem * item = nullptr;
        ASSERT_TRUE(format.getDataset()->findAndGetSequenceItem(DCM_SourceImageSequence, item, 0).good()) << name;
        OFString referenced;
        item->findAndGetOFString(DCM_ReferencedSOPInstanceUID, referenced);
        EXPECT_EQ(std::string(referenced.c_str()), Attribute(source / name, DCM_SOPInstanceUID)) << name;
      }
    }
    else
    {
      EXPECT_EQ(Attribute(b, DCM_ImageType), "ORIGINAL\\PRIMARY\\AXIAL");
      // A reduced level overshoots the 12 stored bits at edges: a derived series of int16 values.
      const fs::path l8 = folder / "straight-l8";
      const Result   reduced = Tfad("decompress " + (folder / "straight.tfad").string() + " --level 8 -o " + l8.string());
      ASSERT_EQ(reduced.exitCode, 0) << reduced.err;
      EXPECT_EQ(Attribute(l8 / "IM00001.dcm", DCM_ImageType), "DERIVED\\SECONDARY\\AXIAL");
      EXPECT_EQ(Attribute(l8 / "IM00001.dcm", DCM_BitsStored), "16");
      ExpectNoIodErrors(l8 / "IM00001.dcm");
    }
    ExpectNoIodErrors(b);
  }
}

TEST(BadInput, ADecompressedRealTiltedSeriesPassesTheIodCheck)
{
  const fs::path series = fs::path(TFAD_SHARED_DATA_DIR) / "dcm_qa_ct" / "philips-tilt-s3010";
  if (!fs::exists(series))
  {
    TFAD_PREREQUISITE_MISSING("shared test data dcm_qa_ct is absent");
  }
  const fs::path folder = tfad::test::FreshTestFolder();
  ASSERT_EQ(Tfad("compress " + series.string() + " -o " + (folder / "tilt.tfad").string()).exitCode, 0);
  ASSERT_EQ(Tfad("decompress " + (folder / "tilt.tfad").string() + " -o " + (folder / "back").string()).exitCode, 0);
  for (const char * name : { "IM00001.dcm", "IM00058.dcm" })
  {
    ExpectNoIodErrors(folder / "back" / name);
    EXPECT_EQ(Attribute(folder / "back" / name, DCM_ImageType), "DERIVED\\SECONDARY\\AXIAL");
  }
}

TEST(BadInput, ImageFileGeometryIsValidatedWhereItEnters)
{
  const fs::path folder = PhantomAndSidecar();
  ASSERT_EQ(Tfad("decompress " + (folder / "v.tfad").string() + " -o " + (folder / "v.mha").string()).exitCode, 0);
  std::ifstream     in(folder / "v.mha", std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)), {});
  const auto        edited = [&](const std::string & key, const std::string & line) {
    const auto  start = original.find(key), end = original.find('\n', start);
    std::string text = original;
    text.replace(start, end - start, line);
    const fs::path path = folder / (key + ".mha");
    std::ofstream(path, std::ios::binary) << text;
    return Tfad("compress " + path.string() + " -o " + (folder / "x.tfad").string()).err;
  };
  EXPECT_TRUE(Contains(edited("TransformMatrix", "TransformMatrix = 1 0 0 0.6 0.8 0 0 0 1"),
                       "TransformMatrix.mha: geometry: directions [1, 0, 0] and [0.6, 0.8, 0] are not orthogonal"));
  EXPECT_TRUE(Contains(edited("ElementSpacing", "ElementSpacing = 1 0 1"),
                       "ElementSpacing.mha: geometry: spacing [1, 0, 1] is not positive and finite"));
  EXPECT_FALSE(fs::exists(folder / "x.tfad"));
}
