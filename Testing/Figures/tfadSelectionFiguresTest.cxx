// The selection's figures that do not depend on timing, as docs/Results.md quotes them
// ("Virtually lossless and occlusion"): on the two shared real CT series and two phantoms,
// virtually lossless against lossless, and HQ at 15:1 with and without occlusion, from
// `tfad experiment X.tfad --tf TF --schemes hq --ratios 15 --no-sweep --repeats 1` at 512².
#include "tfadCommandLineTestSupport.h"
#include "tfadDocumentedFigures.h"
#include "tfadPrerequisite.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using tfad::test::ExpectStated;
using tfad::test::Fixed;
using tfad::test::Result;
using tfad::test::Tfad;


using tfad::test::DataSet;

class SelectionFigures : public ::testing::TestWithParam<DataSet>
{};

TEST_P(SelectionFigures, VirtuallyLosslessAndOcclusion)
{
#ifdef TFAD_SANITIZED
  GTEST_SKIP() << "half a minute of rendering: the Release run has it";
#endif
  const DataSet  d = GetParam();
  const fs::path folder = tfad::test::FreshTestFolder();
  const auto     sidecar = tfad::test::CompressedDataSet(d, folder);
  if (!sidecar)
  {
    TFAD_PREREQUISITE_MISSING(std::string("the shared real CT (") + TFAD_SHARED_DATA_DIR + "/dcm_qa_ct/" + d.series + ") is absent");
  }
  const Result experiment = Tfad("experiment " + sidecar->string() + " --tf " + TFAD_SOURCE_DIR +
                                 "/ExampleData/TransferFunctions/" + d.tf +
                                 " --schemes hq --ratios 15 --no-sweep --repeats 1 --azimuth 30 --elevation 15 --zoom 1.3 -o " +
                                 (folder / "report").string());
  ASSERT_EQ(experiment.exitCode, 0) << experiment.err;
  const auto runs = tfad::test::ReadRuns(folder / "report/results.csv");
  const auto full = runs.at("full"), lossless = runs.at("virtually-lossless"), hq = runs.at("hq-15");
  // The search's own limits (docs/Lod.md, "Virtually lossless").
  EXPECT_LE(lossless.deltaE, 0.1);
  EXPECT_LE(lossless.maxDeltaE, 10.0);
  // Occlusion is on where the TF makes it count (auto: opacity 0.25 per mm), and HQ runs again
  // without it; elsewhere hq-15 is the run without.
  std::string occlusion = "— / " + Fixed(hq.deltaE, 3) + " | — |";
  if (const auto without = runs.find("hq-no-occlusion-15"); without != runs.end())
  {
    occlusion = Fixed(hq.deltaE, 3) + " / " + Fixed(without->second.deltaE, 3) + " | " +
                Fixed(100 * (1 - hq.deltaE / without->second.deltaE), 0) + "% |";
  }
  // | data set | lossless | virtually lossless | × lossless | ΔE_RMS | max ΔE | HQ 15:1 ΔE_RMS, occlusion on / off | lower by |
  ExpectStated("docs/Results.md", "| " + std::string(d.name) + " | " + Fixed(full.ratio, 2) + ":1 | " +
                                    Fixed(lossless.ratio, 2) + ":1 | " + Fixed(lossless.ratio / full.ratio, 2) + " | " +
                                    Fixed(lossless.deltaE, 3) + " | " + Fixed(lossless.maxDeltaE, 1) + " | " + occlusion);
}

INSTANTIATE_TEST_SUITE_P(
  DataSets, SelectionFigures,
  ::testing::Values(DataSet{ "philips-s2010", "philips-s2010", "", "ct-soft-tissue-bone.json" },
                    DataSet{ "philips-tilt-s3010", "philips-tilt-s3010", "", "ct-soft-tissue-bone.json" },
                    DataSet{ "chest phantom 256×256×192", "", "chest --size 256 256 192", "chest.json" },
                    DataSet{ "abdomen phantom 256×256×192", "", "abdomen --size 256 256 192", "abdomen.json" }),
  [](const auto & instance) { return tfad::test::DataSetTestName(instance.param); });
