// What a user of git, gdcmconv or dcm2niix expects of a command line: --version, every default
// in --help, one overwriting rule, machine-readable output, progress that never goes back.
#include "tfadCommandLineTestSupport.h"
#include "tfadProgressBar.h"
#include "tfadTestFolder.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

using tfad::test::Contains;
using tfad::test::Result;
using tfad::test::Slurp;
using tfad::test::Tfad;

namespace
{
const std::string kTransferFunction = std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json";

/** A small abdomen phantom series and its sidecar in `folder`. */
void
MakeSeriesAndSidecar(const fs::path & folder)
{
  ASSERT_EQ(Tfad("phantom abdomen -o " + (folder / "dicom").string() + " --size 40 36 24").exitCode, 0);
  ASSERT_EQ(Tfad("compress " + (folder / "dicom").string() + " -o " + (folder / "v.tfad").string()).exitCode, 0);
}

/** The option entries of a --help text: the first line of each, and the description lines under it. */
std::vector<std::pair<std::string, std::string>>
HelpOptions(const std::string & help)
{
  std::vector<std::pair<std::string, std::string>> options;
  std::istringstream                               lines(help);
  bool                                             inOptions = false;
  for (std::string line; std::getline(lines, line);)
  {
    if (line.rfind("Options:", 0) == 0)
    {
      inOptions = true;
    }
    else if (inOptions && line.rfind("  -", 0) == 0)
    {
      options.push_back({ line, line });
    }
    else if (inOptions && !options.empty() && line.rfind("    ", 0) == 0)
    {
      options.back().second += line;
    }
  }
  return options;
}
} // namespace

TEST(CommandLineUsage, VersionNamesTheBuildAndItsLibraries)
{
  for (const char * flag : { "--version", "-V" })
  {
    const Result version = Tfad(flag);
    EXPECT_EQ(version.exitCode, 0) << flag << version.err;
    for (const char * part : { "tfad 0.1.0 (", " build, sidecar format 5)", "\nITK 5.2", "\nDCMTK 3.6", ", GDCM 3.",
                               "\nOpenEXR 3.", ", libpng 1.6", ", zlib 1." })
    {
      EXPECT_TRUE(Contains(version.out, part)) << flag << " lacks " << part << ":\n" << version.out;
    }
  }
}

TEST(CommandLineUsage, HelpStatesEveryDefault)
{
  // An option that takes a value shows "=DEFAULT" or says its default in words; a required one
  // has none. Flags are off unless given.
  for (const char * command :
       { "phantom", "info", "convert", "compress", "decompress", "render", "diff", "select", "experiment" })
  {
    const Result help = Tfad(std::string(command) + " --help");
    ASSERT_EQ(help.exitCode, 0) << command;
    const auto options = HelpOptions(help.out);
    ASSERT_GT(options.size(), 2u) << help.out;
    for (const auto & [first, whole] : options)
    {
      const std::string name = first.substr(0, first.find_first_of(" \t", 2));
      const bool        flag = first.find(" TEXT") == std::string::npos && first.find(" FLOAT") == std::string::npos &&
                        first.find(" UINT") == std::string::npos && first.find(" INT") == std::string::npos;
      if (flag || Contains(first, "REQUIRED"))
      {
        continue;
      }
      const bool shown = Contains(first, "=") && !Contains(first, "=[]");
      EXPECT_TRUE(shown || Contains(whole, "default")) << "tfad " << command << " " << name << ":\n" << whole;
    }
  }
  const Result render = Tfad("render --help");
  EXPECT_TRUE(Contains(render.out, "--threads UINT:UINT in [1 - 1024]\n")) << render.out; // not "=0"
  for (const char * part : { "--step FLOAT:POSITIVE=0.5", "--ratio FLOAT:FLOAT in [1 - 1e+06]=15",
                             "--scheme TEXT:{full,virtually-lossless,hq,fast,rece,uni}=fast", "--azimuth FLOAT:NUMBER=0",
                             "--width UINT:INT in [1 - 16384]=512" })
  {
    EXPECT_TRUE(Contains(render.out, part)) << part << "\n" << render.out;
  }
}

TEST(CommandLineUsage, AnExistingOutputFileIsReplacedOnlyWithForce)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  MakeSeriesAndSidecar(folder);
  const std::string dicom = (folder / "dicom").string(), sidecar = (folder / "v.tfad").string();
  const std::string render = "render " + sidecar + " --tf " + kTransferFunction + " --width 32 --height 32 -o ";
  struct Case
  {
    std::string command, output;
  };
  const std::vector<Case> cases{
    { "compress " + dicom + " -o ", (folder / "v.tfad").string() },
    { "convert " + dicom + " -o ", (folder / "x.nrrd").string() },
    { "decompress " + sidecar + " -o ", (folder / "x.mha").string() },
    { render, (folder / "r.png").string() },
    { render, (folder / "r.exr").string() },
  };
  for (const Case & c : cases)
  {
    if (!fs::exists(c.output))
    {
      std::ofstream(c.output) << "old";
    }
    const auto   before = fs::last_write_time(c.output);
    const Result refused = Tfad(c.command + c.output);
    EXPECT_EQ(refused.exitCode, 1) << c.command;
    EXPECT_TRUE(Contains(refused.err, ": error: " + c.output + ": exists; --force replaces it")) << refused.err;
    EXPECT_EQ(fs::last_write_time(c.output), before) << c.output;
    const Result forced = Tfad(c.command + c.output + " --force");
    EXPECT_EQ(forced.exitCode, 0) << c.command << forced.err;
    EXPECT_GT(fs::file_size(c.output), 3u) << c.output;
  }
  // The PNG beside an .exr counts as an output as well.
  fs::remove(folder / "r.exr");
  const Result beside = Tfad(render + (folder / "r.exr").string());
  EXPECT_EQ(beside.exitCode, 1);
  EXPECT_TRUE(Contains(beside.err, (folder / "r.png").string() + ": exists; --force replaces it")) << beside.err;
  EXPECT_FALSE(fs::exists(folder / "r.exr"));
  // A folder where a file goes is refused even with --force.
  fs::create_directory(folder / "folder.nrrd");
  const Result intoFolder = Tfad("convert " + dicom + " -f -o " + (folder / "folder.nrrd").string());
  EXPECT_EQ(intoFolder.exitCode, 1);
  EXPECT_TRUE(Contains(intoFolder.err, "folder.nrrd: is a folder; give a file name")) << intoFolder.err;
}

TEST(CommandLineUsage, OutputFoldersMustBeNewOrEmpty)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  MakeSeriesAndSidecar(folder);
  fs::create_directory(folder / "full");
  std::ofstream(folder / "full" / "keep.txt") << "mine";
  for (const std::string & command :
       { std::string("phantom heart --size 16 16 4 -o "), "decompress " + (folder / "v.tfad").string() + " -o " })
  {
    const Result refused = Tfad(command + (folder / "full").string());
    EXPECT_EQ(refused.exitCode, 1) << command;
    EXPECT_TRUE(Contains(refused.err, (folder / "full").string() + ": exists and is not an empty folder; choose a new one"))
      << refused.err;
  }
  const std::string experiment = "experiment " + (folder / "v.tfad").string() + " --tf " + kTransferFunction +
                                 " --ratios 8 --schemes fast --size 32 --repeats 1 --no-sweep -o " + (folder / "full").string();
  const Result refused = Tfad(experiment);
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_TRUE(Contains(refused.err, "exists and is not an empty folder")) << refused.err;
  EXPECT_FALSE(fs::exists(folder / "full" / "index.html"));
  const Result forced = Tfad(experiment + " --force");
  EXPECT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_TRUE(fs::exists(folder / "full" / "index.html"));
  EXPECT_EQ(Slurp(folder / "full" / "keep.txt"), "mine");
}

TEST(CommandLineUsage, InfoAndSelectSpeakJson)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  MakeSeriesAndSidecar(folder);

  const Result series = Tfad("info --json " + (folder / "dicom").string());
  ASSERT_EQ(series.exitCode, 0) << series.err;
  const nlohmann::json dicom = nlohmann::json::parse(series.out);
  EXPECT_EQ(dicom["schema"], "tfad-info/1");
  EXPECT_EQ(dicom["kind"], "dicom");
  EXPECT_EQ(dicom["filesSeen"], 24);
  EXPECT_EQ(dicom["described"]["geometry"]["size"], nlohmann::json::array({ 40, 36, 24 }));
  EXPECT_EQ(dicom["described"]["encoding"]["bitsStored"], 12);
  EXPECT_EQ(dicom["described"]["encoding"]["rescaleIntercept"], -1024.0);
  EXPECT_EQ(dicom["described"]["encoding"]["paddingValue"], nullptr);
  EXPECT_EQ(dicom["described"]["sliceSpacing"]["uniform"], true);
  EXPECT_EQ(dicom["described"]["gantryTilt"]["tagDegrees"], nullptr);

  const Result info = Tfad("info --json " + (folder / "v.tfad").string());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const nlohmann::json sidecar = nlohmann::json::parse(info.out);
  EXPECT_EQ(sidecar["kind"], "sidecar");
  EXPECT_EQ(sidecar["formatVersion"], 5);
  EXPECT_EQ(sidecar["lossless"], true);
  EXPECT_EQ(sidecar["blocks"]["count"], 3 * 3 * 2);
  EXPECT_EQ(sidecar["blocks"]["grid"], nlohmann::json::array({ 3, 3, 2 }));
  EXPECT_EQ(sidecar["levels"].size(), 5u);
  std::uint64_t levelBytes = 0;
  for (const auto & level : sidecar["levels"])
  {
    levelBytes += level["bytes"].get<std::uint64_t>();
  }
  EXPECT_EQ(levelBytes, sidecar["bytes"]["data"].get<std::uint64_t>());
  EXPECT_EQ(sidecar["levels"][4]["level"], "L16");
  EXPECT_EQ(sidecar["layerShifts"]["L16"], nlohmann::json::array({ 6, 3, 0 }));

  const Result select = Tfad("select --json " + (folder / "v.tfad").string() + " --tf " + kTransferFunction +
                             " --scheme hq --ratio 6");
  ASSERT_EQ(select.exitCode, 0) << select.err;
  const nlohmann::json selection = nlohmann::json::parse(select.out);
  EXPECT_EQ(selection["schema"], "tfad-select/1");
  EXPECT_EQ(selection["scheme"], "hq");
  EXPECT_EQ(selection["targetRatio"], 6.0);
  std::size_t blocks = 0;
  for (const auto & [level, count] : selection["blocks"]["levels"].items())
  {
    blocks += count.get<std::size_t>();
  }
  EXPECT_EQ(blocks, 18u);
  EXPECT_EQ(selection["blocks"]["total"], 18);
  EXPECT_GE(selection["achievedRatio"].get<double>(), 6.0 * 0.99);

  const Result full = Tfad("select --json " + (folder / "v.tfad").string() + " --tf " + kTransferFunction + " --scheme full");
  ASSERT_EQ(full.exitCode, 0) << full.err;
  const nlohmann::json reference = nlohmann::json::parse(full.out);
  EXPECT_EQ(reference["targetRatio"], nullptr); // full takes none
  EXPECT_EQ(reference["blocks"]["levels"]["L16"], 18);
}

TEST(CommandLineUsage, MessagesOnGoodInput)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  MakeSeriesAndSidecar(folder);
  const Result full = Tfad("select " + (folder / "v.tfad").string() + " --tf " + kTransferFunction + " --scheme full");
  EXPECT_TRUE(Contains(full.out, "scheme full, occlusion ")) << full.out;
  EXPECT_FALSE(Contains(full.out, "target ratio")) << full.out;
  const Result info = Tfad("info " + (folder / "dicom").string());
  EXPECT_TRUE(Contains(info.out, "(largest deviation 0 mm)")) << info.out;
}

TEST(CommandLineUsage, ProgressNeverGoesBackwards)
{
  // Threads finishing parts out of order report fractions out of order.
  std::FILE * log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  {
    tfad::ProgressBar bar("decoding", log, std::chrono::milliseconds(0));
    for (double fraction : { 0.12, 0.35, 0.31, 0.5, 0.49, 0.97, 0.9, 1.0, 1.0 })
    {
      bar.Update(fraction);
    }
  }
  std::rewind(log);
  std::string text(4096, '\0');
  text.resize(std::fread(text.data(), 1, text.size(), log));
  std::fclose(log);
  EXPECT_EQ(text, "decoding: 10%\ndecoding: 30%\ndecoding: 50%\ndecoding: 90%\ndecoding: 100%\n");
}

TEST(CommandLineUsage, SlicerPresetsRenderAsTheyAsk)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  MakeSeriesAndSidecar(folder);
  // Two presets in the shape of Slicer's presets.xml (values made up): a shaded CT one, a MIP one.
  std::ofstream(folder / "presets.xml")
    << R"(<MRML><VolumeProperty name="Test-Bone" shade="1" ambient="0.1" diffuse="0.9" specular="0.2" specularPower="10" )"
       R"(scalarOpacity="6 -2000 0 100 0 600 0.6" colorTransfer="8 -2000 0 0 0 600 1 0.9 0.8"/>)"
       R"(<VolumeProperty name="Test-MIP" shade="1" ambient="0.1" diffuse="0.9" specular="0.2" specularPower="10" )"
       R"(scalarOpacity="6 -2000 0 -500 0 800 1" colorTransfer="4 0 1 1 1"/></MRML>)";
  const std::string presets = (folder / "presets.xml").string();
  const std::string render = "render " + (folder / "v.tfad").string() + " --width 48 --height 48 -f -o " +
                             (folder / "r.png").string() + " --tf " + presets;
  const Result bone = Tfad(render + ":Test-Bone");
  ASSERT_EQ(bone.exitCode, 0) << bone.err;
  EXPECT_TRUE(Contains(bone.out, "shading on (ambient 0.1, diffuse 0.9, specular 0.2, power 10)")) << bone.out;
  const Result flat = Tfad(render + ":Test-Bone --shading off");
  EXPECT_TRUE(Contains(flat.out, "shading off")) << flat.out;

  const Result mip = Tfad(render + ":Test-MIP");
  ASSERT_EQ(mip.exitCode, 0) << mip.err;
  EXPECT_TRUE(Contains(mip.out, "occlusion off")) << mip.out; // a projection has none
  EXPECT_TRUE(Contains(mip.out, "shading none (mip: the TF at the ray's extreme value)")) << mip.out;
  const Result composite = Tfad(render + ":Test-MIP --compositing composite");
  EXPECT_TRUE(Contains(composite.out, "shading on (ambient 0.1")) << composite.out;
  const Result select = Tfad("select --json " + (folder / "v.tfad").string() + " --tf " + presets + ":Test-MIP --occlusion on");
  ASSERT_EQ(select.exitCode, 0) << select.err;
  EXPECT_EQ(nlohmann::json::parse(select.out)["occlusion"], false);
  const Result bad = Tfad(render + ":Test-MIP --compositing average");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(Contains(bad.err, "tfad render: error: --compositing: average not in {composite,mip,minip}")) << bad.err;
}

TEST(CommandLineUsage, WhatANewUserTripsOnIsSaidOrDoneAsExpected)
{
  const fs::path folder = tfad::test::FreshTestFolder();
  MakeSeriesAndSidecar(folder);
  const std::string sidecar = (folder / "v.tfad").string();
  // Options before the command, as git takes them.
  const Result info = Tfad("--threads 1 info " + sidecar);
  EXPECT_EQ(info.exitCode, 0) << info.err;
  EXPECT_TRUE(Contains(info.out, "TFAD sidecar")) << info.out;
  // decompress: .mhd is MetaImage, header and raw; an unknown extension is refused naming the known.
  const Result mhd = Tfad("decompress " + sidecar + " -o " + (folder / "x.mhd").string());
  ASSERT_EQ(mhd.exitCode, 0) << mhd.err;
  EXPECT_TRUE(Contains(Slurp(folder / "x.mhd"), "\nElementDataFile = x.raw\n")) << Slurp(folder / "x.mhd");
  EXPECT_EQ(fs::file_size(folder / "x.raw"), 2u * 40 * 36 * 24);
  const Result again = Tfad("decompress " + sidecar + " -o " + (folder / "y.mhd").string() + " --values stored");
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(fs::file_size(folder / "y.raw"), 2u * 40 * 36 * 24);
  const Result jpg = Tfad("decompress " + sidecar + " -o " + (folder / "x.jpg").string());
  EXPECT_EQ(jpg.exitCode, 2);
  EXPECT_TRUE(Contains(jpg.err, "x.jpg: not a file type tfad writes; give .nrrd, .mha, .mhd, .nii, .nii.gz, or a folder")) << jpg.err;
  EXPECT_FALSE(fs::exists(folder / "x.jpg"));
  // A folder ending in / is a series; it keeps the source's description and says what was done.
  const Result series = Tfad("decompress " + sidecar + " -o " + (folder / "series").string() + "/");
  ASSERT_EQ(series.exitCode, 0) << series.err;
  const Result seriesInfo = Tfad("info " + (folder / "series").string());
  EXPECT_TRUE(Contains(seriesInfo.out, "Description:          abdomen phantom, seed 1 (TFAD lossless)\n")) << seriesInfo.out;
  // render from a sidecar without --scheme says it is lossy; numbers as a person writes them.
  const std::string render = "render " + sidecar + " --tf " + kTransferFunction + " --width 32 --height 32 --threads 1 -o ";
  const Result      lossy = Tfad(render + (folder / "r.png").string());
  ASSERT_EQ(lossy.exitCode, 0) << lossy.err;
  EXPECT_TRUE(Contains(lossy.err, "note: no --scheme: rendering fast at 15:1, which is lossy (--scheme full reads every block)\n"))
    << lossy.err;
  EXPECT_TRUE(Contains(lossy.out, " ms (1 thread, step 0.5 mm")) << lossy.out;
  const Result full = Tfad(render + (folder / "f.png").string() + " --scheme full");
  EXPECT_FALSE(Contains(full.err, "note: no --scheme")) << full.err;
  // diff compares the float renders and says so.
  const Result diff = Tfad("diff " + (folder / "r.png").string() + " " + (folder / "f.png").string());
  EXPECT_EQ(diff.exitCode, 2);
  EXPECT_TRUE(Contains(diff.err, "tfad diff compares OpenEXR renders (.exr")) << diff.err;
  // --paper finds the real CT where it is told, not in a build tree a user's install does not have.
  const Result help = Tfad("experiment --help");
  EXPECT_TRUE(Contains(help.out, "(default: none, left out)")) << help.out;
  // experiment: a folder that holds files is refused naming --force; bad flags leave no folder.
  fs::create_directories(folder / "full");
  std::ofstream(folder / "full" / "notes.txt") << "mine";
  const Result busy = Tfad("experiment " + sidecar + " --tf " + kTransferFunction + " -o " + (folder / "full").string());
  EXPECT_EQ(busy.exitCode, 1);
  EXPECT_TRUE(Contains(busy.err, "or --force writes the report into it")) << busy.err;
  const Result bad = Tfad("experiment " + sidecar + " --tf " + kTransferFunction + " --schemes best -o " +
                          (folder / "fresh").string());
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_FALSE(fs::exists(folder / "fresh"));
}
