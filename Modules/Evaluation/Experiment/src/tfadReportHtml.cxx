#include "tfadExperimentReport.h"

#include "tfadAtomicFile.h"
#include "tfadSvgPlot.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
std::string
Fixed(double value, int precision)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << value;
  return text.str();
}

/** The series a plot shows: one per scheme variant (HQ and HQ without occlusion are two). */
std::string
SeriesName(const RunRecord & run, bool occlusionApplies)
{
  std::string name = run.scheme;
  if (occlusionApplies && (run.scheme == "hq" || run.scheme == "fast") && !run.occlusion)
  {
    name += " no occlusion";
  }
  return name;
}

template <typename TPoint>
std::vector<PlotSeries>
SchemeSeries(const ExperimentResult & result, TPoint && point)
{
  std::vector<PlotSeries>            series;
  std::map<std::string, std::size_t> index;
  for (const RunRecord & run : result.runs)
  {
    if (run.scheme == "full" || run.scheme == "render")
    {
      continue;
    }
    const std::string name = SeriesName(run, result.occlusionApplies);
    if (!index.count(name))
    {
      index[name] = series.size();
      series.push_back({ name, {} });
    }
    series[index[name]].points.push_back(point(run));
  }
  return series;
}

void
ImagePanel(std::ostream & html, const RunRecord & run, bool withDeltaE)
{
  html << "<figure><img src=\"" << EscapeXml(run.label) << "-crop.png\" alt=\"" << EscapeXml(run.label) << "\">";
  if (withDeltaE)
  {
    html << "<img src=\"" << EscapeXml(run.label) << "-crop-dE.png\" alt=\"dE map of " << EscapeXml(run.label) << "\">";
  }
  html << "<figcaption>" << EscapeXml(run.label);
  if (withDeltaE)
  {
    html << " (" << Fixed(run.achievedRatio, 1) << ":1)<br>&Delta;E<sub>RMS</sub> " << Fixed(run.deltaERms, 2)
         << ", &Delta;E<sub>6</sub> " << Fixed(100 * run.deltaE6, 2) << " %";
  }
  html << "</figcaption></figure>\n";
}

void
RunTable(std::ostream & html, const ExperimentResult & result)
{
  html << "<table><tr><th>run</th><th>target</th><th>ratio</th><th>bytes read</th><th>&Delta;E<sub>RMS</sub></th>"
          "<th>&Delta;E<sub>6</sub></th><th>max &Delta;E</th><th>PSNR (dB)</th><th>L16</th><th>L8</th><th>L4</th>"
          "<th>L2</th><th>L1</th><th>discarded</th><th>select ms</th><th>decode ms</th><th>render ms</th>"
          "<th>images</th></tr>\n";
  for (const RunRecord & r : result.runs)
  {
    html << "<tr><td>" << EscapeXml(r.label) << (r.occlusion ? " (occlusion)" : "") << "</td><td>"
         << (r.targetRatio > 0 ? Fixed(r.targetRatio, 1) : "") << "</td><td>" << Fixed(r.achievedRatio, 2)
         << "</td><td>" << r.bytesRead << "</td><td>" << Fixed(r.deltaERms, 3) << "</td><td>"
         << Fixed(100 * r.deltaE6, 2) << " %</td><td>" << Fixed(r.maxDeltaE, 1) << "</td><td>"
         << (std::isfinite(r.volumePsnr) ? Fixed(r.volumePsnr, 1) : "&infin;") << "</td>";
    for (std::size_t count : r.distribution)
    {
      html << "<td>" << count << "</td>";
    }
    html << "<td>" << Fixed(r.selectMs, 1) << "</td><td>" << Fixed(r.decodeMs, 1) << "</td><td>" << Fixed(r.renderMs, 1)
         << "</td><td><a href=\"" << EscapeXml(r.label) << ".png\">png</a> <a href=\"" << EscapeXml(r.label)
         << ".exr\">exr</a></td></tr>\n";
  }
  html << "</table>\n";
}
/** Per selection run: dE and render time expanded, interblock adaptive and interblock fixed, and the memory. */
void
InterblockTable(std::ostream & html, const ExperimentResult & result)
{
  html << "<table><tr><th rowspan=\"2\">run</th><th rowspan=\"2\">ratio</th><th colspan=\"3\">expanded</th>"
          "<th colspan=\"3\">interblock, adaptive</th><th colspan=\"3\">interblock, fixed</th>"
          "<th rowspan=\"2\">resident MB</th></tr>\n<tr>";
  for (int k = 0; k < 3; ++k)
  {
    html << "<th>&Delta;E<sub>RMS</sub></th><th>&Delta;E<sub>6</sub></th><th>render ms</th>";
  }
  html << "</tr>\n";
  for (const RunRecord & r : result.runs)
  {
    if (r.scheme == "render")
    {
      continue;
    }
    html << "<tr><td>" << EscapeXml(r.label) << (r.occlusion ? " (occlusion)" : "") << "</td><td>"
         << Fixed(r.achievedRatio, 2) << "</td><td>" << Fixed(r.deltaERms, 3) << "</td><td>" << Fixed(100 * r.deltaE6, 2)
         << " %</td><td>" << Fixed(r.renderMs, 1) << "</td>";
    for (const auto & m : { r.interblockAdaptive, r.interblockFixed })
    {
      html << "<td>" << Fixed(m.deltaERms, 3) << "</td><td>" << Fixed(100 * m.deltaE6, 2) << " %</td><td>"
           << Fixed(m.renderMs, 1) << "</td>";
    }
    html << "<td>" << Fixed(1e-6 * double(r.residentBytes), 2) << "</td></tr>\n";
  }
  html << "</table>\n";
}
} // namespace

void
WriteReportHtml(const ExperimentResult & result, const std::string & path)
{
  std::ostringstream html;
  const std::string  title = "TFAD experiment: " + result.name;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << EscapeXml(title)
       << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1300px}table{border-collapse:collapse;"
          "font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}figure{display:inline-block;"
          "margin:6px;text-align:center}figure img{display:block;margin:2px auto;image-rendering:pixelated}"
          "pre{background:#f4f4f4;padding:8px}</style></head><body>\n<h1>"
       << EscapeXml(title) << "</h1>\n";
  std::ostringstream headline;
  PrintHeadline(result, headline);
  html << "<h2>Headline</h2>\n<pre>" << EscapeXml(headline.str()) << "</pre>\n"
       << "<p>Ratios are de facto against 12 bits per voxel, counting header, tables, index, meta-data and the block "
          "parts read. &Delta;E is CIELUV against the full-quality render; timings are medians of "
       << result.repeats << " runs on " << result.threads << " threads (selection from a fresh session).</p>\n";

  html << "<h2>Rendered distortion against ratio</h2>\n"
       << SvgLinePlot({ "dE_RMS against ratio", "de facto ratio (log)", "dE_RMS (log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return std::make_pair(r.achievedRatio, r.deltaERms); }))
       << SvgLinePlot({ "dE6 against ratio", "de facto ratio (log)", "dE6 (%, log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return std::make_pair(r.achievedRatio, 100 * r.deltaE6); }))
       << "<h2>Rendered distortion against time</h2>\n"
       << SvgLinePlot({ "dE_RMS against total time (select + decode + render)", "milliseconds", "dE_RMS (log)", false, true },
                      SchemeSeries(result, [](const RunRecord & r) {
                        return std::make_pair(r.selectMs + r.decodeMs + r.renderMs, r.deltaERms);
                      }));

  html << "<h2>Rendering from the reduced data</h2>\n<p>The same selections rendered from the multiresolution "
          "volume: each block held and sampled at its own level, interblock interpolation, each block's step "
          "following its sample spacing (adaptive) or the render step everywhere (fixed). The expanded render "
          "decodes every block back to 16<sup>3</sup> and holds the whole volume ("
       << Fixed(2e-6 * double(result.size[0] * result.size[1] * result.size[2]), 1) << " MB).</p>\n"
       << SvgLinePlot({ "render time (interblock, adaptive) against ratio", "de facto ratio (log)", "milliseconds", true, false },
                      SchemeSeries(result, [](const RunRecord & r) { return std::make_pair(r.achievedRatio, r.interblockAdaptive.renderMs); }))
       << SvgLinePlot({ "resident volume memory against ratio", "de facto ratio (log)", "MB (log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return std::make_pair(r.achievedRatio, 1e-6 * double(r.residentBytes)); }))
       << SvgLinePlot({ "dE_RMS (interblock, adaptive) against ratio", "de facto ratio (log)", "dE_RMS (log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return std::make_pair(r.achievedRatio, r.interblockAdaptive.deltaERms); }));
  InterblockTable(html, result);

  std::vector<PlotBar> bars;
  for (const RunRecord & r : result.runs)
  {
    if (r.scheme != "render" && r.scheme != "full")
    {
      bars.push_back({ r.label, std::vector<double>(r.distribution.begin(), r.distribution.end()) });
    }
  }
  html << "<h2>LOD distributions</h2>\n"
       << SvgStackedBars("Blocks per level (share of all blocks)", { "L16", "L8", "L4", "L2", "L1", "discarded" }, bars);

  std::vector<PlotSeries> sweep(2);
  sweep[0].name = "pre-integrated";
  sweep[1].name = "post-classified";
  for (const RunRecord & r : result.runs)
  {
    if (r.scheme == "render")
    {
      sweep[r.preIntegration ? 0 : 1].points.push_back({ r.renderMs, r.deltaERms });
    }
  }
  if (!sweep[0].points.empty())
  {
    html << "<h2>Renderer: step length and pre-integration</h2>\n<p>Full-quality volume; &Delta;E against a converged "
            "render (<a href=\""
         << EscapeXml(result.sweepReferenceLabel) << ".png\">" << EscapeXml(result.sweepReferenceLabel)
         << "</a>). Points from left to right: longer to shorter steps.</p>\n"
         << SvgLinePlot({ "dE_RMS against render time", "milliseconds", "dE_RMS (log)", false, true }, sweep);
  }

  html << "<h2>Images at " << Fixed(result.panelRatio, 1) << ":1</h2>\n<p>The full render, and the same crop (zoomed "
          "2x) for each scheme with its &Delta;E map (below 6: black to blue; above: green, yellow, red at 30).</p>\n"
       << "<figure><img src=\"full.png\" alt=\"full render\"><figcaption>full quality</figcaption></figure>\n";
  for (const RunRecord & r : result.runs)
  {
    if (r.label == "full")
    {
      ImagePanel(html, r, false);
    }
  }
  html << "<br>\n";
  for (const RunRecord & r : result.runs)
  {
    const bool panel = r.label == "virtually-lossless" || r.scheme == "uni" || r.scheme == "wq" ||
                       (r.targetRatio == result.panelRatio && r.scheme != "render");
    if (panel)
    {
      ImagePanel(html, r, true);
    }
  }
  html << "<h2>Every run</h2>\n";
  RunTable(html, result);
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
