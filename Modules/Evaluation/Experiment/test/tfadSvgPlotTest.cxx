#include "tfadSvgPlot.h"

#include <gtest/gtest.h>

namespace
{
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
  const std::vector<tfad::PlotSeries> series{ { "hq", { { 4, 0.15 }, { 15, 0.85 }, { 120, 30.3 } } },
                                              { "uni", { { 12.9, 7.8 }, { 0, 1.0 }, { 20, 0.0 } } } };
  const std::string svg = tfad::SvgLinePlot({ "ΔE", "ratio", "ΔE_RMS", true, true }, series);
  EXPECT_EQ(Count(svg, "class=\"point\""), 4u); // ratio 0 and ΔE 0 have no place on log axes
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
    series.push_back({ name, { { 4, 1 }, { 8, 2 } } });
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
  const std::string svg = tfad::SvgLinePlot({ "t", "ms", "y" }, { { "hq", { p, q } } });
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
