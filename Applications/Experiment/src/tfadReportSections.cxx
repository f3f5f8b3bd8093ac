#include "tfadImageDifference.h"
#include "tfadReportParts.h"

#include <cmath>
#include <sstream>

namespace tfad::report
{
namespace
{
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
  html << "<div class=\"wide\"><table><tr><th>run</th><th>target</th><th>ratio</th><th>bytes read</th><th>&Delta;E<sub>RMS</sub></th>"
          "<th>&Delta;E<sub>6</sub></th><th>max &Delta;E</th><th>PSNR (dB)</th><th>L16</th><th>L8</th><th>L4</th>"
          "<th>L2</th><th>L1</th><th>discarded</th><th>select ms</th><th>decode ms</th><th>render ms</th>"
          "<th>total ms</th><th>images</th></tr>\n";
  for (const RunRecord & r : result.runs)
  {
    html << "<tr><td>" << EscapeXml(r.label) << (r.occlusion ? " (occlusion)" : "") << "</td><td>"
         << (r.targetRatio > 0 ? Fixed(r.targetRatio, 1) : "") << "</td><td>" << Fixed(r.achievedRatio, 2)
         << "</td><td>" << TickText(double(r.bytesRead), AxisUnit::Bytes) << "</td><td>" << Fixed(r.deltaERms, 3) << "</td><td>"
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
  html << "</table></div>\n";
}
/** Per selection run: dE and render time expanded, interblock adaptive and interblock fixed, and the memory. */
void
InterblockTable(std::ostream & html, const ExperimentResult & result)
{
  html << "<div class=\"wide\"><table><tr><th rowspan=\"2\">run</th><th rowspan=\"2\">ratio</th><th colspan=\"3\">expanded</th>"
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
  html << "</table></div>\n";
}

/** The same selections rendered from the multiresolution volume, against their render time and ratio. */
void
InterblockSection(std::ostream & html, const ExperimentResult & result)
{
  PlotAxes time{ "ΔE_RMS (interblock, adaptive) against its render time", "render time (median, min–max)", "ΔE_RMS (log)",
                 true, true };
  time.xUnit = AxisUnit::Milliseconds;
  PlotAxes memory{ "resident volume memory against ratio", "ratio (log)", "resident (log)", true, true };
  memory.yUnit = AxisUnit::Bytes;
  html << "<h2>Rendering from the reduced data</h2>\n<p>The same selections rendered from the multiresolution "
          "volume: each block held and sampled at its own level, interblock interpolation, each block's step "
          "following its sample spacing (adaptive) or the render step everywhere (fixed). The expanded render "
          "decodes every block back to 16<sup>3</sup> and holds the whole volume ("
       << TickText(2.0 * double(result.size[0] * result.size[1] * result.size[2]), AxisUnit::Bytes) << ").</p>\n"
       << "<div class=\"panels\"><figure class=\"plot\">"
       << SvgLinePlot(time, SeriesOf(result, SelectionSchemes(), [](const RunRecord & r) {
                        return AtTime(r.interblockAdaptive.render, r.interblockAdaptive.deltaERms, RatioText(r.achievedRatio));
                      }))
       << "</figure><figure class=\"plot\">"
       << SvgLinePlot(memory, SeriesOf(result, SelectionSchemes(), [](const RunRecord & r) { return At(r.achievedRatio, double(r.residentBytes)); }))
       << "</figure><figure class=\"plot\">"
       << SvgLinePlot({ "ΔE_RMS (interblock, adaptive) against ratio", "ratio (log)", "ΔE_RMS (log)", true, true },
                      SeriesOf(result, SelectionSchemes(), [](const RunRecord & r) { return At(r.achievedRatio, r.interblockAdaptive.deltaERms); }))
       << "</figure></div>\n";
  InterblockTable(html, result);
}

void
DistributionSection(std::ostream & html, const ExperimentResult & result)
{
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
}

void
SweepSection(std::ostream & html, const ExperimentResult & result)
{
  std::vector<PlotSeries> sweep{ { "pre-integrated", {}, {} }, { "post-classified", {}, {} } };
  for (const RunRecord & r : result.runs)
  {
    if (r.scheme == "render")
    {
      std::ostringstream step;
      step << r.step << " mm";
      sweep[r.preIntegration ? 0 : 1].points.push_back(AtTime(r.render, r.deltaERms, step.str()));
    }
  }
  if (sweep[0].points.empty())
  {
    return;
  }
  PlotAxes axes{ "ΔE_RMS against render time", "render time (median, min–max)", "ΔE_RMS (log)", true, true };
  axes.xUnit = AxisUnit::Milliseconds;
  html << "<h2>Renderer: step length and pre-integration</h2>\n<p>Full-quality volume; &Delta;E against a converged "
          "render (<a href=\""
       << EscapeXml(result.sweepReferenceLabel) << ".png\">" << EscapeXml(result.sweepReferenceLabel)
       << "</a>); each point labelled with its step.</p>\n<figure class=\"plot\">" << SvgLinePlot(axes, sweep) << "</figure>\n";
}

void
ImageSection(std::ostream & html, const ExperimentResult & result)
{
  const ImageCrop & c = result.crop;
  html << "<h2>Images at " << RatioText(result.panelRatio) << "</h2>\n<p>The full render with the crop outlined, and "
          "the same crop (zoomed 2x) for each scheme with its &Delta;E map:</p>\n"
       << DeltaEColourBar()
       << "<figure><div class=\"framed\"><img src=\"full.png\" alt=\"full render\"><div class=\"crop\" style=\"left:" << c.x
       << "px;top:" << c.y << "px;width:" << c.side << "px;height:" << c.side
       << "px\"></div></div><figcaption>full quality</figcaption></figure>\n";
  if (const RunRecord * full = result.Find("full"))
  {
    ImagePanel(html, *full, false);
  }
  html << "<br>\n";
  for (const RunRecord & r : result.runs)
  {
    if (r.label != "full" && HasImagePanel(r, result.panelRatio))
    {
      ImagePanel(html, r, true);
    }
  }
}
} // namespace

void
WriteReportSections(std::ostream & html, const ExperimentResult & result)
{
  InterblockSection(html, result);
  DistributionSection(html, result);
  SweepSection(html, result);
  ImageSection(html, result);
  html << "<h2>Every run</h2>\n";
  RunTable(html, result);
}
} // namespace tfad::report
