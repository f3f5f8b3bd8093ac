#include "tfadExperiment.h"
#include "tfadExperimentReport.h"
#include "tfadPaperTables.h"
#include "tfadExperimentTestData.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>

#include <chrono>

#include <iterator>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

namespace
{
std::vector<std::vector<std::string>>
ReadCsv(const std::filesystem::path & path)
{
  std::vector<std::vector<std::string>> rows;
  std::ifstream                         in(path);
  for (std::string line; std::getline(in, line);)
  {
    std::vector<std::string> cells;
    std::stringstream        fields(line);
    for (std::string cell; std::getline(fields, cell, ',');)
    {
      cells.push_back(cell);
    }
    if (!line.empty() && line.back() == ',')
    {
      cells.emplace_back();
    }
    rows.push_back(cells);
  }
  return rows;
}

/** A number as the report prints it ("2.1:1", "71 MB", "7.1 ms", "1.07 s", "1.00&times;"), in
 *  the CSV's unit (ratio, bytes, ms), with half a unit of its last digit: what it can differ by. */
struct Printed
{
  double value = 0;
  double tolerance = 0;
};

Printed
ParsePrinted(const std::string & cell)
{
  std::size_t  used = 0;
  const double number = std::stod(cell, &used);
  const std::size_t point = cell.find('.');
  const int    decimals = point != std::string::npos && point < used ? int(used - point - 1) : 0;
  const std::string unit = cell.substr(used, cell.find(' ', used + 1) - used);
  static const std::map<std::string, double> scales{ { " B", 1 },    { " kB", 1e3 }, { " MB", 1e6 }, { " GB", 1e9 },
                                                      { " ms", 1 },   { " s", 1e3 },  { " µs", 1e-3 } };
  const auto   known = scales.find(unit);
  const double scale = known == scales.end() ? 1 : known->second; // a plain number (a ratio, ΔE) has none
  return { number * scale, 0.5 * std::pow(10.0, -decimals) * scale };
}

/** The cells of each row of the first <table> of `html` ("<small>" notes left out). */
std::vector<std::vector<std::string>>
FirstTableRows(const std::string & html)
{
  const std::size_t begin = html.find("<table>"), end = html.find("</table>", begin);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t row = html.find("<tr><td>", begin); row < end; row = html.find("<tr><td>", row + 1))
  {
    std::vector<std::string> cells;
    const std::size_t        rowEnd = html.find("</tr>", row);
    for (std::size_t cell = html.find("<td>", row); cell < rowEnd; cell = html.find("<td>", cell + 1))
    {
      std::string text = html.substr(cell + 4, html.find("</td>", cell) - cell - 4);
      text = text.substr(0, text.find(" <small>"));
      cells.push_back(text);
    }
    rows.push_back(cells);
  }
  return rows;
}

/** Every number of the report's headline table is the CSV's, as printed: each row is the one
 *  run whose ΔE_RMS and max ΔE print as its own. */
void
ExpectHeadlineIsTheCsv(const std::string & html, const std::vector<std::vector<std::string>> & csv)
{
  std::map<std::string, std::size_t> column;
  for (std::size_t n = 0; n < csv[0].size(); ++n)
  {
    column[csv[0][n]] = n;
  }
  const auto value = [&](const std::vector<std::string> & row, const char * name) { return std::stod(row.at(column.at(name))); };
  const double fullTime = value(csv[1], "total_ms"); // the first run is the full read
  const auto   table = FirstTableRows(html);
  ASSERT_GE(table.size(), 5u);
  for (const auto & cells : table)
  {
    ASSERT_EQ(cells.size(), 10u) << cells[0];
    std::vector<const std::vector<std::string> *> matches;
    for (std::size_t r = 1; r < csv.size(); ++r)
    {
      const Printed deltaE = ParsePrinted(cells[3]), maxDeltaE = ParsePrinted(cells[4]);
      if (std::abs(value(csv[r], "dE_rms") - deltaE.value) <= deltaE.tolerance &&
          std::abs(value(csv[r], "max_dE") - maxDeltaE.value) <= maxDeltaE.tolerance &&
          std::abs(value(csv[r], "achieved_ratio") - ParsePrinted(cells[1]).value) <= ParsePrinted(cells[1]).tolerance)
      {
        matches.push_back(&csv[r]);
      }
    }
    ASSERT_GE(matches.size(), 1u) << cells[0] << ": no run of the CSV prints as this row";
    const auto & run = *matches.front();
    const std::pair<std::size_t, double> expected[] = { { 2, value(run, "bytes_read") }, { 5, value(run, "select_ms") },
                                                        { 6, value(run, "decode_ms") },  { 7, value(run, "render_ms") },
                                                        { 8, value(run, "total_ms") },   { 9, value(run, "total_ms") / fullTime } };
    for (const auto & [cell, number] : expected)
    {
      const Printed printed = ParsePrinted(cells[cell]);
      EXPECT_NEAR(printed.value, number, printed.tolerance) << cells[0] << ", column " << cell << ": " << cells[cell];
    }
  }
}
} // namespace

TEST(Experiment, EveryRunMeasuredAndReported)
{
  const auto                     folder = tfad::test::FreshTestFolder();
  const std::string              sidecar = tfad::test::SmallAbdomen(folder);
  const tfad::ExperimentSettings settings = tfad::test::QuickSettings();
  const auto                     report = folder / "report";
  const tfad::ExperimentResult   result = tfad::RunExperiment(sidecar, settings, report.string());
  tfad::WriteResultsCsv(result, (report / "results.csv").string());
  tfad::WriteReportHtml(result, (report / "index.html").string());

  // The runs asked for, in order: full and VL with and without precision layers, each scheme at
  // each ratio (HQ, Fast, both without precision layers, Fast on the exact meta-data, RecE with
  // and without), Uni, WQ1-3, WQ1 + HQ, HQ and Fast again without occlusion (this TF is opaque),
  // the render sweep.
  ASSERT_TRUE(result.occlusionApplies);
  const std::vector<tfad::RunRecord> plan = tfad::PlanRuns(settings, true);
  ASSERT_EQ(result.runs.size(), plan.size());
  EXPECT_EQ(plan.size(), 3u + 2 + 2 + 2 + 2 + 2 + 2 + 2 + 1 + 3 + 2 + 2 + 2 + 4);
  const auto rows = ReadCsv(report / "results.csv");
  ASSERT_EQ(rows.size(), plan.size() + 1);
  for (std::size_t k = 0; k < plan.size(); ++k)
  {
    ASSERT_EQ(rows[k + 1].size(), rows[0].size()) << k;
    EXPECT_EQ(rows[k + 1][1], plan[k].label);
    EXPECT_EQ(result.runs[k].label, plan[k].label);
  }

  const auto & full = result.runs[0];
  EXPECT_EQ(full.label, "full");
  EXPECT_EQ(full.deltaERms, 0.0);
  EXPECT_EQ(full.deltaE6, 0.0);
  EXPECT_TRUE(std::isinf(full.volumePsnr));
  EXPECT_NEAR(full.achievedRatio, result.losslessRatio, 1e-9);
  const auto & vl = result.runs[1];
  EXPECT_EQ(vl.label, "virtually-lossless");
  EXPECT_LT(vl.deltaERms, 0.2);
  EXPECT_GT(vl.achievedRatio, 2 * result.losslessRatio);

  std::size_t targetsMet = 0;
  for (const tfad::RunRecord & run : result.runs)
  {
    if (run.targetRatio > 0 && run.note.empty())
    {
      EXPECT_NEAR(run.achievedRatio / run.targetRatio, 1.0, 0.05) << run.label;
      ++targetsMet;
    }
    if (run.scheme == "uni")
    {
      EXPECT_EQ(run.distribution[1], result.runs[0].distribution[0]); // every block at L8
    }
    EXPECT_GT(run.render.median, 0) << run.label;
    if (run.scheme != "render")
    {
      // The first image from the blocks: select, decode into the multiresolution volume, render.
      EXPECT_GT(run.residentDecode.median, 0) << run.label;
      EXPECT_NEAR(run.fromBlocks.median, run.select.median + run.residentDecode.median + run.interblockFixed.render.median,
                  0.5 * run.fromBlocks.median)
        << run.label;
      // The multiresolution volume holds exactly the selected samples (with the L16 blocks' aprons) and the index.
      std::size_t samples = 0, blocks = 0;
      for (std::size_t n = 0; n < 5; ++n)
      {
        samples += run.distribution[n] * tfad::MultiresolutionVolume::HeldSamples(tfad::kLevelsFinestFirst[n]);
      }
      for (std::size_t count : run.distribution)
      {
        blocks += count;
      }
      EXPECT_EQ(run.residentBytes, 2 * samples + blocks * (sizeof(tfad::MultiresolutionVolume::Entry) +
                                                           9 * sizeof(tfad::MultiresolutionVolume::ValueRange) + 1))
        << run.label;
      EXPECT_GT(run.interblockAdaptive.render.median, 0) << run.label;
      EXPECT_GT(run.interblockFixed.render.median, 0) << run.label;
      // The samples, and with adaptive sampling those in L16 blocks (all of them when every block is at L16).
      EXPECT_GT(run.interblockFixed.samples, 0u) << run.label;
      EXPECT_EQ(run.interblockFixed.samplesInL16, 0u) << run.label;
      EXPECT_LE(run.interblockAdaptive.samplesInL16, run.interblockAdaptive.samples) << run.label;
      if (run.distribution[0] == std::accumulate(run.distribution.begin(), run.distribution.end(), std::size_t(0)))
      {
        EXPECT_EQ(run.interblockAdaptive.samplesInL16, run.interblockAdaptive.samples) << run.label;
      }
      EXPECT_TRUE(std::isfinite(run.interblockAdaptive.deltaERms) && std::isfinite(run.interblockFixed.deltaERms));
    }
  }
  EXPECT_GE(targetsMet, 8u);
  // All blocks at L16: the interblock render is the expanded one (trilinear everywhere).
  EXPECT_LT(full.interblockAdaptive.maxDeltaE, 0.05);
  EXPECT_LT(full.interblockFixed.maxDeltaE, 0.05);
  // Levels alone hold a quarter of the samples at 10:1; precision states spend the same bytes
  // on more samples at coarser precision (measured 39 %).
  EXPECT_LT(result.Find("fast-levels-10")->residentBytes, full.residentBytes / 4);
  EXPECT_LT(result.Find("fast-10")->residentBytes, full.residentBytes / 2);
  // The levels-only schemes read no block at reduced precision; their precision twins do.
  for (const std::string scheme : { "hq", "fast", "rece" })
  {
    EXPECT_EQ(result.Find(scheme + "-levels-10")->reducedPrecision, 0u) << scheme;
    EXPECT_GT(result.Find(scheme + "-10")->reducedPrecision, 0u) << scheme;
  }

  // The HTML: every file it references exists beside it, and nothing is fetched from anywhere.
  std::ifstream      in(report / "index.html");
  std::stringstream  text;
  text << in.rdbuf();
  const std::string  html = text.str();
  EXPECT_EQ(html.find("://"), std::string::npos);
  std::size_t references = 0;
  for (const std::string attribute : { " src=\"", " href=\"" })
  {
    for (std::size_t at = html.find(attribute); at != std::string::npos; at = html.find(attribute, at + 1))
    {
      const std::size_t begin = at + attribute.size(), end = html.find('"', begin);
      const std::string file = html.substr(begin, end - begin);
      EXPECT_TRUE(std::filesystem::exists(report / file)) << file;
      ++references;
    }
  }
  EXPECT_GT(references, 2 * plan.size());
  EXPECT_NE(html.find("<svg"), std::string::npos);
  // ΔE written as ΔE; the crop outlined on the full render; the ΔE maps' colour bar; the sweep's
  // rows without LOD counts (it selects nothing); the load average.
  EXPECT_EQ(html.find("dE_RMS"), std::string::npos);
  EXPECT_NE(html.find("What accuracy costs in time"), std::string::npos);
  EXPECT_NE(html.find("<div class=\"crop\" style=\"left:" + std::to_string(result.crop.x) + "px;top:" +
                      std::to_string(result.crop.y) + "px;width:" + std::to_string(result.crop.side) + "px"),
            std::string::npos);
  EXPECT_NE(html.find("<svg class=\"colourbar\""), std::string::npos);
  const std::size_t sweepRow = html.find("<tr><td>step-1-pi-on</td>");
  ASSERT_NE(sweepRow, std::string::npos);
  EXPECT_NE(html.substr(sweepRow, html.find("</tr>", sweepRow) - sweepRow).find("<td></td><td></td><td></td><td></td><td></td><td></td>"),
            std::string::npos);
  EXPECT_NE(html.find("Load average (1, 5, 15 minutes)"), std::string::npos);
  EXPECT_NE(html.find("Only 1 timing round: the spread"), std::string::npos); // QuickSettings: one round
  ExpectHeadlineIsTheCsv(html, rows);
  // Every render as EXR and PNG; no WQ file is left behind.
  for (const tfad::RunRecord & run : result.runs)
  {
    EXPECT_TRUE(std::filesystem::exists(report / (run.label + ".exr"))) << run.label;
  }
  for (const auto & entry : std::filesystem::directory_iterator(report))
  {
    EXPECT_NE(entry.path().extension(), ".tfad") << entry.path();
  }
}

TEST(Experiment, TimingsComeFromInterleavedRounds)
{
  const auto               folder = tfad::test::FreshTestFolder();
  const std::string        sidecar = tfad::test::SmallAbdomen(folder);
  tfad::ExperimentSettings settings = tfad::test::QuickSettings();
  settings.schemes = { "fast" };
  settings.ratios = { 8 };
  settings.renderSweep = false;
  settings.render.width = settings.render.height = 48;
  settings.repeats = 3;
  const auto                   start = std::chrono::steady_clock::now();
  const tfad::ExperimentResult result = tfad::RunExperiment(sidecar, settings, (folder / "report").string());
  const double wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // At least the rounds asked for; more (up to twice) only while a spread exceeds 20%.
  EXPECT_GE(result.rounds, 3u);
  EXPECT_LE(result.rounds, 6u);
  for (const tfad::RunRecord & run : result.runs)
  {
    for (const tfad::Timing * t : { &run.select, &run.decode, &run.render, &run.total, &run.interblockAdaptive.render,
                                    &run.interblockFixed.render })
    {
      EXPECT_EQ(t->rounds, result.rounds) << run.label; // every run in every round
      EXPECT_LE(t->min, t->median) << run.label;
      EXPECT_LE(t->median, t->max) << run.label;
      EXPECT_GT(t->min, 0) << run.label;
    }
    // Round by round the total is the sum of its stages.
    EXPECT_GE(run.total.max, run.select.min + run.decode.min + run.render.min) << run.label;
    EXPECT_LE(run.total.min, run.select.max + run.decode.max + run.render.max) << run.label;
  }
  // Against a clock of the test's own: every round of every run fits in the time that passed.
  double timedMs = 0;
  for (const tfad::RunRecord & run : result.runs)
  {
    timedMs += double(run.total.rounds) * run.total.min;
  }
  EXPECT_GT(timedMs, 0);
  EXPECT_LE(timedMs, wallMs);
  // The warning's spread is that of the plotted times: each run's total and interblock render.
  double largest = 0;
  for (const tfad::RunRecord & run : result.runs)
  {
    largest = std::max({ largest, (run.total.max - run.total.min) / run.total.median,
                         (run.interblockAdaptive.render.max - run.interblockAdaptive.render.min) /
                           run.interblockAdaptive.render.median });
  }
  EXPECT_DOUBLE_EQ(result.LargestSpread(), largest);
}

TEST(Experiment, TimingOfRoundsIsMedianMinAndMax)
{
  const tfad::Timing odd = tfad::Timing::Of({ 12, 10, 30, 11, 9 });
  EXPECT_EQ(odd.median, 11);
  EXPECT_EQ(odd.min, 9);
  EXPECT_EQ(odd.max, 30);
  EXPECT_EQ(odd.rounds, 5u);
  EXPECT_DOUBLE_EQ(odd.Spread(), 21.0 / 11.0);
  const tfad::Timing even = tfad::Timing::Of({ 4, 2, 3, 1 });
  EXPECT_EQ(even.median, 2.5);
  EXPECT_EQ(tfad::Timing::Of({}).rounds, 0u);
  EXPECT_EQ(tfad::Timing::Of({}).Spread(), 0);
}

TEST(Experiment, BadSettingsAreRefusedBeforeAnyWork)
{
  tfad::ExperimentSettings settings = tfad::test::QuickSettings();
  settings.schemes = { "hq", "best" };
  try
  {
    tfad::PlanRuns(settings, false);
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument & e)
  {
    EXPECT_STREQ(e.what(), "unknown scheme 'best' (hq, fast, hq-levels, fast-levels, fast-exact, rece, rece-levels, uni, wq, hq+wq)");
  }
  settings.schemes = { "hq" };
  settings.ratios = {};
  EXPECT_THROW(tfad::PlanRuns(settings, false), std::invalid_argument);
  settings.ratios = { 0.5 };
  EXPECT_THROW(tfad::PlanRuns(settings, false), std::invalid_argument);
  // Without occlusion there are no runs without it.
  settings.ratios = { 8 };
  settings.schemes = { "hq", "fast" };
  settings.renderSweep = false;
  const auto runs = tfad::PlanRuns(settings, false);
  ASSERT_EQ(runs.size(), 4u); // no levels-only scheme: no virtually lossless on levels alone
  EXPECT_EQ(runs[1].label, "virtually-lossless");
  EXPECT_EQ(runs[2].label, "hq-8");
  EXPECT_EQ(runs[3].label, "fast-8");
}

TEST(Experiment, TheOcclusionGainAndTheLevelsOnlySearchRunWhereAsked)
{
  tfad::ExperimentSettings settings = tfad::test::QuickSettings();
  settings.ratios = { 8, 15 };
  settings.schemes = { "hq", "fast-levels" };
  settings.renderSweep = false;
  const auto labels = [](const std::vector<tfad::RunRecord> & runs) {
    std::vector<std::string> l;
    for (const auto & r : runs)
    {
      l.push_back(r.label);
    }
    return l;
  };
  EXPECT_EQ(labels(tfad::PlanRuns(settings, true)),
            (std::vector<std::string>{ "full", "virtually-lossless", "virtually-lossless-levels", "hq-8", "hq-15",
                                       "fast-levels-8", "fast-levels-15", "hq-no-occlusion-8", "hq-no-occlusion-15" }));
  settings.occlusionGain = false;
  EXPECT_EQ(labels(tfad::PlanRuns(settings, true)),
            (std::vector<std::string>{ "full", "virtually-lossless", "virtually-lossless-levels", "hq-8", "hq-15",
                                       "fast-levels-8", "fast-levels-15" }));
}

namespace
{
/** A run made by hand: every figure the report shows of it chosen here. */
tfad::RunRecord
HandRun(std::string label, std::string scheme, double target, double ratio, double deltaE, double selectMs,
        double decodeMs, double renderMs, bool occlusion = false)
{
  tfad::RunRecord r;
  r.label = std::move(label);
  r.scheme = std::move(scheme);
  r.targetRatio = target;
  r.achievedRatio = ratio;
  r.deltaERms = deltaE;
  r.occlusion = occlusion;
  r.bytesRead = std::uint64_t(1.5e8 / ratio);
  const auto timing = [](double ms) { return tfad::Timing::Of({ 0.9 * ms, ms, 1.1 * ms }); };
  r.select = timing(selectMs);
  r.decode = timing(decodeMs);
  r.render = timing(renderMs);
  r.total = timing(selectMs + decodeMs + renderMs);
  return r;
}
} // namespace

TEST(Experiment, TheReportAnswersWhatAccuracyCostsInTimeInItsFirstWords)
{
  tfad::ExperimentResult result;
  result.name = "hand";
  result.size = { 512, 512, 384 };
  result.losslessRatio = 2.1;
  result.rounds = 3;
  result.threads = 2;
  result.panelRatio = 15;
  result.occlusionApplies = true;
  result.runs = { HandRun("full", "full", 0, 2.1, 0, 0.2, 800, 200),
                  HandRun("virtually-lossless", "virtually-lossless", 0, 13.9, 0.09, 6000, 200, 200, true),
                  HandRun("hq-15", "hq", 15, 15, 0.03, 2500, 150, 150, true),
                  HandRun("fast-15", "fast", 15, 15, 0.1, 8, 142, 150, true),
                  HandRun("fast-30", "fast", 30, 30, 0.5, 8, 100, 150, true),
                  HandRun("rece-15", "rece", 15, 15, 2, 2300, 150, 150) };
  result.runs[0].fromBlocks.median = 1200; // the first image from the blocks, as tfad render makes it
  result.runs[3].fromBlocks.median = 276;
  const std::filesystem::path folder = tfad::test::FreshTestFolder();
  tfad::WriteReportHtml(result, (folder / "index.html").string());
  std::ifstream     in(folder / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t answer = html.find("<p class=\"answer\">");
  ASSERT_NE(answer, std::string::npos);
  const std::string text = html.substr(answer, html.find("</p>", answer) - answer);
  // Full: 1000.2 ms; Fast 15:1: 300 ms, 0.30 of it; HQ: 2.50 s of selection, 2.80 s in all.
  for (const char * part : { "Reading everything (2.1:1, lossless) takes 1.00 s to the first image.",
                             "Fast at 15:1 shows it in 300 ms, 0.30&times; the full read, at &Delta;E<sub>RMS</sub> 0.10 "
                             "(from its blocks, as <code>tfad render</code> reads it: 276 ms against 1.20 s, 0.23&times;);",
                             "HQ at 15:1 needs 2.50 s of selection (2.80 s in all) for &Delta;E<sub>RMS</sub> 0.03.",
                             "Virtually lossless, 14:1 at &Delta;E<sub>RMS</sub> 0.09, takes 6.40 s" })
  {
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
  }
  // The headline is a table, before the first figure; no preformatted dump; bytes in units.
  EXPECT_EQ(html.find("<pre"), std::string::npos);
  EXPECT_LT(html.find("<table>"), html.find("<svg"));
  EXPECT_NE(html.find("<td>10 MB</td>"), std::string::npos); // Fast's 1.5e8 / 15 bytes
  EXPECT_NE(html.find("What accuracy costs in time"), std::string::npos);
  EXPECT_NE(html.find("Where the time goes"), std::string::npos);
  EXPECT_NE(html.find("3 timing rounds on 2 threads"), std::string::npos);
}

TEST(Experiment, SummaryTablesFromHandMadeRuns)
{
  tfad::ExperimentResult result;
  result.occlusionApplies = true;
  const auto run = [](std::string scheme, bool occlusion, double target, double ratio, double deltaE) {
    tfad::RunRecord r;
    r.label = scheme + "-" + std::to_string(int(target));
    r.scheme = scheme;
    r.occlusion = occlusion;
    r.targetRatio = target;
    r.achievedRatio = ratio;
    r.deltaERms = deltaE;
    return r;
  };
  result.runs = { run("hq", true, 10, 10, 0.5),    run("hq", true, 20, 20, 1.0),   run("hq", false, 10, 10, 1.0),
                  run("hq", false, 20, 20, 2.0),   run("rece", false, 4, 4, 0.5),  run("rece", false, 8, 8, 1.0),
                  run("uni", false, 0, 12.5, 0.75) };
  const auto rows = tfad::CompareAtEqualDeltaE(result, { 0.5, 1.0 });
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_DOUBLE_EQ(*rows[0].hq / *rows[0].rece, 2.5);
  EXPECT_DOUBLE_EQ(*rows[1].hq / *rows[1].rece, 2.5);
  EXPECT_TRUE(rows[2].atUniform);
  EXPECT_DOUBLE_EQ(*rows[2].hq / *rows[2].uni, 15.0 / 12.5);
  const auto gains = tfad::OcclusionGains(result);
  ASSERT_EQ(gains.size(), 2u);
  EXPECT_DOUBLE_EQ(gains[0].Gain(), 0.5);
  EXPECT_DOUBLE_EQ(gains[1].ratio, 20.0);
}

TEST(Experiment, PaperTablesPutOursBesideThePapers)
{
  const auto run = [](std::string label, std::string scheme, double target, double ratio, double deltaE) {
    tfad::RunRecord r = HandRun(std::move(label), std::move(scheme), target, ratio, deltaE, 0, 0, 0);
    r.volumePsnr = 30;
    return r;
  };
  tfad::ExperimentResult heart, chest, abdomen;
  heart.name = "heart";
  heart.runs = { run("hq-20", "hq", 20, 20, 0.5), run("hq-30", "hq", 30, 30, 1.5), run("wq1", "wq", 0, 4, 0.1),
                 run("wq2", "wq", 0, 25, 0.9) };
  heart.runs[2].quantization = "1/1/2/4";
  chest.name = "chest";
  chest.runs = { run("hq-10", "hq", 10, 10, 0.2) };
  chest.runs[0].distribution = { 11, 22, 33, 44, 55, 66 };
  abdomen.name = "abdomen";
  abdomen.occlusionApplies = true;
  abdomen.runs = { run("hq-17.5", "hq", 17.5, 17.5, 0.6), run("hq-no-occlusion-17.5", "hq", 17.5, 17.5, 1.2) };
  abdomen.runs[0].occlusion = true;
  std::ostringstream out;
  tfad::PrintPaperTables(heart, chest, abdomen, out);
  const std::string text = out.str();
  // WQ1 at 4:1 is below HQ's lowest ratio: HQ is at most its error at 20:1.
  EXPECT_NE(text.find("WQ1 1/1/2/4"), std::string::npos) << text;
  EXPECT_NE(text.find("<=0.50"), std::string::npos) << text;
  // WQ2 at 25:1 lies between HQ's runs: 0.5 + (1.5 - 0.5) / 2.
  EXPECT_NE(text.find("   1.00"), std::string::npos) << text;
  EXPECT_NE(text.find("5.73"), std::string::npos); // the paper's figures beside ours
  // Occlusion: 0.6 against 1.2 is 50% lower; the paper's 38% beside it.
  EXPECT_NE(text.find("50% |"), std::string::npos) << text;
  EXPECT_NE(text.find("38%"), std::string::npos) << text;
  EXPECT_NE(text.find("    11    22    33    44    55    66"), std::string::npos) << text;
}

TEST(Experiment, ThePaperSettingAddsTheRealCtSeriesWithEverySchemeWithAndWithoutPrecisionLayers)
{
  EXPECT_EQ(tfad::RealCtSeries(), (std::vector<std::string>{ "philips-s2010", "philips-tilt-s3010" }));
  const tfad::ExperimentSettings settings = tfad::RealCtSettings("philips-s2010", tfad::TransferFunction());
  EXPECT_EQ(settings.name, "philips-s2010");
  const auto runs = tfad::PlanRuns(settings, true);
  // full, VL twice; HQ, Fast, RecE and each levels-only at 8, 15, 30, 60; Uni; WQ1-3; HQ and
  // Fast without occlusion; the sweep.
  EXPECT_EQ(runs.size(), 3u + 6 * 4 + 1 + 3 + 2 * 4 + 8);
  const auto has = [&](const std::string & label) {
    return std::any_of(runs.begin(), runs.end(), [&](const tfad::RunRecord & run) { return run.label == label; });
  };
  EXPECT_TRUE(has("hq-levels-60"));
  EXPECT_TRUE(has("fast-levels-8"));
  EXPECT_TRUE(has("rece-levels-15"));
  EXPECT_TRUE(has("virtually-lossless-levels"));
  EXPECT_TRUE(tfad::UsesPrecisionLayers("hq"));
  EXPECT_FALSE(tfad::UsesPrecisionLayers("hq-levels"));
  EXPECT_EQ(tfad::BaseScheme("fast-levels"), "fast");
  EXPECT_FALSE(tfad::UsesPrecisionLayers("rece-levels"));
  EXPECT_EQ(tfad::BaseScheme("rece-levels"), "rece");
}
