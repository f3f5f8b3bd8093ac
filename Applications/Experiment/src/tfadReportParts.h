#ifndef tfadReportParts_h
#define tfadReportParts_h
// The report's shared vocabulary: how it writes numbers, names and draws the schemes (not installed).

#include "tfadExperiment.h"
#include "tfadSvgPlot.h"

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace tfad::report
{
std::string Fixed(double value, int precision);
/** DurationText of a time in milliseconds: "8.1 ms", "362 ms", "2.74 s". */
std::string Duration(double milliseconds);
/** "15:1", "2.1:1". */
std::string RatioText(double ratio);

/** The series a run belongs to: its scheme, and " no occlusion" for HQ and Fast rerun without it. */
std::string SeriesKey(const RunRecord & run, bool occlusionApplies);
/** The schemes of the headline figure, in the order of their legend: full first. */
const std::vector<std::string> & HeadlineSchemes();
/** The headline schemes but full, which reads everything and has no curve. */
std::vector<std::string> SelectionSchemes();
/** Each variant (levels only, no occlusion, exact meta-data, on WQ1) beside the scheme it varies. */
const std::vector<std::pair<std::string, std::string>> & Variants();
/** "HQ, levels only" for "hq-levels". */
std::string DisplayName(const std::string & seriesKey);
/** One colour and one marker per scheme in every figure; a variant hollow and dashed in its scheme's colour. */
SeriesStyle StyleOf(const std::string & seriesKey);

using PointOf = std::function<PlotPoint(const RunRecord &)>;
/** The series named by `keys`, in that order, each with the runs that belong to it; empty ones left out. */
std::vector<PlotSeries> SeriesOf(const ExperimentResult & result, const std::vector<std::string> & keys, const PointOf & point);

PlotPoint At(double x, double y, std::string label = "");
/** A point at a timing's median with its min-max bar along x. */
PlotPoint AtTime(const Timing & time, double y, std::string label);
/** Time to image (select + decode + render) against ΔE_RMS, labelled with the ratio. */
PlotPoint TimeToImage(const RunRecord & run);
/** A table cell: the median with its range, marked when the spread is large. */
std::string TimingCell(const Timing & timing);

/** Rendering from the reduced data, LOD distributions, the renderer sweep, the images and every run. */
void WriteReportSections(std::ostream & html, const ExperimentResult & result);
} // namespace tfad::report

#endif
