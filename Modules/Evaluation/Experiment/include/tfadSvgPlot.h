#ifndef tfadSvgPlot_h
#define tfadSvgPlot_h

#include <string>
#include <vector>

namespace tfad
{
/** A point of a plot: where, optional ranges of x and y (min-max bars) and an optional label. */
struct PlotPoint
{
  double      x = 0, y = 0;
  double      xLow = 0, xHigh = 0; ///< drawn as a bar when xLow < xHigh
  std::string label;
  double      yLow = 0, yHigh = 0; ///< drawn as a bar when yLow < yHigh
};

/** A named polyline of points, told apart from the others by colour, marker and dash. */
struct PlotSeries
{
  std::string            name;
  std::vector<PlotPoint> points;
};

struct PlotAxes
{
  std::string title, xLabel, yLabel;
  bool        logX = false; ///< decades; non-positive values are left out
  bool        logY = false;
};

/** \brief An inline SVG line plot with markers, axes, ticks and a legend (no scripts, no external references).
 *
 * Series k has colour k of a colour-blind-safe palette (Okabe and Ito), marker k mod 7 and
 * dash k mod 5, so curves lying on each other stay apart; markers are drawn above every line,
 * so a single point is never hidden. Every point is a `class="point"` element.
 */
std::string SvgLinePlot(const PlotAxes & axes, const std::vector<PlotSeries> & series);

/** One stacked bar: its label and the heights of its segments (in the order of the segment names). */
struct PlotBar
{
  std::string         label;
  std::vector<double> segments;
};

/** \brief An inline SVG chart of horizontal stacked bars, each normalised to its total. */
std::string SvgStackedBars(const std::string & title, const std::vector<std::string> & segmentNames,
                           const std::vector<PlotBar> & bars);

/** A tick label: whole numbers as they are (10000, not 1e+04), others with up to four significant digits. */
std::string TickText(double value);

/** Text with &, <, >, " escaped for HTML and SVG. */
std::string EscapeXml(const std::string & text);

} // namespace tfad

#endif
