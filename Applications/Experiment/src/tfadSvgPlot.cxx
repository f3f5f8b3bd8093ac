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
constexpr int      kMarkers = 7;
constexpr double   kLeft = 70, kRight = 190, kTop = 36, kBottom = 52;
constexpr double   kLabelFont = 10, kLabelCharWidth = 6.2; // a sans-serif digit at 10 px is about 5.6 px wide
/** On a log axis with zeros, their row lies this many decades below the lowest other value. */
constexpr double   kZeroRowDecades = 0.6;

/** Round tick values in [low, high]: about six on a linear axis; 1, 2, 5 per decade on a log one
 *  (in log10), thinned to whole decades, then to every other, where more than `most` would crowd. */
std::vector<double>
Ticks(double low, double high, bool log, std::size_t most)
{
  std::vector<double> ticks;
  if (!log)
  {
    const double raw = (high - low) / 6, magnitude = std::pow(10, std::floor(std::log10(raw)));
    const double step = raw / magnitude < 2 ? 2 * magnitude : raw / magnitude < 5 ? 5 * magnitude : 10 * magnitude;
    for (double t = std::ceil(low / step) * step; t <= high + 1e-9 * step; t += step)
    {
      ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    }
    return ticks;
  }
  for (const std::vector<double> & mantissas : { std::vector<double>{ 1, 2, 5 }, std::vector<double>{ 1 } })
  {
    ticks.clear();
    for (double decade = std::floor(low); decade <= std::ceil(high); decade += 1)
    {
      for (double mantissa : mantissas)
      {
        const double t = decade + std::log10(mantissa);
        if (t >= low - 1e-9 && t <= high + 1e-9)
        {
          ticks.push_back(t);
        }
      }
    }
    if (ticks.size() <= most)
    {
      return ticks;
    }
  }
  std::vector<double> everyOther;
  for (std::size_t n = 0; n < ticks.size(); n += 2)
  {
    everyOther.push_back(ticks[n]);
  }
  return everyOther;
}

/** Marker `kind` (circle, square, triangle, diamond, inverted triangle, plus, cross) at (x, y);
 *  `role` is its class: "point" on the plot, "key" in the legend. */
std::string
Marker(int kind, double x, double y, const std::string & colour, bool hollow, const char * role)
{
  constexpr double   r = 4;
  std::ostringstream svg;
  svg.precision(5);
  const std::string paint = hollow ? "fill=\"#fff\" stroke=\"" + colour + "\" stroke-width=\"1.5\"" : "fill=\"" + colour + "\"";
  const auto path = [&](const std::vector<std::pair<double, double>> & corners) {
    svg << "<path class=\"" << role << "\" " << paint << " d=\"";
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
      svg << "<circle class=\"" << role << "\" cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << r << "\" " << paint << "/>\n";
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

/** A series' style with its defaults filled in. */
struct ResolvedStyle
{
  std::string colour, dash;
  int         marker = 0;
  bool        hollow = false;
};

ResolvedStyle
Resolve(const SeriesStyle & style, std::size_t k)
{
  ResolvedStyle r;
  r.colour = style.colour.empty() ? kColours[k % std::size(kColours)] : style.colour;
  r.dash = style.dash.empty() ? kDashes[k % std::size(kDashes)] : style.dash == "-" ? "" : style.dash;
  r.marker = style.marker >= 0 ? style.marker : int(k % kMarkers);
  r.hollow = style.hollow;
  return r;
}

std::string
DashAttribute(const std::string & dash)
{
  return dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"";
}

/** An axis-aligned box in pixels, for keeping labels apart. */
struct Box
{
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool   Overlaps(const Box & o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool   Inside(const Box & o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};

/** Where data values land on the page: the axes' ranges (in log10 where logarithmic) and the plot's rectangle. */
class PlotFrame
{
public:
  PlotFrame(const PlotAxes & axes, const std::vector<PlotSeries> & series);

  /** True where the point can be drawn: finite, and positive on a log axis (zero on a log y axis too). */
  bool   Shown(double x, double y) const;
  double X(double value) const { return XAt(Axis(value, m_Axes.logX)); }
  double Y(double value) const { return YAt(m_ZeroRow && value <= 0 ? m_ZeroRowAt : Axis(value, m_Axes.logY)); }
  double Width() const { return m_Axes.width - kLeft - kRight; }
  double Height() const { return m_Axes.height - kTop - kBottom; }
  Box    Area() const { return { kLeft, kTop, kLeft + Width(), kTop + Height() }; }
  /** The axes, tick lines and their labels, the axis titles. */
  std::string Grid() const;

private:
  static double Axis(double value, bool log) { return log ? std::log10(value) : value; }
  /** Pixels of a position on an axis (log10 of the value on a log axis). */
  double XAt(double t) const { return kLeft + (t - m_XLow) / (m_XHigh - m_XLow) * Width(); }
  double YAt(double t) const { return kTop + Height() - (t - m_YLow) / (m_YHigh - m_YLow) * Height(); }

  PlotAxes m_Axes;
  double   m_XLow = 0, m_XHigh = 1, m_YLow = 0, m_YHigh = 1;
  bool     m_ZeroRow = false; ///< a log y axis with zeros to show
  double   m_ZeroRowAt = 0;
};

PlotFrame::PlotFrame(const PlotAxes & axes, const std::vector<PlotSeries> & series)
  : m_Axes(axes)
{
  double xLow = std::numeric_limits<double>::max(), xHigh = -xLow, yLow = xLow, yHigh = -xLow;
  for (const PlotSeries & s : series)
  {
    for (const PlotPoint & p : s.points)
    {
      const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && (!axes.logX || p.x > 0);
      if (finite && axes.logY && p.y == 0)
      {
        m_ZeroRow = true;
      }
      if (!finite || (axes.logY && p.y <= 0))
      {
        continue;
      }
      const bool xRange = p.xLow < p.xHigh && (!axes.logX || p.xLow > 0);
      const bool yRange = p.yLow < p.yHigh && (!axes.logY || p.yLow > 0);
      xLow = std::min(xLow, Axis(xRange ? p.xLow : p.x, axes.logX)), xHigh = std::max(xHigh, Axis(xRange ? p.xHigh : p.x, axes.logX));
      yLow = std::min(yLow, Axis(yRange ? p.yLow : p.y, axes.logY)), yHigh = std::max(yHigh, Axis(yRange ? p.yHigh : p.y, axes.logY));
    }
  }
  if (xHigh < xLow) // nothing to plot but maybe zeros
  {
    xLow = 0, xHigh = 1;
  }
  if (yHigh < yLow)
  {
    yLow = 0, yHigh = 1;
  }
  // Linear axes start at zero; a little room around the points; at least one tick on each axis.
  xLow = axes.logX ? xLow : std::min(xLow, 0.0);
  yLow = axes.logY ? yLow : std::min(yLow, 0.0);
  const double xPad = std::max(0.05 * (xHigh - xLow), axes.logX ? 0.15 : 0.5);
  const double yPad = std::max(0.05 * (yHigh - yLow), axes.logY ? 0.15 : 0.5);
  m_XLow = xLow - (axes.logX ? xPad : 0), m_XHigh = xHigh + xPad;
  m_YLow = yLow - (axes.logY ? yPad : 0), m_YHigh = yHigh + yPad;
  if (m_ZeroRow)
  {
    m_ZeroRowAt = m_YLow - kZeroRowDecades;
    m_YLow = m_ZeroRowAt - 0.15;
  }
}

bool
PlotFrame::Shown(double x, double y) const
{
  return std::isfinite(x) && std::isfinite(y) && (!m_Axes.logX || x > 0) && (!m_Axes.logY || y > 0 || (m_ZeroRow && y == 0));
}

std::string
PlotFrame::Grid() const
{
  std::ostringstream svg;
  svg.precision(5);
  svg << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << Width() << "\" height=\"" << Height()
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  const auto tickText = [](double t, bool log, AxisUnit unit) { return TickText(log ? std::pow(10, t) : t, unit); };
  // On a log axis with zeros, the decades start above the break between them and the zeros' row.
  const double zeroBreak = m_ZeroRowAt + 0.5 * kZeroRowDecades;
  for (double t : Ticks(m_XLow, m_XHigh, m_Axes.logX, std::size_t(Width() / 64)))
  {
    const double px = XAt(t);
    svg << "<line x1=\"" << px << "\" y1=\"" << kTop << "\" x2=\"" << px << "\" y2=\"" << kTop + Height()
        << "\" stroke=\"#ddd\"/><text x=\"" << px << "\" y=\"" << kTop + Height() + 16 << "\" text-anchor=\"middle\">"
        << tickText(t, m_Axes.logX, m_Axes.xUnit) << "</text>\n";
  }
  const auto row = [&](double t, const std::string & text) {
    const double py = YAt(t);
    svg << "<line x1=\"" << kLeft << "\" y1=\"" << py << "\" x2=\"" << kLeft + Width() << "\" y2=\"" << py
        << "\" stroke=\"#ddd\"/><text x=\"" << kLeft - 6 << "\" y=\"" << py + 4 << "\" text-anchor=\"end\">" << text << "</text>\n";
  };
  for (double t : Ticks(m_ZeroRow ? zeroBreak : m_YLow, m_YHigh, m_Axes.logY, std::size_t(Height() / 22)))
  {
    row(t, tickText(t, m_Axes.logY, m_Axes.yUnit));
  }
  if (m_ZeroRow) // the zeros' row, set off from the log axis by a break
  {
    row(m_ZeroRowAt, "0");
    const double py = YAt(zeroBreak);
    svg << "<path d=\"M" << kLeft - 5 << ',' << py + 3 << "l10,-6M" << kLeft - 5 << ',' << py + 7 << "l10,-6\" stroke=\"#444\"/>\n";
  }
  svg << "<text x=\"" << kLeft + Width() / 2 << "\" y=\"" << m_Axes.height - 12 << "\" text-anchor=\"middle\">"
      << EscapeXml(m_Axes.xLabel) << "</text>\n<text transform=\"translate(16," << kTop + Height() / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << EscapeXml(m_Axes.yLabel) << "</text>\n";
  return svg.str();
}

/** The min-max bars of a point along x and y. */
std::string
RangeBars(const PlotFrame & frame, const PlotPoint & p, const std::string & colour)
{
  std::ostringstream svg;
  svg.precision(5);
  const auto bar = [&](double x0, double y0, double x1, double y1, double capX, double capY) {
    svg << "<path class=\"range\" stroke=\"" << colour << "\" stroke-width=\"1.2\" d=\"M" << x0 << ',' << y0 << 'L' << x1
        << ',' << y1 << 'M' << x0 - capX << ',' << y0 - capY << 'L' << x0 + capX << ',' << y0 + capY << 'M' << x1 - capX
        << ',' << y1 - capY << 'L' << x1 + capX << ',' << y1 + capY << "\"/>\n";
  };
  if (p.xLow < p.xHigh && frame.Shown(p.xLow, p.y))
  {
    bar(frame.X(p.xLow), frame.Y(p.y), frame.X(p.xHigh), frame.Y(p.y), 0, 4);
  }
  if (p.yLow < p.yHigh && frame.Shown(p.x, p.yLow))
  {
    bar(frame.X(p.x), frame.Y(p.yLow), frame.X(p.x), frame.Y(p.yHigh), 4, 0);
  }
  return svg.str();
}

/** Labels beside their points, each at the first place near it that overlaps no other label and no marker. */
std::string
PlaceLabels(const PlotFrame & frame, const std::vector<PlotSeries> & series)
{
  std::vector<Box> taken; // markers and min-max bars
  for (const PlotSeries & s : series)
  {
    for (const PlotPoint & p : s.points)
    {
      if (!frame.Shown(p.x, p.y))
      {
        continue;
      }
      const double px = frame.X(p.x), py = frame.Y(p.y);
      taken.push_back({ px - 5, py - 5, px + 5, py + 5 });
      if (p.xLow < p.xHigh && frame.Shown(p.xLow, p.y))
      {
        taken.push_back({ frame.X(p.xLow) - 1, py - 4, frame.X(p.xHigh) + 1, py + 4 });
      }
      if (p.yLow < p.yHigh && frame.Shown(p.x, p.yLow))
      {
        taken.push_back({ px - 4, frame.Y(p.yHigh) - 1, px + 4, frame.Y(p.yLow) + 1 });
      }
    }
  }
  std::ostringstream svg;
  svg.precision(5);
  for (std::size_t k = 0; k < series.size(); ++k)
  {
    const std::string colour = Resolve(series[k].style, k).colour;
    for (const PlotPoint & p : series[k].points)
    {
      if (p.label.empty() || !frame.Shown(p.x, p.y))
      {
        continue;
      }
      const double w = kLabelCharWidth * double(p.label.size()), px = frame.X(p.x), py = frame.Y(p.y);
      // Baseline positions: above right, below right, above left, below left, right, left, then farther out.
      const std::pair<double, double> places[] = { { px + 6, py - 6 },      { px + 6, py + 14 },      { px - 6 - w, py - 6 },
                                                   { px - 6 - w, py + 14 }, { px + 8, py + 4 },       { px - 8 - w, py + 4 },
                                                   { px - w / 2, py - 10 }, { px - w / 2, py + 18 },  { px + 6, py - 18 },
                                                   { px + 6, py + 26 },     { px - 6 - w, py - 18 }, { px - 6 - w, py + 26 } };
      for (const auto & [x, y] : places)
      {
        const Box box{ x, y - 0.85 * kLabelFont, x + w, y + 0.25 * kLabelFont };
        if (box.Inside(frame.Area()) && std::none_of(taken.begin(), taken.end(), [&](const Box & t) { return t.Overlaps(box); }))
        {
          taken.push_back(box);
          svg << "<text class=\"label\" x=\"" << x << "\" y=\"" << y << "\" font-size=\"" << kLabelFont << "\" fill=\""
              << colour << "\">" << EscapeXml(p.label) << "</text>\n";
          break;
        }
      }
    }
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
TickText(double value, AxisUnit unit)
{
  const auto scaled = [&](double divisor, const char * name) {
    std::ostringstream text;
    text.precision(3);
    text << value / divisor << ' ' << name;
    return text.str();
  };
  switch (unit)
  {
    case AxisUnit::Bytes:
      return std::abs(value) >= 1e9 ? scaled(1e9, "GB") : std::abs(value) >= 1e6 ? scaled(1e6, "MB")
                                    : std::abs(value) >= 1e3 ? scaled(1e3, "kB")
                                                             : scaled(1, "B");
    case AxisUnit::Milliseconds:
      return std::abs(value) >= 1000 ? scaled(1000, "s") : scaled(1, "ms");
    default:
      return TickText(value);
  }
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
  const PlotFrame    frame(axes, series);
  std::ostringstream svg;
  svg.precision(5);
  svg << "<svg class=\"plot\" width=\"" << axes.width << "\" height=\"" << axes.height << "\" viewBox=\"0 0 " << axes.width
      << ' ' << axes.height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<text x=\"" << kLeft << "\" y=\"20\" font-size=\"14\" font-weight=\"bold\">" << EscapeXml(axes.title) << "</text>\n"
      << frame.Grid();
  // Lines and bars first, then every marker, label and the legend above them.
  std::ostringstream markers;
  markers.precision(5);
  for (std::size_t k = 0; k < series.size(); ++k)
  {
    const ResolvedStyle style = Resolve(series[k].style, k);
    auto                points = series[k].points;
    std::sort(points.begin(), points.end(), [](const PlotPoint & a, const PlotPoint & b) {
      return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    std::ostringstream line;
    line.precision(5);
    for (const PlotPoint & p : points)
    {
      if (frame.Shown(p.x, p.y))
      {
        line << frame.X(p.x) << ',' << frame.Y(p.y) << ' ';
        svg << RangeBars(frame, p, style.colour);
        markers << Marker(style.marker, frame.X(p.x), frame.Y(p.y), style.colour, style.hollow, "point");
      }
    }
    svg << "<polyline points=\"" << line.str() << "\" fill=\"none\" stroke=\"" << style.colour << "\" stroke-width=\"1.8\""
        << DashAttribute(style.dash) << "/>\n";
    const double ly = kTop + 14 + 18 * double(k), lx = axes.width - kRight + 10;
    markers << "<line x1=\"" << lx << "\" y1=\"" << ly - 4 << "\" x2=\"" << lx + 28 << "\" y2=\"" << ly - 4 << "\" stroke=\""
            << style.colour << "\" stroke-width=\"2\"" << DashAttribute(style.dash) << "/>"
            << Marker(style.marker, lx + 14, ly - 4, style.colour, style.hollow, "key") << "<text x=\"" << lx + 34
            << "\" y=\"" << ly << "\">" << EscapeXml(series[k].name) << "</text>\n";
  }
  svg << markers.str() << PlaceLabels(frame, series) << "</svg>\n";
  return svg.str();
}

std::string
SvgStackedBars(const std::string & title, const std::vector<std::string> & segmentNames, const std::vector<PlotBar> & bars)
{
  constexpr double barHeight = 16, gap = 5, labelWidth = 150, barWidth = 420;
  const double     width = labelWidth + barWidth + 20, height = kTop + double(bars.size()) * (barHeight + gap) + 40;
  std::ostringstream svg;
  svg.precision(5);
  svg << "<svg width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' ' << height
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
