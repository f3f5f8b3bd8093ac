#ifndef tfadExperimentReport_h
#define tfadExperimentReport_h

#include "tfadEqualDeltaE.h"
#include "tfadExperiment.h"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace tfad
{
/** \brief A figure (ΔE_RMS unless said) of a scheme's runs as a curve over the achieved ratio.
 *
 * The targeted runs of the scheme (HQ, Fast and WQ1 + HQ as they ran: with occlusion if it
 * applied), or Uni's single run.
 */
std::vector<CurvePoint> SchemeCurve(const ExperimentResult & result, const std::string & scheme,
                                    double RunRecord::*figure = &RunRecord::deltaERms);

/** The ratio each scheme reaches at one ΔE_RMS level (interpolated on its curve). */
struct EqualDeltaERow
{
  double                deltaE = 0;
  bool                  atUniform = false; ///< the level is Uni's own ΔE_RMS (Uni is a single point)
  std::optional<double> hq, fast, rece, uni;
  std::optional<double> hqLevels, receLevels; ///< the same schemes on the paper's levels alone
};

/** Rows at `levels` (the paper's: about 0.5, 1, 2, 4) and, when Uni ran, at Uni's ΔE_RMS. */
std::vector<EqualDeltaERow> CompareAtEqualDeltaE(const ExperimentResult & result,
                                                 const std::vector<double> & levels = { 0.5, 1, 2, 4 });

/** ΔE_RMS with and without occlusion at one target ratio (and the ratios each run achieved). */
struct OcclusionGain
{
  std::string scheme;
  double      ratio = 0;
  double      withOcclusion = 0, without = 0;
  double      achievedWith = 0, achievedWithout = 0;
  double      Gain() const { return without > 0 ? 1 - withOcclusion / without : 0; }
  /** "27.1 % lower", or "1.06 % higher" when occlusion made it worse. */
  std::string GainText() const;
};
std::vector<OcclusionGain> OcclusionGains(const ExperimentResult & result);

/** One row per run, every measured figure (atomically). */
void WriteResultsCsv(const ExperimentResult & result, const std::string & path);

/** The report: tables, SVG plots and image panels in one HTML file; images referenced beside it. */
void WriteReportHtml(const ExperimentResult & result, const std::string & path);

/** The headline: virtually lossless, the equal-ΔE factors, the occlusion gain, selection times. */
void PrintHeadline(const ExperimentResult & result, std::ostream & out);

} // namespace tfad

#endif
