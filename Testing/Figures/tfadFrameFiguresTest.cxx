// Where a frame's samples lie, as docs/Results.md quotes it ("A Fast frame holds the full
// frame's samples"): the samples of `tfad render X.tfad` at 512², step 0.5 mm, full and Fast at
// 15:1 and 30:1, fixed and adaptive, and the share in L16 blocks. Timing-free; the counts are
// the eight-ray packets' (the one-ray march counts a few per cent differently), so AVX2 is a
// prerequisite.
#include "tfadCommandLineTestSupport.h"
#include "tfadDocumentedFigures.h"
#include "tfadPrerequisite.h"
#include "tfadRayCaster.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

namespace fs = std::filesystem;
using tfad::test::ExpectStated;
using tfad::test::Fixed;
using tfad::test::Result;
using tfad::test::Tfad;

namespace
{
/** The samples `tfad render` reports, and with adaptive sampling the share in L16 blocks (%). */
std::pair<double, double>
Samples(const std::string & out)
{
  std::smatch match;
  EXPECT_TRUE(std::regex_search(out, match, std::regex(R"(samples +([0-9]+)(?: \(L16 ([0-9.]+)%)?)"))) << out;
  return match.empty() ? std::pair{ 0.0, 0.0 } : std::pair{ std::stod(match[1]), match[2].matched ? std::stod(match[2]) : 0.0 };
}
} // namespace

using tfad::test::DataSet;

class FrameFigures : public ::testing::TestWithParam<DataSet>
{};

TEST_P(FrameFigures, AFastFrameHoldsTheFullFramesSamples)
{
#ifdef TFAD_SANITIZED
  GTEST_SKIP() << "seconds of rendering at 512²: the Release run has it";
#endif
  if (tfad::RayCaster::PacketLanes() == 0)
  {
    TFAD_PREREQUISITE_MISSING("this CPU has no AVX2: the figures are the packets' counts");
  }
  const DataSet  d = GetParam();
  const fs::path folder = tfad::test::FreshTestFolder();
  const auto     sidecar = tfad::test::CompressedDataSet(d, folder);
  if (!sidecar)
  {
    TFAD_PREREQUISITE_MISSING(std::string("the shared real CT (") + TFAD_SHARED_DATA_DIR + "/dcm_qa_ct/" + d.series + ") is absent");
  }
  std::string row = "| " + std::string(d.name) + " |";
  // In packets of eight rays, which every CPU with AVX2 runs: a packet skips empty space when all
  // its lanes lie in it, so the fixed lattice's count depends on the packet's shape.
  for (const std::string selection : { "--scheme full", "--scheme fast --ratio 15", "--scheme fast --ratio 30" })
  {
    std::pair<double, double> counted[2];
    for (int adaptive = 0; adaptive < 2; ++adaptive)
    {
      const Result render = Tfad("render " + sidecar->string() + " --tf " + TFAD_SOURCE_DIR + "/ExampleData/TransferFunctions/" + d.tf +
                                 " " + selection + " --sampling " + (adaptive ? "adaptive" : "fixed") +
                                 " --width 512 --height 512 --step 0.5 --packet-lanes 8 -o " + (folder / "frame.exr").string() + " --force");
      ASSERT_EQ(render.exitCode, 0) << render.err;
      counted[adaptive] = Samples(render.out);
    }
    // With adaptive sampling the share in L16 blocks: the rays end in them.
    EXPECT_GE(counted[1].second, 98.5) << selection;
    row += " " + Fixed(counted[0].first / 1e6, 2) + " M / " + Fixed(counted[1].first / 1e6, 2) + " M (" +
           Fixed(counted[1].second, 1) + "%) |";
  }
  // | data set | full: fixed / adaptive (in L16) | Fast 15:1 | Fast 30:1 |
  ExpectStated("docs/Results.md", row);
}

INSTANTIATE_TEST_SUITE_P(DataSets, FrameFigures,
                         ::testing::Values(DataSet{ "philips-s2010", "philips-s2010", "", "ct-soft-tissue-bone.json" },
                                           DataSet{ "philips-tilt-s3010", "philips-tilt-s3010", "", "ct-soft-tissue-bone.json" },
                                           DataSet{ "abdomen phantom 512×512×384", "", "abdomen", "abdomen.json" }),
                         [](const auto & instance) { return tfad::test::DataSetTestName(instance.param); });
