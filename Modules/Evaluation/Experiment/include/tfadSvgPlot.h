#ifndef tfadSvgPlot_h
#define tfadSvgPlot_h

#include <string>
#include <utility>
#include <vector>

namespace tfad
{
/** A named polyline of (x, y) points. */
struct PlotSeries
{
  std::string                            name;
  std::vector<std::pair<double, double>> points;
};

struct PlotAxes
{
  std::string title, xLabel, yLabel;
  bool        logX = false; ///< decades; non-positive values are left out
  bool        logY = false;
};

/** \brief An inline SVG line plot with markers, axes, ticks and a legend (no scripts, no external references). */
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

/** Text with &, <, >, " escaped for HTML and SVG. */
std::string EscapeXml(const std::string & text);

} // namespace tfad

#endif
