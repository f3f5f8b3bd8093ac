#include "tfadSvgPlot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace tfad
{
namespace
{
const char * const kColours[] = { "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                                  "#e377c2", "#7f7f7f", "#bcbd22", "#17becf" };
constexpr double kWidth = 640, kHeight = 400, kLeft = 70, kRight = 170, kTop = 36, kBottom = 52;

/** Round tick values in [low, high]: about six on a linear axis; 1, 2, 5 per decade on a log one (in log10). */
std::vector<double>
Ticks(double low, double high, bool log)
{
  std::vector<double> ticks;
  if (log)
  {
    for (double decade = std::floor(low); decade <= std::ceil(high); decade += 1)
    {
      for (double mantissa : { 1.0, 2.0, 5.0 })
      {
        const double t = decade + std::log10(mantissa);
        if (t >= low - 1e-9 && t <= high + 1e-9)
        {
          ticks.push_back(t);
        }
      }
    }
    return ticks;
  }
  const double raw = (high - low) / 6, magnitude = std::pow(10, std::floor(std::log10(raw)));
  const double step = raw / magnitude < 2 ? 2 * magnitude : raw / magnitude < 5 ? 5 * magnitude : 10 * magnitude;
  for (double t = std::ceil(low / step) * step; t <= high + 1e-9 * step; t += step)
  {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string
TickText(double value, bool log)
{
  std::ostringstream text;
  text.precision(4);
  text << (log ? std::pow(10, value) : value);
  return text.str();
}
} // namespace

std::string
EscapeXml(const std::string & text)
{
  std::string out;
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string
SvgLinePlot(const PlotAxes & axes, const std::vector<PlotSeries> & series)
{
  const auto x = [&](double v) { return axes.logX ? std::log10(v) : v; };
  const auto y = [&](double v) { return axes.logY ? std::log10(v) : v; };
  const auto shown = [&](double px, double py) {
    return std::isfinite(px) && std::isfinite(py) && (!axes.logX || px > 0) && (!axes.logY || py > 0);
  };
  double xLow = std::numeric_limits<double>::max(), xHigh = -xLow, yLow = xLow, yHigh = -xLow;
  for (const PlotSeries & s : series)
  {
    for (const auto & [px, py] : s.points)
    {
      if (shown(px, py))
      {
        xLow = std::min(xLow, x(px)), xHigh = std::max(xHigh, x(px));
        yLow = std::min(yLow, y(py)), yHigh = std::max(yHigh, y(py));
      }
    }
  }
  if (xHigh < xLow) // nothing to plot
  {
    xLow = 0, xHigh = 1, yLow = 0, yHigh = 1;
  }
  // Linear axes start at zero.
  xLow = axes.logX ? xLow : std::min(xLow, 0.0);
  yLow = axes.logY ? yLow : std::min(yLow, 0.0);
  // A little room around the points; at least one tick on each axis.
  const double xPad = std::max(0.05 * (xHigh - xLow), axes.logX ? 0.15 : 0.5);
  const double yPad = std::max(0.05 * (yHigh - yLow), axes.logY ? 0.15 : 0.5);
  xLow -= axes.logX ? xPad : 0, xHigh += xPad;
  yLow -= axes.logY ? yPad : 0, yHigh += yPad;
  const std::vector<double> xTicks = Ticks(xLow, xHigh, axes.logX), yTicks = Ticks(yLow, yHigh, axes.logY);
  const double plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
  const auto   sxRaw = [&](double t) { return kLeft + (t - xLow) / (xHigh - xLow) * plotW; };
  const auto   syRaw = [&](double t) { return kTop + plotH - (t - yLow) / (yHigh - yLow) * plotH; };
  const auto   sx = [&](double v) { return sxRaw(x(v)); };
  const auto   sy = [&](double v) { return syRaw(y(v)); };

  std::ostringstream svg;
  svg.precision(5);
  svg << "<svg width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<text x=\"" << kLeft << "\" y=\"20\" font-size=\"14\" font-weight=\"bold\">" << EscapeXml(axes.title)
      << "</text>\n<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plotW << "\" height=\"" << plotH
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double t : xTicks)
  {
    const double px = sxRaw(t);
    svg << "<line x1=\"" << px << "\" y1=\"" << kTop << "\" x2=\"" << px << "\" y2=\"" << kTop + plotH
        << "\" stroke=\"#ddd\"/><text x=\"" << px << "\" y=\"" << kTop + plotH + 16 << "\" text-anchor=\"middle\">"
        << TickText(t, axes.logX) << "</text>\n";
  }
  for (double t : yTicks)
  {
    svg << "<line x1=\"" << kLeft << "\" y1=\"" << syRaw(t) << "\" x2=\"" << kLeft + plotW << "\" y2=\"" << syRaw(t)
        << "\" stroke=\"#ddd\"/><text x=\"" << kLeft - 6 << "\" y=\"" << syRaw(t) + 4 << "\" text-anchor=\"end\">"
        << TickText(t, axes.logY) << "</text>\n";
  }
  svg << "<text x=\"" << kLeft + plotW / 2 << "\" y=\"" << kHeight - 12 << "\" text-anchor=\"middle\">"
      << EscapeXml(axes.xLabel) << "</text>\n<text transform=\"translate(16," << kTop + plotH / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << EscapeXml(axes.yLabel) << "</text>\n";
  for (std::size_t k = 0; k < series.size(); ++k)
  {
    const char * colour = kColours[k % std::size(kColours)];
    auto         points = series[k].points;
    std::sort(points.begin(), points.end());
    std::ostringstream line;
    line.precision(5);
    for (const auto & [px, py] : points)
    {
      if (!shown(px, py))
      {
        continue;
      }
      line << sx(px) << ',' << sy(py) << ' ';
      svg << "<circle cx=\"" << sx(px) << "\" cy=\"" << sy(py) << "\" r=\"3.5\" fill=\"" << colour << "\"/>\n";
    }
    svg << "<polyline points=\"" << line.str() << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\"/>\n";
    const double ly = kTop + 14 + 18 * double(k);
    svg << "<line x1=\"" << kWidth - kRight + 14 << "\" y1=\"" << ly - 4 << "\" x2=\"" << kWidth - kRight + 34
        << "\" y2=\"" << ly - 4 << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/><text x=\""
        << kWidth - kRight + 40 << "\" y=\"" << ly << "\">" << EscapeXml(series[k].name) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string
SvgStackedBars(const std::string & title, const std::vector<std::string> & segmentNames, const std::vector<PlotBar> & bars)
{
  constexpr double barHeight = 16, gap = 5, labelWidth = 150, barWidth = 420;
  const double     height = kTop + double(bars.size()) * (barHeight + gap) + 40;
  std::ostringstream svg;
  svg.precision(5);
  svg << "<svg width=\"" << labelWidth + barWidth + 20 << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<text x=\"4\" y=\"20\" font-size=\"14\" font-weight=\"bold\">"
      << EscapeXml(title) << "</text>\n";
  for (std::size_t b = 0; b < bars.size(); ++b)
  {
    const double y = kTop + double(b) * (barHeight + gap);
    double       total = 0;
    for (double v : bars[b].segments)
    {
      total += v;
    }
    svg << "<text x=\"" << labelWidth - 6 << "\" y=\"" << y + 12 << "\" text-anchor=\"end\">" << EscapeXml(bars[b].label)
        << "</text>\n";
    double x = labelWidth;
    for (std::size_t s = 0; s < bars[b].segments.size() && total > 0; ++s)
    {
      const double w = bars[b].segments[s] / total * barWidth;
      svg << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << barHeight << "\" fill=\""
          << kColours[s % std::size(kColours)] << "\"><title>" << EscapeXml(segmentNames[s]) << ": "
          << bars[b].segments[s] << "</title></rect>\n";
      x += w;
    }
  }
  const double legendY = kTop + double(bars.size()) * (barHeight + gap) + 18;
  for (std::size_t s = 0; s < segmentNames.size(); ++s)
  {
    const double x = labelWidth + 70 * double(s);
    svg << "<rect x=\"" << x << "\" y=\"" << legendY - 10 << "\" width=\"12\" height=\"12\" fill=\""
        << kColours[s % std::size(kColours)] << "\"/><text x=\"" << x + 16 << "\" y=\"" << legendY << "\">"
        << EscapeXml(segmentNames[s]) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

} // namespace tfad
