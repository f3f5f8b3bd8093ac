// Each view, render and selection option of the command line changes what it says it changes,
// and nothing where it should change nothing.
#include "tfadCommandLineTestSupport.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;
using tfad::test::Contains;
using tfad::test::Result;
using tfad::test::Tfad;

namespace
{
const std::string kTf = std::string(TFAD_SOURCE_DIR) + "/ExampleData/TransferFunctions/abdomen.json";

class CommandLineOptions : public ::testing::Test
{
protected:
  /** A series, its sidecar and a base render for each test (ctest runs each in a process of its own). */
  void SetUp() override
  {
    folder = tfad::test::FreshTestFolder();
    ASSERT_EQ(Tfad("phantom abdomen -o " + Path("dicom") + " --size 128 112 96").exitCode, 0);
    ASSERT_EQ(Tfad("compress " + Path("dicom") + " -o " + Path("v.tfad")).exitCode, 0);
    ASSERT_EQ(Tfad("render " + Path("v.tfad") + " --tf " + kTf + " --scheme full --width 48 --height 48 -o " + Path("base.exr")).exitCode, 0);
  }

  std::string Path(const std::string & name) const { return (folder / name).string(); }

  /** Renders at full resolution with `options` (beside the base's) and returns the render's output. */
  Result Render(const std::string & name, const std::string & options) { return RenderWith(name, "--scheme full " + options); }
  /** Renders with `options` alone, the TF and size aside. */
  Result RenderWith(const std::string & name, const std::string & options)
  {
    const Result r = Tfad("render " + Path("v.tfad") + " --tf " + kTf + " --width 48 --height 48 " + options + " -o " +
                          Path(name + ".exr"));
    EXPECT_EQ(r.exitCode, 0) << options << "\n" << r.err;
    return r;
  }
  /** ΔE_RMS of a render against the base. */
  double DeltaE(const std::string & name) { return DeltaE("base", name); }
  /** ΔE_RMS of render `b` against render `a`. */
  double DeltaE(const std::string & a, const std::string & b)
  {
    const Result diff = Tfad("diff " + Path(a + ".exr") + " " + Path(b + ".exr"));
    EXPECT_EQ(diff.exitCode, 0) << diff.err;
    return std::stod(diff.out.substr(diff.out.find("ΔE_RMS") + std::string("ΔE_RMS").size()));
  }
  nlohmann::json Select(const std::string & options)
  {
    const Result r = Tfad("select " + Path("v.tfad") + " --tf " + kTf + " --json " + options);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  fs::path folder;
};

std::string
Bytes(const fs::path & path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
} // namespace

TEST_F(CommandLineOptions, TheViewOptionsMoveTheImage)
{
  Render("perspective", "--projection perspective");
  EXPECT_GT(DeltaE("perspective"), 1.0);
  Render("narrow", "--projection perspective --view-angle 20");
  Render("wide", "--projection perspective --view-angle 40");
  EXPECT_GT(std::abs(DeltaE("narrow") - DeltaE("wide")), 0.1);
  Render("rolled", "--roll 90");
  EXPECT_GT(DeltaE("rolled"), 1.0);
  Render("full-turn", "--roll 360");
  EXPECT_LT(DeltaE("full-turn"), 1e-3); // the same view
}

TEST_F(CommandLineOptions, TheRenderOptionsDoWhatTheySayAndNoMore)
{
  // Empty-space skipping jumps only over space without opacity: the same image.
  const Result skipped = Render("no-skipping", "--empty-space-skipping off");
  EXPECT_EQ(DeltaE("no-skipping"), 0.0);
  // Early termination at full opacity changes the last bits of what is nearly opaque.
  Render("no-termination", "--early-termination 1");
  EXPECT_GT(DeltaE("no-termination"), 0.0);
  EXPECT_LT(DeltaE("no-termination"), 1.0);
  // Adaptive sampling follows each block's level: from full resolution that is the fixed lattice.
  const Result adaptive = Render("adaptive", "--sampling adaptive");
  EXPECT_TRUE(Contains(adaptive.out, "sampling adaptive")) << adaptive.out;
  EXPECT_EQ(DeltaE("adaptive"), 0.0);
  const Result fixed = Render("fixed", "--sampling fixed");
  EXPECT_TRUE(Contains(fixed.out, "sampling fixed")) << fixed.out;
  // Packets of 8 and 16 rays (16 falls back to 8 without AVX-512) give the same image.
  Render("eight-lanes", "--packet-lanes 8");
  Render("sixteen-lanes", "--packet-lanes 16");
  EXPECT_LT(DeltaE("eight-lanes", "sixteen-lanes"), 1e-4);
  const Result four = Tfad("render " + Path("v.tfad") + " --tf " + kTf + " --packet-lanes 4 -o " + Path("four.exr"));
  EXPECT_EQ(four.exitCode, 2);
  EXPECT_TRUE(Contains(four.err, "--packet-lanes: 4 not in {8,16}")) << four.err;
  EXPECT_FALSE(fs::exists(Path("four.exr")));
  // The background is the PNG's, not the linear image's.
  Render("red", "--background 1 0 0");
  EXPECT_EQ(DeltaE("red"), 0.0);
  EXPECT_NE(Bytes(Path("red.png")), Bytes(Path("base.png")));
}

TEST_F(CommandLineOptions, TheOcclusionConstantsChangeTheSelection)
{
  // What was selected: the blocks per level and state, and the bytes.
  const auto chosen = [](const nlohmann::json & selection) { return selection["blocks"].dump() + selection["bytes"].dump(); };
  // c_alpha and c_n are Fast's (eq. 7), the light exponent HQ's.
  const nlohmann::json fast = Select("--scheme fast --ratio 15 --occlusion on");
  EXPECT_NE(chosen(Select("--scheme fast --ratio 15 --occlusion on --c-n 0.01")), chosen(fast));
  EXPECT_NE(chosen(Select("--scheme fast --ratio 15 --occlusion on --c-alpha 0.05")), chosen(fast));
  EXPECT_EQ(chosen(Select("--scheme fast --ratio 15 --occlusion on --light-exponent 4")), chosen(fast));
  const nlohmann::json hq = Select("--scheme hq --ratio 15 --occlusion on");
  EXPECT_NE(chosen(Select("--scheme hq --ratio 15 --occlusion on --light-exponent 4")), chosen(hq));
}

TEST_F(CommandLineOptions, SeriesAndLayerShiftsAreTaken)
{
  const Result info = Tfad("info " + Path("dicom") + " --json");
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const std::string uid = nlohmann::json::parse(info.out)["series"][0]["seriesInstanceUID"].get<std::string>();
  EXPECT_EQ(Tfad("compress " + Path("dicom") + " --series " + uid + " -o " + Path("picked.tfad")).exitCode, 0);
  const Result none = Tfad("compress " + Path("dicom") + " --series 1.2.3 -o " + Path("none.tfad"));
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_TRUE(Contains(none.err, ": no series with UID 1.2.3")) << none.err;
  EXPECT_FALSE(fs::exists(Path("none.tfad")));
  ASSERT_EQ(Tfad("compress " + Path("dicom") + " --layer-shifts 4,1,0,5,2,0 -o " + Path("shifted.tfad")).exitCode, 0);
  const Result shifted = Tfad("info " + Path("shifted.tfad"));
  EXPECT_TRUE(Contains(shifted.out, "L8 drops 4, 1, 0 bits; L16 drops 5, 2, 0 bits")) << shifted.out;
}

TEST_F(CommandLineOptions, ProjectionsFromTheBlocksAreTheFullResolutionProjections)
{
  // MIP and MinIP from the multiresolution volume (interblock, the default for a .tfad) against
  // the expanded full-resolution volume, and at HQ 15:1 against the expanded blocks of the same
  // selection: the same function to float rounding (docs/Multiresolution.md). HQ's selection for
  // a projection takes no occlusion; its MIP stays near the full one, and its MinIP is the full
  // one: every ray's minimum is the air before the body, which a block of one value keeps exactly.
  const Result composite = RenderWith("composite", "--scheme full --compositing composite");
  EXPECT_EQ(DeltaE("composite"), 0.0); // the TF's own compositing
  for (const std::string compositing : { "mip", "minip" })
  {
    const std::string c = " --compositing " + compositing;
    RenderWith(compositing + "-expanded", "--scheme full --interpolation expand" + c);
    RenderWith(compositing, "--scheme full" + c);
    RenderWith(compositing + "-hq-expanded", "--scheme hq --ratio 15 --interpolation expand" + c);
    const Result hq = RenderWith(compositing + "-hq", "--scheme hq --ratio 15" + c);
    EXPECT_TRUE(Contains(hq.out, "occlusion off")) << hq.out;
    EXPECT_GT(DeltaE(compositing), 5.0) << compositing << " is not the composite image";
    EXPECT_LT(DeltaE(compositing + "-expanded", compositing), 0.05) << compositing;
    EXPECT_LT(DeltaE(compositing + "-hq-expanded", compositing + "-hq"), 0.05) << compositing;
    const double reduced = DeltaE(compositing, compositing + "-hq");
    if (compositing == "mip")
    {
      EXPECT_GT(reduced, 0.1);
      EXPECT_LT(reduced, 3.0);
    }
    else
    {
      EXPECT_EQ(reduced, 0.0);
    }
  }
  EXPECT_GT(DeltaE("mip", "minip"), 5.0);
}
