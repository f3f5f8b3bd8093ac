#include "tfadExperimentReport.h"

#include "tfadAtomicFile.h"
#include "tfadImageDifference.h"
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

/** One series per scheme variant; `point` makes a run's PlotPoint. */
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

PlotPoint
At(double x, double y)
{
  PlotPoint p;
  p.x = x;
  p.y = y;
  return p;
}

/** A point at a timing's median with its min-max bar along x. */
PlotPoint
AtTime(const Timing & time, double y, std::string label)
{
  PlotPoint p = At(time.median, y);
  p.xLow = time.min;
  p.xHigh = time.max;
  p.label = std::move(label);
  return p;
}

std::string
RatioLabel(const RunRecord & run)
{
  return Fixed(run.achievedRatio, run.achievedRatio < 10 ? 1 : 0) + ":1";
}

/** A median with its range, and a mark when the spread is large. */
std::string
TimingCell(const Timing & t)
{
  const bool large = t.Spread() > kLargeSpread;
  return std::string(large ? "<td class=\"spread\" title=\"spread " + Fixed(100 * t.Spread(), 0) + " %\">" : "<td>") +
         Fixed(t.median, 1) + " <small>(" + Fixed(t.min, 1) + "&ndash;" + Fixed(t.max, 1) + ")</small></td>";
}

/** The ΔE maps' colours (DeltaEMapRgb8) from 0 to 36, with ticks: the key under the maps. */
std::string
DeltaEColourBar()
{
  constexpr double   width = 360, height = 14, left = 10, most = 36;
  std::vector<float> values;
  for (double e = 0; e < most; e += 0.25)
  {
    values.push_back(static_cast<float>(e));
  }
  const std::vector<unsigned char> rgb = DeltaEMapRgb8(values);
  std::ostringstream               svg;
  svg.precision(5);
  svg << "<svg class=\"colourbar\" width=\"" << width + 2 * left << "\" height=\"" << height + 30
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  const double w = width / double(values.size());
  for (std::size_t n = 0; n < values.size(); ++n)
  {
    svg << "<rect x=\"" << left + w * double(n) << "\" y=\"0\" width=\"" << w + 0.5 << "\" height=\"" << height
        << "\" fill=\"rgb(" << int(rgb[3 * n]) << ',' << int(rgb[3 * n + 1]) << ',' << int(rgb[3 * n + 2]) << ")\"/>";
  }
  for (double e = 0; e <= most; e += 6)
  {
    const double x = left + e / most * width;
    svg << "<line x1=\"" << x << "\" y1=\"" << height << "\" x2=\"" << x << "\" y2=\"" << height + 4
        << "\" stroke=\"#000\"/><text x=\"" << x << "\" y=\"" << height + 16 << "\" text-anchor=\"middle\">" << e
        << (e == most ? "+" : "") << "</text>";
  }
  svg << "<text x=\"" << left + width / 2 << "\" y=\"" << height + 29 << "\" text-anchor=\"middle\">&#916;E of a pixel</text>\n</svg>\n";
  return svg.str();
}

void
ImagePanel(std::ostream & html, const RunRecord & run, bool withDeltaE)
{
  html << "<figure><img src=\"" << EscapeXml(run.label) << "-crop.png\" alt=\"" << EscapeXml(run.label) << "\">";
  if (withDeltaE)
  {
    html << "<img src=\"" << EscapeXml(run.label) << "-crop-dE.png\" alt=\"&Delta;E map of " << EscapeXml(run.label) << "\">";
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
          "<th>total ms</th><th>images</th></tr>\n";
  for (const RunRecord & r : result.runs)
  {
    html << "<tr><td>" << EscapeXml(r.label) << (r.occlusion ? " (occlusion)" : "") << "</td><td>"
         << (r.targetRatio > 0 ? Fixed(r.targetRatio, 1) : "") << "</td><td>" << Fixed(r.achievedRatio, 2)
         << "</td><td>" << r.bytesRead << "</td><td>" << Fixed(r.deltaERms, 3) << "</td><td>"
         << Fixed(100 * r.deltaE6, 2) << " %</td><td>" << Fixed(r.maxDeltaE, 1) << "</td><td>"
         << (std::isfinite(r.volumePsnr) ? Fixed(r.volumePsnr, 1) : "&infin;") << "</td>";
    const bool selection = r.scheme != "render"; // a sweep render reads the whole volume, selects nothing
    for (std::size_t count : r.distribution)
    {
      html << "<td>" << (selection ? std::to_string(count) : "") << "</td>";
    }
    html << (selection ? TimingCell(r.select) + TimingCell(r.decode) : "<td></td><td></td>") << TimingCell(r.render)
         << TimingCell(r.total) << "<td><a href=\"" << EscapeXml(r.label) << ".png\">png</a> <a href=\"" << EscapeXml(r.label)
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
         << " %</td>" << TimingCell(r.render);
    for (const auto & m : { r.interblockAdaptive, r.interblockFixed })
    {
      html << "<td>" << Fixed(m.deltaERms, 3) << "</td><td>" << Fixed(100 * m.deltaE6, 2) << " %</td>"
           << TimingCell(m.render);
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
       << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1450px}table{border-collapse:collapse;"
          "font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right;white-space:nowrap}td.spread{background:#fde0c5}"
          "figure{display:inline-block;margin:6px;text-align:center;vertical-align:top}figure img{display:block;"
          "margin:2px auto;image-rendering:pixelated}.framed{position:relative;display:inline-block}.crop{position:"
          "absolute;border:2px solid #E69F00;box-sizing:border-box}.warning{background:#fde0c5;border-left:6px solid "
          "#D55E00;padding:8px 12px}pre{background:#f4f4f4;padding:8px}svg{vertical-align:top}</style></head><body>\n<h1>"
       << EscapeXml(title) << "</h1>\n";
  std::ostringstream headline;
  PrintHeadline(result, headline);
  html << "<h2>Headline</h2>\n<pre>" << EscapeXml(headline.str()) << "</pre>\n"
       << "<p>Ratios are de facto against 12 bits per voxel, counting header, tables, index, meta-data and the block "
          "parts read. &Delta;E is CIELUV against the full-quality render. Timings: "
       << result.rounds << " rounds on " << result.threads
       << " threads, each round visiting every run once (so a load spike hits all runs alike); medians, with the "
          "fastest and slowest round as bars and in brackets; selection from a fresh session. Load average (1, 5, 15 "
          "minutes) "
       << Fixed(result.loadBefore[0], 2) << ", " << Fixed(result.loadBefore[1], 2) << ", " << Fixed(result.loadBefore[2], 2)
       << " before the runs and " << Fixed(result.loadAfter[0], 2) << ", " << Fixed(result.loadAfter[1], 2) << ", "
       << Fixed(result.loadAfter[2], 2) << " after.</p>\n";
  if (result.LargestSpread() > kLargeSpread)
  {
    html << "<p class=\"warning\"><strong>Timings spread up to " << Fixed(100 * result.LargestSpread(), 0)
         << " %</strong> (slowest minus fastest round, over the median; marked in the tables): the machine was busy "
            "while they ran. Compare times with care, or run again on a quiet machine.</p>\n";
  }
  if (result.rounds < 5)
  {
    html << "<p class=\"warning\">Only " << result.rounds
         << " timing round(s): the spread of the times is not known (use at least 5).</p>\n";
  }

  html << "<h2>What accuracy costs in time</h2>\n"
       << SvgLinePlot({ "ΔE_RMS against select + decode + render time", "milliseconds (median, min–max)", "ΔE_RMS (log)", false, true },
                      SchemeSeries(result, [](const RunRecord & r) { return AtTime(r.total, r.deltaERms, RatioLabel(r)); }))
       << SvgLinePlot({ "ΔE_RMS against bytes read", "bytes read (log)", "ΔE_RMS (log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return At(double(r.bytesRead), r.deltaERms); }))
       << "<h2>Rendered distortion against ratio</h2>\n"
       << SvgLinePlot({ "ΔE_RMS against ratio", "de facto ratio (log)", "ΔE_RMS (log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return At(r.achievedRatio, r.deltaERms); }))
       << SvgLinePlot({ "ΔE6 against ratio", "de facto ratio (log)", "ΔE6 (%, log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return At(r.achievedRatio, 100 * r.deltaE6); }));

  html << "<h2>Rendering from the reduced data</h2>\n<p>The same selections rendered from the multiresolution "
          "volume: each block held and sampled at its own level, interblock interpolation, each block's step "
          "following its sample spacing (adaptive) or the render step everywhere (fixed). The expanded render "
          "decodes every block back to 16<sup>3</sup> and holds the whole volume ("
       << Fixed(2e-6 * double(result.size[0] * result.size[1] * result.size[2]), 1) << " MB).</p>\n"
       << SvgLinePlot({ "ΔE_RMS (interblock, adaptive) against its render time", "milliseconds (median, min–max)", "ΔE_RMS (log)", false, true },
                      SchemeSeries(result, [](const RunRecord & r) {
                        return AtTime(r.interblockAdaptive.render, r.interblockAdaptive.deltaERms, RatioLabel(r));
                      }))
       << SvgLinePlot({ "resident volume memory against ratio", "de facto ratio (log)", "MB (log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return At(r.achievedRatio, 1e-6 * double(r.residentBytes)); }))
       << SvgLinePlot({ "ΔE_RMS (interblock, adaptive) against ratio", "de facto ratio (log)", "ΔE_RMS (log)", true, true },
                      SchemeSeries(result, [](const RunRecord & r) { return At(r.achievedRatio, r.interblockAdaptive.deltaERms); }));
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
      std::ostringstream step;
      step << r.step << " mm";
      sweep[r.preIntegration ? 0 : 1].points.push_back(AtTime(r.render, r.deltaERms, step.str()));
    }
  }
  if (!sweep[0].points.empty())
  {
    html << "<h2>Renderer: step length and pre-integration</h2>\n<p>Full-quality volume; &Delta;E against a converged "
            "render (<a href=\""
         << EscapeXml(result.sweepReferenceLabel) << ".png\">" << EscapeXml(result.sweepReferenceLabel)
         << "</a>); each point labelled with its step.</p>\n"
         << SvgLinePlot({ "ΔE_RMS against render time", "milliseconds (median, min–max)", "ΔE_RMS (log)", false, true }, sweep);
  }

  const ImageCrop & c = result.crop;
  html << "<h2>Images at " << Fixed(result.panelRatio, 1) << ":1</h2>\n<p>The full render with the crop outlined, and "
          "the same crop (zoomed 2x) for each scheme with its &Delta;E map:</p>\n"
       << DeltaEColourBar()
       << "<figure><div class=\"framed\"><img src=\"full.png\" alt=\"full render\"><div class=\"crop\" style=\"left:" << c.x
       << "px;top:" << c.y << "px;width:" << c.side << "px;height:" << c.side
       << "px\"></div></div><figcaption>full quality</figcaption></figure>\n";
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
