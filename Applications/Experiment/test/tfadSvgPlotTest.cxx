#include "tfadSvgPlot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
tfad::PlotPoint
P(double x, double y, std::string label = "")
{
  tfad::PlotPoint p;
  p.x = x;
  p.y = y;
  p.label = std::move(label);
  return p;
}

std::size_t
Count(const std::string & text, const std::string & part)
{
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
  {
    ++n;
  }
  return n;
}
} // namespace

TEST(SvgPlot, LogAxesTickOneTwoFiveAndLeaveOutWhatTheyCannotShow)
{
  const std::vector<tfad::PlotSeries> series{ { "hq", { P(4, 0.15), P(15, 0.85), P(120, 30.3) }, {} },
                                              { "uni", { P(12.9, 7.8), P(0, 1.0), P(-3, 1.0) }, {} } };
  const std::string svg = tfad::SvgLinePlot({ "ΔE", "ratio", "ΔE_RMS", true, true }, series);
  EXPECT_EQ(Count(svg, "class=\"point\""), 4u); // ratios 0 and -3 have no place on a log axis
  for (const char * tick : { ">5<", ">10<", ">20<", ">50<", ">100<", ">0.2<", ">1<", ">10<" })
  {
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  }
  EXPECT_EQ(svg.find(">1000<"), std::string::npos); // the axis ends near the data
  EXPECT_EQ(svg.find("://"), std::string::npos);
  EXPECT_NE(svg.find(">uni<"), std::string::npos); // the legend
  // Names are escaped.
  EXPECT_NE(tfad::SvgLinePlot({ "a < b & c", "x", "y" }, {}).find("a &lt; b &amp; c"), std::string::npos);
}

TEST(SvgPlot, StackedBarsAreSharesOfTheirTotal)
{
  const std::string svg = tfad::SvgStackedBars("levels", { "L16", "rest" }, { { "run", { 1, 3 } } });
  // 150 px of labels, then 420 px of bar: a quarter and three quarters.
  EXPECT_NE(svg.find("x=\"150\" y=\"36\" width=\"105\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("x=\"255\" y=\"36\" width=\"315\""), std::string::npos) << svg;
}

TEST(SvgPlot, SeriesDifferInColourMarkerAndDash)
{
  std::vector<tfad::PlotSeries> series;
  for (const char * name : { "hq", "fast", "rece" })
  {
    series.push_back({ name, { P(4, 1), P(8, 2) }, {} });
  }
  const std::string svg = tfad::SvgLinePlot({ "t", "x", "y" }, series);
  // Okabe-Ito black, orange, sky blue; a circle, a square and a triangle; solid, dashed, dotted.
  for (const char * colour : { "#000000", "#E69F00", "#56B4E9" })
  {
    EXPECT_EQ(Count(svg, "fill=\"" + std::string(colour) + "\""), 3u) << colour; // two points and the legend's
  }
  EXPECT_EQ(Count(svg, "<circle class=\"point\""), 2u);
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"7,3\""), 2u); // the line and its legend
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"2,3\""), 2u);
  // The markers come after every line: a single point is never hidden under another curve.
  EXPECT_LT(svg.rfind("<polyline"), svg.find("class=\"point\""));
}

TEST(SvgPlot, RangesAndLabels)
{
  tfad::PlotPoint p;
  p.x = 100, p.y = 2, p.xLow = 90, p.xHigh = 130, p.label = "15:1";
  tfad::PlotPoint q;
  q.x = 50, q.y = 1, q.yLow = 0.5, q.yHigh = 1.5;
  const std::string svg = tfad::SvgLinePlot({ "t", "ms", "y" }, { { "hq", { p, q }, {} } });
  EXPECT_EQ(Count(svg, "class=\"range\""), 2u);
  EXPECT_NE(svg.find(">15:1</text>"), std::string::npos);
}

TEST(SvgPlot, TickTextWritesWholeNumbersPlainly)
{
  EXPECT_EQ(tfad::TickText(10000), "10000");
  EXPECT_EQ(tfad::TickText(2e6), "2000000");
  EXPECT_EQ(tfad::TickText(0.05), "0.05");
  EXPECT_EQ(tfad::TickText(2.5), "2.5");
  EXPECT_EQ(tfad::TickText(0), "0");
}

TEST(SvgPlot, ZerosOnALogAxisHaveARowOfTheirOwnBelowABreak)
{
  // The full render's ΔE is 0: it is drawn, on a row marked 0 under the lowest decade.
  const std::string svg =
    tfad::SvgLinePlot({ "t", "ms", "ΔE", true, true },
                      { { "full", { P(1000, 0) }, { "", 0, "", false } }, { "hq", { P(300, 0.1), P(200, 1) }, { "", 0, "", false } } });
  EXPECT_EQ(Count(svg, "class=\"point\""), 3u);
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);
  // The zero's marker lies below every other point (larger y on the page).
  const auto y = [&](std::size_t nth) {
    std::size_t at = 0;
    for (std::size_t k = 0; k <= nth; ++k)
    {
      at = svg.find("class=\"point\"", at + 1);
    }
    const std::size_t cy = svg.find("cy=\"", at);
    return std::stod(svg.substr(cy + 4));
  };
  EXPECT_GT(y(0), y(1));
  EXPECT_GT(y(0), y(2));
}

TEST(SvgPlot, TicksSayTheirUnit)
{
  EXPECT_EQ(tfad::TickText(500000, tfad::AxisUnit::Bytes), "500 kB");
  EXPECT_EQ(tfad::TickText(2e6, tfad::AxisUnit::Bytes), "2 MB");
  EXPECT_EQ(tfad::TickText(1.5e9, tfad::AxisUnit::Bytes), "1.5 GB");
  EXPECT_EQ(tfad::TickText(20, tfad::AxisUnit::Milliseconds), "20 ms");
  EXPECT_EQ(tfad::TickText(2000, tfad::AxisUnit::Milliseconds), "2 s");
  EXPECT_EQ(tfad::TickText(0.5, tfad::AxisUnit::Milliseconds), "0.5 ms");
  tfad::PlotAxes axes{ "t", "bytes", "y", true, true };
  axes.xUnit = tfad::AxisUnit::Bytes;
  const std::string svg = tfad::SvgLinePlot(axes, { { "hq", { P(2e5, 1), P(3e7, 2) }, {} } });
  EXPECT_NE(svg.find(">1 MB</text>"), std::string::npos) << svg;
  EXPECT_EQ(svg.find(">1000000</text>"), std::string::npos);
}

TEST(SvgPlot, AStyleKeepsASchemeInOneColourAndMarkerWhereverItIsDrawn)
{
  const tfad::SeriesStyle fast{ "#E69F00", 1, "-", false }, variant{ "#E69F00", 1, "6,3", true };
  const std::string svg = tfad::SvgLinePlot({ "t", "x", "y" }, { { "a", { P(1, 1) }, variant }, { "b", { P(2, 2) }, fast } });
  // Both squares (paths), in one colour; the variant hollow and dashed, the other solid and filled.
  EXPECT_EQ(Count(svg, "<circle"), 0u);
  EXPECT_EQ(Count(svg, "fill=\"#fff\" stroke=\"#E69F00\""), 2u); // its point and its legend key
  EXPECT_EQ(Count(svg, "fill=\"#E69F00\""), 2u);
  EXPECT_EQ(Count(svg, "stroke-dasharray=\"6,3\""), 2u);
}

TEST(SvgPlot, LabelsThatWouldOverlapAreMovedOrLeftOut)
{
  // Twenty labelled points crowded into a corner, as timings of equal cost are.
  std::vector<tfad::PlotPoint> points;
  for (int k = 0; k < 20; ++k)
  {
    points.push_back(P(100 + k, 1 + 0.01 * k, std::to_string(10 + k) + ":1"));
  }
  points.push_back(P(5000, 0.05, "far:1"));
  const std::string svg = tfad::SvgLinePlot({ "t", "ms", "y", true, true }, { { "hq", points, {} } });
  struct Label
  {
    double x, y;
    std::size_t length;
  };
  std::vector<Label> labels;
  for (std::size_t at = svg.find("class=\"label\""); at != std::string::npos; at = svg.find("class=\"label\"", at + 1))
  {
    const std::size_t x = svg.find("x=\"", at) + 3, y = svg.find("y=\"", at) + 3, text = svg.find('>', at) + 1;
    labels.push_back({ std::stod(svg.substr(x)), std::stod(svg.substr(y)), svg.find('<', text) - text });
  }
  ASSERT_GE(labels.size(), 4u);   // room for several around the crowd
  EXPECT_LT(labels.size(), 21u);  // not for all of them
  EXPECT_NE(svg.find(">far:1<"), std::string::npos); // a point alone keeps its label
  // Boxes of 10 px sans-serif (at most 6 px a character, 10 px high) do not meet.
  for (std::size_t a = 0; a < labels.size(); ++a)
  {
    for (std::size_t b = a + 1; b < labels.size(); ++b)
    {
      const bool apartX = labels[a].x + 6.0 * double(labels[a].length) <= labels[b].x ||
                          labels[b].x + 6.0 * double(labels[b].length) <= labels[a].x;
      const bool apartY = std::abs(labels[a].y - labels[b].y) >= 10;
      EXPECT_TRUE(apartX || apartY) << a << " and " << b;
    }
  }
}
