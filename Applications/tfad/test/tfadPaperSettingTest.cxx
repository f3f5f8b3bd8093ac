// The paper's setting as `tfad experiment --paper --quick` runs it (2 to 5 minutes): every table,
// and every line of figures that do not depend on timing, as docs/Results.md quotes them.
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
  // Every timing-free line of the tables, as docs/Results.md quotes them ("The paper's setting,
  // quick"): the ratios at equal ΔE, virtually lossless, WQ, occlusion gains and LOD counts.
  const std::string results = Text(fs::path(TFAD_SOURCE_DIR) / "docs/Results.md");
  std::istringstream lines(tables);
  int                checked = 0;
  for (std::string line; std::getline(lines, line);)
  {
    const bool timed = line.rfind("Fast selection", 0) == 0 || line.rfind("quick (", 0) == 0;
    if (line.empty() || timed)
    {
      continue;
    }
    EXPECT_TRUE(Contains(results, line + "\n")) << "docs/Results.md does not quote the line\n" << line;
    ++checked;
  }
  EXPECT_EQ(checked, 38);
}
