#include "tfadExperimentReport.h"

#include "tfadAtomicFile.h"
#include "tfadReadableText.h"
#include "tfadReportParts.h"
#include "tfadSvgPlot.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace tfad
{
namespace
{
using namespace report;

/** A run of `scheme` at the panel ratio as it is plotted (with occlusion where it applies), or null. */
const RunRecord *
AtPanelRatio(const ExperimentResult & result, const std::string & scheme)
{
  for (const RunRecord & run : result.runs)
  {
    if (run.targetRatio == result.panelRatio && SeriesKey(run, result.occlusionApplies) == scheme)
    {
      return &run;
    }
  }
  return nullptr;
}

/** The report's first words: what accuracy costs in time on this volume, from this run. */
std::string
Answer(const ExperimentResult & result)
{
  const RunRecord * full = result.Find("full");
  const RunRecord * fast = AtPanelRatio(result, "fast");
  const RunRecord * hq = AtPanelRatio(result, "hq");
  const RunRecord * vl = result.Find("virtually-lossless");
  std::ostringstream text;
  if (full)
  {
    text << "Reading everything (" << RatioText(full->achievedRatio) << ", lossless) takes " << Duration(full->total.median)
         << " to the first image. ";
  }
  if (fast && full)
  {
    text << "Fast at " << RatioText(fast->achievedRatio) << " shows it in " << Duration(fast->total.median) << ", "
         << Fixed(fast->total.median / full->total.median, 2) << "&times; the full read, at &Delta;E<sub>RMS</sub> "
         << Fixed(fast->deltaERms, 2);
    if (fast->fromBlocks.median > 0 && full->fromBlocks.median > 0)
    {
      text << " (from its blocks, as <code>tfad render</code> reads it: " << Duration(fast->fromBlocks.median)
           << " against " << Duration(full->fromBlocks.median) << ", "
           << Fixed(fast->fromBlocks.median / full->fromBlocks.median, 2) << "&times;)";
    }
    text << "; ";
  }
  if (hq)
  {
    text << "HQ at " << RatioText(hq->achievedRatio) << " needs " << Duration(hq->select.median) << " of selection ("
         << Duration(hq->total.median) << " in all) for &Delta;E<sub>RMS</sub> " << Fixed(hq->deltaERms, 2) << ". ";
  }
  if (vl)
  {
    text << "Virtually lossless, " << RatioText(vl->achievedRatio) << " at &Delta;E<sub>RMS</sub> " << Fixed(vl->deltaERms, 2)
         << ", takes " << Duration(vl->total.median) << ", most of it the render-verified search.";
  }
  return text.str();
}

/** The headline schemes at the panel ratio (and the runs that take no ratio), one row each. */
void
HeadlineTable(std::ostream & html, const ExperimentResult & result)
{
  const RunRecord * full = result.Find("full");
  html << "<div class=\"wide\"><table><tr><th>scheme</th><th>ratio</th><th>bytes read</th><th>&Delta;E<sub>RMS</sub></th>"
          "<th>max &Delta;E</th><th>select</th><th>decode</th><th>render</th><th>time to image <small>(spread)</small></th><th>of the full read</th></tr>\n";
  for (const std::string & scheme : HeadlineSchemes())
  {
    const RunRecord * panel = AtPanelRatio(result, scheme);
    for (const RunRecord & r : result.runs)
    {
      if (r.scheme != scheme || (r.targetRatio > 0 && &r != panel))
      {
        continue;
      }
      html << "<tr><td>" << EscapeXml(DisplayName(scheme)) << (r.quantization.empty() ? "" : " " + r.quantization)
           << (r.occlusion ? " (occlusion)" : "") << "</td><td>" << RatioText(r.achievedRatio) << "</td><td>"
           << TickText(double(r.bytesRead), AxisUnit::Bytes) << "</td><td>" << Fixed(r.deltaERms, 3) << "</td><td>"
           << Fixed(r.maxDeltaE, 1) << "</td><td>" << Duration(r.select.median) << "</td><td>" << Duration(r.decode.median)
           << "</td><td>" << Duration(r.render.median) << "</td><td>" << Duration(r.total.median) << " <small>("
           << Fixed(100 * r.total.Spread(), 0) << " %)</small></td><td>"
           << (full && full->total.median > 0 ? Fixed(r.total.median / full->total.median, 2) + "&times;" : "") << "</td></tr>\n";
    }
  }
  html << "</table></div>\n";
}

std::string
OptionalCell(const std::optional<double> & value)
{
  return "<td>" + (value ? Fixed(*value, 1) + ":1" : std::string("&ndash;")) + "</td>";
}

/** The ratio each scheme reaches at equal ΔE_RMS, and what occlusion gains. */
void
EqualDeltaETables(std::ostream & html, const ExperimentResult & result)
{
  html << "<h2>Ratio at equal &Delta;E<sub>RMS</sub></h2>\n<p>Interpolated on each scheme's curve; &ndash; where its "
          "runs do not reach that level.</p>\n<div class=\"wide\"><table><tr><th>&Delta;E<sub>RMS</sub></th><th>HQ</th>"
          "<th>Fast</th><th>RecE</th><th>Uni</th><th>HQ, levels only</th><th>RecE, levels only</th></tr>\n";
  for (const EqualDeltaERow & row : CompareAtEqualDeltaE(result))
  {
    html << "<tr><td>" << Fixed(row.deltaE, 2) << (row.atUniform ? " (Uni's)" : "") << "</td>" << OptionalCell(row.hq)
         << OptionalCell(row.fast) << OptionalCell(row.rece) << OptionalCell(row.uni) << OptionalCell(row.hqLevels)
         << OptionalCell(row.receLevels) << "</tr>\n";
  }
  html << "</table></div>\n";
  const std::vector<OcclusionGain> gains = OcclusionGains(result);
  if (gains.empty())
  {
    return;
  }
  html << "<h2>What occlusion gains</h2>\n<div class=\"wide\"><table><tr><th>scheme</th><th>target</th>"
          "<th>&Delta;E<sub>RMS</sub> with</th><th>without</th><th>gain</th></tr>\n";
  for (const OcclusionGain & gain : gains)
  {
    html << "<tr><td>" << EscapeXml(DisplayName(gain.scheme)) << "</td><td>" << RatioText(gain.ratio) << "</td><td>"
         << Fixed(gain.withOcclusion, 3) << "</td><td>" << Fixed(gain.without, 3) << "</td><td>" << gain.GainText()
         << "</td></tr>\n";
  }
  html << "</table></div>\n";
}

/** How the times were taken, and warnings where they cannot be trusted. */
void
TimingNote(std::ostream & html, const ExperimentResult & result)
{
  const auto load = [](const std::array<double, 3> & l) {
    return Fixed(l[0], 2) + ", " + Fixed(l[1], 2) + ", " + Fixed(l[2], 2);
  };
  html << "<p class=\"note\">Ratios are against 12 bits per voxel, counting header, tables, index, meta-data and the "
          "block parts read. &Delta;E is CIELUV against the full-quality render. Time to image is select + decode + "
          "render, each run from a fresh selection session. "
       << CountText(result.rounds, "timing round") << " on " << CountText(result.threads, "thread") << ", each round visiting every run once (a load spike hits all runs alike): medians, with the fastest and "
          "slowest round as bars and in brackets; the largest spread (slowest minus fastest over the median) is "
       << Fixed(100 * result.LargestSpread(), 0) << " %. Load average (1, 5, 15 minutes) " << load(result.loadBefore)
       << " before the runs, " << load(result.loadAfter) << " after.</p>\n";
  if (result.LargestSpread() > kLargeSpread)
  {
    html << "<p class=\"warning\"><strong>Timings spread up to " << Fixed(100 * result.LargestSpread(), 0)
         << " %</strong> (marked in the tables): the machine was busy while they ran. Compare times with care, or run "
            "again on a quiet machine.</p>\n";
  }
  if (result.rounds < 3)
  {
    html << "<p class=\"warning\">Only " << CountText(result.rounds, "timing round") << ": the spread of the times is not known (use at least 3).</p>\n";
  }
}

PlotAxes
TimeAxes(std::string title)
{
  PlotAxes axes{ std::move(title), "time to image: select + decode + render (median, min–max)", "ΔE_RMS (log)", true, true };
  axes.xUnit = AxisUnit::Milliseconds;
  return axes;
}

PlotAxes
WideTimeAxes()
{
  PlotAxes axes = TimeAxes("What accuracy costs in time");
  axes.width = 940;
  axes.height = 480;
  return axes;
}

/** Time to image against ΔE for the headline schemes, then each variant beside its scheme in a small panel. */
void
TimeFigures(std::ostream & html, const ExperimentResult & result)
{
  html << "<figure class=\"plot\">"
       << SvgLinePlot(WideTimeAxes(), SeriesOf(result, HeadlineSchemes(), TimeToImage))
       << "<figcaption>Each point a run, labelled with its ratio; full's &Delta;E is 0.</figcaption></figure>\n";
  std::ostringstream panels;
  for (const auto & [variant, base] : Variants())
  {
    const std::vector<PlotSeries> series = SeriesOf(result, { base, variant }, TimeToImage);
    if (series.size() == 2)
    {
      PlotAxes axes = TimeAxes(DisplayName(variant) + " beside " + DisplayName(base));
      axes.width = 600;
      axes.height = 320;
      panels << "<figure class=\"plot\">" << SvgLinePlot(axes, series) << "</figure>\n";
    }
  }
  if (!panels.str().empty())
  {
    html << "<h2>The other runs</h2>\n<div class=\"panels\">" << panels.str() << "</div>\n";
  }
}

/** Select, decode and render time against ratio for HQ and Fast: where the time goes. */
void
StageFigure(std::ostream & html, const ExperimentResult & result)
{
  struct Stage
  {
    const char *  name;
    Timing RunRecord::*time;
    const char *  colour;
  };
  const Stage             stages[] = { { "select", &RunRecord::select, "#0072B2" },
                                       { "decode", &RunRecord::decode, "#D55E00" },
                                       { "render", &RunRecord::render, "#009E73" } };
  std::vector<PlotSeries> series;
  for (const auto & [scheme, marker, dash] : { std::tuple{ "hq", 0, "-" }, std::tuple{ "fast", 1, "6,3" } })
  {
    for (const Stage & stage : stages)
    {
      PlotSeries s{ DisplayName(scheme) + " " + stage.name, {}, { stage.colour, marker, dash, false } };
      for (const RunRecord & r : result.runs)
      {
        if (r.targetRatio > 0 && SeriesKey(r, result.occlusionApplies) == scheme)
        {
          PlotPoint p = At(r.achievedRatio, (r.*stage.time).median);
          p.yLow = (r.*stage.time).min;
          p.yHigh = (r.*stage.time).max;
          s.points.push_back(p);
        }
      }
      if (!s.points.empty())
      {
        series.push_back(std::move(s));
      }
    }
  }
  if (series.empty())
  {
    return;
  }
  PlotAxes axes{ "Where the time goes", "ratio (log)", "median time of the stage (log)", true, true };
  axes.yUnit = AxisUnit::Milliseconds;
  html << "<h2>Where the time goes</h2>\n<figure class=\"plot\">" << SvgLinePlot(axes, series) << "</figure>\n";
}

/** ΔE against bytes read and against ratio: what accuracy costs in data. */
void
QualityPerByteFigures(std::ostream & html, const ExperimentResult & result)
{
  PlotAxes bytes{ "ΔE_RMS against bytes read", "bytes read (log)", "ΔE_RMS (log)", true, true };
  bytes.xUnit = AxisUnit::Bytes;
  const auto ratioAxes = [](const char * title, const char * y) { return PlotAxes{ title, "ratio (log)", y, true, true }; };
  html << "<h2>What accuracy costs in data</h2>\n<div class=\"panels\"><figure class=\"plot\">"
       << SvgLinePlot(bytes, SeriesOf(result, SelectionSchemes(), [](const RunRecord & r) { return At(double(r.bytesRead), r.deltaERms); }))
       << "</figure><figure class=\"plot\">"
       << SvgLinePlot(ratioAxes("ΔE_RMS against ratio", "ΔE_RMS (log)"),
                      SeriesOf(result, SelectionSchemes(), [](const RunRecord & r) { return At(r.achievedRatio, r.deltaERms); }))
       << "</figure><figure class=\"plot\">"
       << SvgLinePlot(ratioAxes("ΔE6 against ratio", "ΔE6 (%, log)"),
                      SeriesOf(result, SelectionSchemes(), [](const RunRecord & r) { return At(r.achievedRatio, 100 * r.deltaE6); }))
       << "</figure></div>\n";
}
} // namespace

void
WriteReportHtml(const ExperimentResult & result, const std::string & path)
{
  std::ostringstream html;
  const std::string  title = "TFAD experiment: " + result.name;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
          "content=\"width=device-width\"><title>"
       << EscapeXml(title)
       << "</title>\n<style>body{font-family:sans-serif;margin:1.5em auto;padding:0 1em;max-width:1400px}"
          "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right;"
          "white-space:nowrap}td:first-child{text-align:left}td.spread{background:#fde0c5}.wide{overflow-x:auto;"
          "max-width:100%}.answer{font-size:17px;line-height:1.45;max-width:60em}.note{font-size:13px;max-width:80em}"
          "figure{display:inline-block;margin:6px;text-align:center;vertical-align:top;max-width:100%}"
          "figure img{display:block;margin:2px auto;image-rendering:pixelated}svg{max-width:100%;height:auto;"
          "vertical-align:top}.panels{display:flex;flex-wrap:wrap}.framed{position:relative;display:inline-block}"
          ".crop{position:absolute;border:2px solid #E69F00;box-sizing:border-box}.warning{background:#fde0c5;"
          "border-left:6px solid #D55E00;padding:8px 12px}</style></head><body>\n<h1>"
       << EscapeXml(title) << "</h1>\n<p>" << result.size[0] << "&times;" << result.size[1] << "&times;" << result.size[2]
       << " voxels, lossless " << RatioText(result.losslessRatio) << ".</p>\n<p class=\"answer\">" << Answer(result) << "</p>\n";
  HeadlineTable(html, result);
  TimeFigures(html, result);
  TimingNote(html, result);
  StageFigure(html, result);
  EqualDeltaETables(html, result);
  QualityPerByteFigures(html, result);
  report::WriteReportSections(html, result);
  html << "<p>The same figures: <a href=\"results.csv\">results.csv</a>.</p>\n</body></html>\n";

  AtomicFile    file(path);
  std::ofstream out(file.TemporaryPath());
  out << html.str();
  out.close();
  if (!out)
  {
    throw std::runtime_error(path + ": cannot write");
  }
  file.Commit();
}

} // namespace tfad
