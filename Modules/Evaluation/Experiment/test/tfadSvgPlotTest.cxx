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
  const std::string svg = tfad::SvgLinePlot({ "dE", "ratio", "dE_RMS", true, true }, series);
  EXPECT_EQ(Count(svg, "<circle"), 4u); // ratio 0 and dE 0 have no place on log axes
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
