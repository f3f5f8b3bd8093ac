#include "tfadReportParts.h"

#include "tfadReadableText.h"

#include <iomanip>
#include <map>
#include <sstream>

namespace tfad::report
{
std::string
Fixed(double value, int precision)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << value;
  return text.str();
}

std::string
Duration(double milliseconds)
{
  return DurationText(milliseconds / 1000);
}

std::string
RatioText(double ratio)
{
  return Fixed(ratio, ratio < 10 ? 1 : 0) + ":1";
}

/** The series a run belongs to: its scheme, and " no occlusion" for HQ and Fast rerun without it. */
std::string
SeriesKey(const RunRecord & run, bool occlusionApplies)
{
  std::string name = run.scheme;
  if (occlusionApplies && (run.scheme == "hq" || run.scheme == "fast") && !run.occlusion)
  {
    name += " no occlusion";
  }
  return name;
}

const std::vector<std::string> &
HeadlineSchemes()
{
  static const std::vector<std::string> schemes{ "full", "virtually-lossless", "hq", "fast", "rece", "uni", "wq" };
  return schemes;
}

const std::vector<std::pair<std::string, std::string>> &
Variants()
{
  static const std::vector<std::pair<std::string, std::string>> variants{
    { "hq-levels", "hq" },     { "hq no occlusion", "hq" },     { "hq+wq", "hq" },
    { "fast-levels", "fast" }, { "fast no occlusion", "fast" }, { "fast-exact", "fast" },
    { "rece-levels", "rece" }, { "virtually-lossless-levels", "virtually-lossless" }
  };
  return variants;
}

std::string
DisplayName(const std::string & key)
{
  static const std::map<std::string, std::string> names{
    { "full", "full (lossless)" },      { "virtually-lossless", "virtually lossless" },
    { "hq", "HQ" },                     { "fast", "Fast" },
    { "rece", "RecE" },                 { "uni", "Uni" },
    { "wq", "WQ" },                     { "hq-levels", "HQ, levels only" },
    { "hq no occlusion", "HQ, no occlusion" }, { "hq+wq", "HQ on WQ1" },
    { "fast-levels", "Fast, levels only" },    { "fast no occlusion", "Fast, no occlusion" },
    { "fast-exact", "Fast, exact meta-data" }, { "rece-levels", "RecE, levels only" },
    { "virtually-lossless-levels", "virtually lossless, levels only" }
  };
  const auto found = names.find(key);
  return found == names.end() ? key : found->second;
}

/** One colour and one marker per scheme in every figure; a variant hollow and dashed in its scheme's colour. */
SeriesStyle
StyleOf(const std::string & key)
{
  static const std::map<std::string, SeriesStyle> styles{
    { "full", { "#000000", 6, "-", false } }, { "virtually-lossless", { "#CC79A7", 3, "-", false } },
    { "hq", { "#0072B2", 0, "-", false } },   { "fast", { "#E69F00", 1, "-", false } },
    { "rece", { "#009E73", 2, "-", false } }, { "uni", { "#555555", 5, "-", false } },
    { "wq", { "#D55E00", 4, "-", false } }
  };
  for (const auto & [variant, base] : Variants())
  {
    if (key == variant)
    {
      SeriesStyle style = styles.at(base);
      style.dash = "6,3";
      style.hollow = true;
      return style;
    }
  }
  const auto found = styles.find(key);
  return found == styles.end() ? SeriesStyle{} : found->second;
}

/** The series named by `keys`, in that order, each with the runs that belong to it. */
std::vector<PlotSeries>
SeriesOf(const ExperimentResult & result, const std::vector<std::string> & keys, const PointOf & point)
{
  std::vector<PlotSeries> series;
  for (const std::string & key : keys)
  {
    PlotSeries s{ DisplayName(key), {}, StyleOf(key) };
    for (const RunRecord & run : result.runs)
    {
      if (run.scheme != "render" && SeriesKey(run, result.occlusionApplies) == key)
      {
        s.points.push_back(point(run));
      }
    }
    if (!s.points.empty())
    {
      series.push_back(std::move(s));
    }
  }
  return series;
}

/** The headline schemes but full, which reads everything and has no curve. */
std::vector<std::string>
SelectionSchemes()
{
  return { HeadlineSchemes().begin() + 1, HeadlineSchemes().end() };
}

PlotPoint
At(double x, double y, std::string label)
{
  PlotPoint p;
  p.x = x;
  p.y = y;
  p.label = std::move(label);
  return p;
}

/** A point at a timing's median with its min-max bar along x. */
PlotPoint
AtTime(const Timing & time, double y, std::string label)
{
  PlotPoint p = At(time.median, y, std::move(label));
  p.xLow = time.min;
  p.xHigh = time.max;
  return p;
}

PlotPoint
TimeToImage(const RunRecord & r)
{
  return AtTime(r.total, r.deltaERms, RatioText(r.achievedRatio));
}

/** A median with its range, and a mark when the spread is large. */
std::string
TimingCell(const Timing & t)
{
  const bool large = t.Spread() > kLargeSpread;
  return std::string(large ? "<td class=\"spread\" title=\"spread " + Fixed(100 * t.Spread(), 0) + " %\">" : "<td>") +
         Duration(t.median) + " <small>(" + Duration(t.min) + "&ndash;" + Duration(t.max) + ")</small></td>";
}

} // namespace tfad::report
