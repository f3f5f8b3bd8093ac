#include "tfadSvgPlot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace tfad
{
namespace
{
// Okabe and Ito's colour-blind-safe palette, yellow last (weak on white).
const char * const kColours[] = { "#000000", "#E69F00", "#56B4E9", "#009E73", "#0072B2",
                                  "#D55E00", "#CC79A7", "#999999", "#F0E442" };
const char * const kDashes[] = { "", "7,3", "2,3", "9,3,2,3", "4,2,1,2" };
constexpr std::size_t kMarkers = 7;
constexpr double kWidth = 680, kHeight = 400, kLeft = 70, kRight = 210, kTop = 36, kBottom = 52;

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

/** Marker `kind` (circle, square, triangle, diamond, inverted triangle, plus, cross) at (x, y);
 *  `role` is its class: "point" on the plot, "key" in the legend. */
std::string
Marker(std::size_t kind, double x, double y, const char * colour, const char * role)
{
  constexpr double   r = 4;
  std::ostringstream svg;
  svg.precision(5);
  const auto path = [&](const std::vector<std::pair<double, double>> & corners) {
    svg << "<path class=\"" << role << "\" fill=\"" << colour << "\" d=\"";
    for (std::size_t n = 0; n < corners.size(); ++n)
    {
      svg << (n ? 'L' : 'M') << x + corners[n].first << ',' << y + corners[n].second;
    }
    svg << "Z\"/>\n";
  };
  const auto strokes = [&](double a, double b, double c, double d) {
    svg << "<path class=\"" << role << "\" stroke=\"" << colour << "\" stroke-width=\"2\" d=\"M" << x - a << ',' << y - b << 'L'
        << x + a << ',' << y + b << 'M' << x - c << ',' << y - d << 'L' << x + c << ',' << y + d << "\"/>\n";
  };
  switch (kind % kMarkers)
  {
    case 0:
      svg << "<circle class=\"" << role << "\" cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << r << "\" fill=\"" << colour << "\"/>\n";
      break;
    case 1:
      path({ { -r, -r }, { r, -r }, { r, r }, { -r, r } });
      break;
    case 2:
      path({ { 0, -1.2 * r }, { 1.1 * r, r }, { -1.1 * r, r } });
      break;
    case 3:
      path({ { 0, -1.3 * r }, { 1.3 * r, 0 }, { 0, 1.3 * r }, { -1.3 * r, 0 } });
      break;
    case 4:
      path({ { 0, 1.2 * r }, { 1.1 * r, -r }, { -1.1 * r, -r } });
      break;
    case 5:
      strokes(1.3 * r, 0, 0, 1.3 * r);
      break;
    default:
      strokes(r, r, r, -r);
  }
  return svg.str();
}
} // namespace

std::string
TickText(double value)
{
  std::ostringstream text;
  if (std::abs(value) >= 1 && std::abs(value) < 1e9 && std::abs(value - std::round(value)) < 1e-9 * std::abs(value))
  {
    text << static_cast<long long>(std::llround(value));
  }
  else
  {
    text.precision(4);
    text << value;
  }
  return text.str();
}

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
    for (const PlotPoint & p : s.points)
    {
      if (shown(p.x, p.y))
      {
        const bool xRange = p.xLow < p.xHigh && shown(p.xLow, p.y), yRange = p.yLow < p.yHigh && shown(p.x, p.yLow);
        xLow = std::min(xLow, x(xRange ? p.xLow : p.x)), xHigh = std::max(xHigh, x(xRange ? p.xHigh : p.x));
        yLow = std::min(yLow, y(yRange ? p.yLow : p.y)), yHigh = std::max(yHigh, y(yRange ? p.yHigh : p.y));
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
  const auto tick = [&](double t, bool log) { return TickText(log ? std::pow(10, t) : t); };
  for (double t : xTicks)
  {
    const double px = sxRaw(t);
    svg << "<line x1=\"" << px << "\" y1=\"" << kTop << "\" x2=\"" << px << "\" y2=\"" << kTop + plotH
        << "\" stroke=\"#ddd\"/><text x=\"" << px << "\" y=\"" << kTop + plotH + 16 << "\" text-anchor=\"middle\">"
        << tick(t, axes.logX) << "</text>\n";
  }
  for (double t : yTicks)
  {
    svg << "<line x1=\"" << kLeft << "\" y1=\"" << syRaw(t) << "\" x2=\"" << kLeft + plotW << "\" y2=\"" << syRaw(t)
        << "\" stroke=\"#ddd\"/><text x=\"" << kLeft - 6 << "\" y=\"" << syRaw(t) + 4 << "\" text-anchor=\"end\">"
        << tick(t, axes.logY) << "</text>\n";
  }
  svg << "<text x=\"" << kLeft + plotW / 2 << "\" y=\"" << kHeight - 12 << "\" text-anchor=\"middle\">"
      << EscapeXml(axes.xLabel) << "</text>\n<text transform=\"translate(16," << kTop + plotH / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << EscapeXml(axes.yLabel) << "</text>\n";
  // Lines and bars first, then every marker and label above them.
  std::ostringstream markers;
  markers.precision(5);
  for (std::size_t k = 0; k < series.size(); ++k)
  {
    const char * colour = kColours[k % std::size(kColours)];
    const char * dash = kDashes[k % std::size(kDashes)];
    auto         points = series[k].points;
    std::sort(points.begin(), points.end(), [](const PlotPoint & a, const PlotPoint & b) {
      return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    std::ostringstream line;
    line.precision(5);
    for (const PlotPoint & p : points)
    {
      if (!shown(p.x, p.y))
      {
        continue;
      }
      line << sx(p.x) << ',' << sy(p.y) << ' ';
      if (p.xLow < p.xHigh && shown(p.xLow, p.y))
      {
        const double y0 = sy(p.y), x0 = sx(p.xLow), x1 = sx(p.xHigh);
        svg << "<path class=\"range\" stroke=\"" << colour << "\" stroke-width=\"1.2\" d=\"M" << x0 << ',' << y0 << 'L' << x1
            << ',' << y0 << 'M' << x0 << ',' << y0 - 4 << 'L' << x0 << ',' << y0 + 4 << 'M' << x1 << ',' << y0 - 4 << 'L'
            << x1 << ',' << y0 + 4 << "\"/>\n";
      }
      if (p.yLow < p.yHigh && shown(p.x, p.yLow))
      {
        const double x0 = sx(p.x), y0 = sy(p.yLow), y1 = sy(p.yHigh);
        svg << "<path class=\"range\" stroke=\"" << colour << "\" stroke-width=\"1.2\" d=\"M" << x0 << ',' << y0 << 'L' << x0
            << ',' << y1 << 'M' << x0 - 4 << ',' << y0 << 'L' << x0 + 4 << ',' << y0 << 'M' << x0 - 4 << ',' << y1 << 'L'
            << x0 + 4 << ',' << y1 << "\"/>\n";
      }
      markers << Marker(k, sx(p.x), sy(p.y), colour, "point");
      if (!p.label.empty())
      {
        markers << "<text x=\"" << sx(p.x) + 6 << "\" y=\"" << sy(p.y) - 6 << "\" font-size=\"10\" fill=\"" << colour
                << "\">" << EscapeXml(p.label) << "</text>\n";
      }
    }
    svg << "<polyline points=\"" << line.str() << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\""
        << (*dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "") << "/>\n";
    const double ly = kTop + 14 + 18 * double(k);
    markers << "<line x1=\"" << kWidth - kRight + 10 << "\" y1=\"" << ly - 4 << "\" x2=\"" << kWidth - kRight + 38
            << "\" y2=\"" << ly - 4 << "\" stroke=\"" << colour << "\" stroke-width=\"2\""
            << (*dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "") << "/>"
            << Marker(k, kWidth - kRight + 24, ly - 4, colour, "key") << "<text x=\"" << kWidth - kRight + 44 << "\" y=\"" << ly
            << "\">" << EscapeXml(series[k].name) << "</text>\n";
  }
  svg << markers.str();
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
