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

/** How a series is drawn; empty or negative fields take the series' place in the plot's defaults. */
struct SeriesStyle
{
  std::string colour;      ///< "#0072B2"
  int         marker = -1; ///< 0 circle, 1 square, 2 triangle, 3 diamond, 4 inverted triangle, 5 plus, 6 cross
  std::string dash;        ///< an SVG stroke-dasharray; "-" for a solid line where the default would dash
  bool        hollow = false;
};

/** A named polyline of points, told apart from the others by colour, marker and dash. */
struct PlotSeries
{
  std::string            name;
  std::vector<PlotPoint> points;
  SeriesStyle            style;
};

/** What an axis' values are, for its tick labels. */
enum class AxisUnit
{
  Plain,        ///< 0.5, 10, 10000
  Bytes,        ///< 500 kB, 2 MB, 1 GB (powers of 1000)
  Milliseconds, ///< 20 ms, 500 ms, 2 s
};

struct PlotAxes
{
  std::string title, xLabel, yLabel;
  bool        logX = false; ///< decades; non-positive values are left out
  bool        logY = false; ///< decades; zeros are drawn on a row of their own below, others left out
  AxisUnit    xUnit = AxisUnit::Plain, yUnit = AxisUnit::Plain;
  double      width = 720, height = 420; ///< pixels; the plot shrinks to fit a narrower page
};

/** \brief An inline SVG line plot with markers, axes, ticks and a legend (no scripts, no external references).
 *
 * Series k has, unless its style says otherwise, colour k of a colour-blind-safe palette (Okabe
 * and Ito), marker k mod 7 and dash k mod 5, so curves lying on each other stay apart; markers
 * are drawn above every line, so a single point is never hidden. Every point is a
 * `class="point"` element. A point's label goes beside it where it overlaps no other label and
 * no marker, and is left out where no such place is near (`class="label"`).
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
/** A value as a person writes it in `unit`: "500 kB", "2.5 MB", "20 ms", "1.5 s". */
std::string TickText(double value, AxisUnit unit);

/** Text with &, <, >, " escaped for HTML and SVG. */
std::string EscapeXml(const std::string & text);

} // namespace tfad

#endif
