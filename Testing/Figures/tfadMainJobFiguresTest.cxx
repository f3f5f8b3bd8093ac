// The main job's figures that do not depend on timing, as README.md and docs/Results.md quote
// them: `scripts/run-main-job.sh` itself, with one timing round (the rounds change only times).
#include "tfadCommandLineTestSupport.h"
#include "tfadDocumentedFigures.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using tfad::test::ExpectStated;
using tfad::test::ExperimentRun;
using tfad::test::Fixed;


TEST(MainJobFigures, AreTheOnesTheReadmeAndResultsQuote)
{
#ifdef TFAD_SANITIZED
  GTEST_SKIP() << "a minute of rendering: the Release run has it";
#endif
  const fs::path         out = tfad::test::FreshTestFolder() / "main-job";
  const tfad::test::Result job = tfad::test::Shell("cd " + std::string(TFAD_SOURCE_DIR) + " && TFAD_EXECUTABLE=" +
                                                   TFAD_EXECUTABLE + " bash scripts/run-main-job.sh --rounds 1 --out " +
                                                   out.string());
  ASSERT_EQ(job.exitCode, 0) << job.err;
  EXPECT_TRUE(tfad::test::Contains(job.out, "== report: " + (out / "report/index.html").string())) << job.out;
  const std::map<std::string, ExperimentRun> runs = tfad::test::ReadRuns(out / "report/results.csv");
  EXPECT_EQ(runs.size(), 15u);
  const ExperimentRun full = runs.at("full"), fast = runs.at("fast-15"), hq = runs.at("hq-15"),
            lossless = runs.at("virtually-lossless");
  EXPECT_NEAR(fast.ratio, 15, 1e-3);
  EXPECT_NEAR(hq.ratio, 15, 1e-3);
  ExpectStated("README.md", "reading everything (" + Fixed(full.ratio, 1) + ":1)");
  ExpectStated("README.md", "at ΔE_RMS " + Fixed(fast.deltaE, 2) + "; HQ at 15:1");
  ExpectStated("README.md", "for ΔE_RMS " + Fixed(hq.deltaE, 2) + ";");
  ExpectStated("README.md", "virtually lossless reaches " + Fixed(lossless.ratio, 0) + ":1 at ΔE_RMS " + Fixed(lossless.deltaE, 2));
  ExpectStated("docs/Results.md", "Reading everything (" + Fixed(full.ratio, 1) + ":1, lossless)");
  ExpectStated("docs/Results.md", "at ΔE_RMS " + Fixed(fast.deltaE, 2) + " (from its blocks");
  ExpectStated("docs/Results.md", "for ΔE_RMS " + Fixed(hq.deltaE, 2) + ". Virtually lossless, " +
                                    Fixed(lossless.ratio, 0) + ":1 at ΔE_RMS " + Fixed(lossless.deltaE, 2));
  ExpectStated("docs/Results.md", "(" + std::to_string(runs.size()) + " runs)");
}
