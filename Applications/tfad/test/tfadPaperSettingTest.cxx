// The paper's setting as `tfad experiment --paper --quick` runs it (2 to 3 minutes): every table,
// and the figures that do not depend on timing, exactly or to the digits they are printed with.
#include "tfadCommandLineTestSupport.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using tfad::test::Contains;
using tfad::test::Result;
using tfad::test::Tfad;

namespace
{
std::string
Text(const fs::path & path)
{
  std::ifstream      in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
} // namespace

TEST(PaperSetting, QuickRunsEveryTableWithItsFigures)
{
#ifdef TFAD_SANITIZED
  GTEST_SKIP() << "minutes of rendering: the Release run has it";
#endif
  const fs::path folder = tfad::test::FreshTestFolder() / "paper";
  const Result   run = Tfad("experiment --paper --quick -o " + folder.string());
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(Contains(run.out, "report: " + (folder / "index.html").string())) << run.out;
  const std::string tables = Text(folder / "paper-tables.txt");
  for (const char * table : { "Table 1 (heart): HQ against WQ", "Table 2 (chest): ratio at equal ΔE_RMS",
                              "Table 2 (abdomen): ratio at equal ΔE_RMS", "Table 3 (abdomen): HQ with and without occlusion",
                              "Table 4 (chest): LOD distribution", "Fast selection, chest at 15:1 from a fresh session" })
  {
    EXPECT_TRUE(Contains(tables, table)) << table;
  }
  for (const char * phantom : { "heart", "chest", "abdomen" })
  {
    EXPECT_TRUE(fs::exists(folder / phantom / "results.csv")) << phantom;
    EXPECT_TRUE(fs::exists(folder / phantom / "index.html")) << phantom;
    EXPECT_TRUE(Contains(Text(folder / "index.html"), std::string("href=\"") + phantom + "/index.html\"")) << phantom;
  }
  // Timing-free figures, as printed: the quick phantoms' lossless and virtually lossless
  // ratios, WQ's ratios and the chest's LOD counts (docs/Experiment.md, "--paper").
  EXPECT_TRUE(Contains(tables, "virtually lossless: ours 3.83:1 at ΔE 0.10 (2.06x lossless 1.86:1)")) << tables;
  EXPECT_TRUE(Contains(tables, "virtually lossless: ours 5.04:1 at ΔE 0.09 (2.57x lossless 1.96:1)")) << tables;
  EXPECT_TRUE(Contains(tables, "WQ1 1/1/2/4          2.93")) << tables;
  EXPECT_TRUE(Contains(tables, "WQ2 2/4/8/16         7.25")) << tables;
  EXPECT_TRUE(Contains(tables, "WQ3 4/8/16/32       13.12")) << tables;
  EXPECT_TRUE(Contains(tables, "10   hq   ours                         305     3     0     2   202     0")) << tables;
  EXPECT_TRUE(Contains(tables, "35   fast ours                          50   132    61    25   244     0")) << tables;
}
