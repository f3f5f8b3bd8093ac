#include "tfadPaperTables.h"
#include "tfadReadableText.h"

#include "tfadExperimentReport.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace tfad
{
namespace
{
std::string
Cell(const std::optional<double> & value, int precision, double scale = 1)
{
  std::ostringstream text;
  if (value)
  {
    text << std::fixed << std::setprecision(precision) << scale * *value;
  }
  else
  {
    text << "-";
  }
  return text.str();
}

/** \brief A curve's figure at `ratio`, interpolated.
 *
 * Below the curve's lowest ratio a scheme can do no worse than there (everything it
 * selects is already read), so the figure there is a bound: `bound` ("<=" or ">=") before it.
 */
std::string
AtRatio(const std::vector<CurvePoint> & curve, double ratio, int precision, const char * bound, double scale = 1)
{
  if (const auto value = DeltaEAtRatio(curve, ratio))
  {
    return Cell(value, precision, scale);
  }
  const auto lowest = std::min_element(curve.begin(), curve.end(),
                                       [](const CurvePoint & a, const CurvePoint & b) { return a.ratio < b.ratio; });
  if (lowest == curve.end() || ratio > lowest->ratio)
  {
    return "-";
  }
  return bound + Cell(lowest->deltaE, precision, scale);
}

void
TableOne(const ExperimentResult & heart, std::ostream & out)
{
  struct Paper
  {
    double ratio, hqE, hq6, hqPsnr, wqE, wq6, wqPsnr;
  };
  const Paper paper[] = { { 5.73, 0.06, 0.02, 25.1, 0.63, 2.15, 63.9 },
                          { 15.6, 2.72, 4.88, 24.7, 2.36, 17.1, 52.1 },
                          { 28.2, 4.20, 12.9, 24.6, 4.32, 34.0, 46.4 } };
  out << "Table 1 (heart): HQ against WQ at the ratios WQ reaches (HQ interpolated on its curve; <= below its\n"
         "  lowest ratio, where HQ already reads everything significant)\n"
      << "  setting        ours: ratio  HQ ΔE  HQ ΔE6  HQ PSNR  WQ ΔE  WQ ΔE6  WQ PSNR | paper: ratio  HQ ΔE  HQ ΔE6  WQ ΔE  WQ ΔE6\n";
  const auto hqE = SchemeCurve(heart, "hq", &RunRecord::deltaERms), hq6 = SchemeCurve(heart, "hq", &RunRecord::deltaE6),
             hqP = SchemeCurve(heart, "hq", &RunRecord::volumePsnr);
  for (std::size_t k = 0; k < 3; ++k)
  {
    const RunRecord * wq = heart.Find("wq" + std::to_string(k + 1));
    if (!wq)
    {
      continue;
    }
    const double r = wq->achievedRatio;
    out << "  WQ" << k + 1 << " " << std::left << std::setw(12) << wq->quantization << std::right << std::setw(9)
        << Cell(r, 2) << std::setw(7) << AtRatio(hqE, r, 2, "<=") << std::setw(7) << AtRatio(hq6, r, 2, "<=", 100)
        << "%" << std::setw(8) << AtRatio(hqP, r, 1, ">=") << std::setw(8)
        << Cell(wq->deltaERms, 2) << std::setw(7) << Cell(wq->deltaE6, 2, 100) << "%" << std::setw(8)
        << Cell(wq->volumePsnr, 1) << " | " << std::setw(11) << paper[k].ratio << std::setw(7) << paper[k].hqE
        << std::setw(7) << paper[k].hq6 << "%" << std::setw(7) << paper[k].wqE << std::setw(7) << paper[k].wq6
        << "%\n";
  }
  if (const RunRecord * wq3 = heart.Find("wq3"))
  {
    const auto combined = SchemeCurve(heart, "hq+wq", &RunRecord::deltaERms);
    const auto combined6 = SchemeCurve(heart, "hq+wq", &RunRecord::deltaE6);
    out << "  WQ1 + HQ at " << Cell(wq3->achievedRatio, 2) << ":1: ΔE " << AtRatio(combined, wq3->achievedRatio, 2, "<=")
        << ", ΔE6 " << AtRatio(combined6, wq3->achievedRatio, 2, "<=", 100) << "% | paper at 28.2:1: 3.65, 14.7%\n";
  }
}

void
TableTwo(const ExperimentResult & result, const std::vector<std::array<double, 5>> & paper, double paperVl,
         double paperVlE, std::ostream & out)
{
  const RunRecord * vl = result.Find("virtually-lossless");
  out << "Table 2 (" << result.name << "): ratio at equal ΔE_RMS\n";
  if (vl)
  {
    out << "  virtually lossless: ours " << Cell(vl->achievedRatio, 2) << ":1 at ΔE " << Cell(vl->deltaERms, 2) << " ("
        << Cell(vl->achievedRatio / result.losslessRatio, 2) << "x lossless " << Cell(result.losslessRatio, 2)
        << ":1) | paper " << paperVl << ":1 at ΔE " << paperVlE << '\n';
  }
  out << "  ΔE_RMS   ours: HQ    Fast   RecE    Uni | paper: HQ   Fast   RecE    Uni\n";
  std::vector<double> levels;
  for (const auto & row : paper)
  {
    levels.push_back(row[0]);
  }
  const auto rows = CompareAtEqualDeltaE(result, levels);
  for (std::size_t k = 0; k < rows.size(); ++k)
  {
    const EqualDeltaERow & r = rows[k];
    out << "  " << std::left << std::setw(6) << Cell(r.deltaE, 2) << (r.atUniform ? "U" : " ") << std::right
        << std::setw(8) << Cell(r.hq, 1) << std::setw(7) << Cell(r.fast, 1) << std::setw(7) << Cell(r.rece, 1)
        << std::setw(7) << Cell(r.uni, 1);
    if (k < paper.size())
    {
      out << " | " << std::setw(9) << paper[k][1] << std::setw(7) << paper[k][2] << std::setw(7) << paper[k][3]
          << std::setw(7) << (paper[k][4] > 0 ? Cell(paper[k][4], 1) : "-");
    }
    out << '\n';
  }
}

void
TableThree(const ExperimentResult & abdomen, std::ostream & out)
{
  out << "Table 3 (abdomen): HQ with and without occlusion\n  ratio   ours: occl  no occl  gain | paper: occl  no occl  gain\n";
  const double paper[][3] = { { 17.5, 0.52, 0.84 }, { 40.3, 2.03, 2.85 } };
  for (const OcclusionGain & gain : OcclusionGains(abdomen))
  {
    if (gain.scheme != "hq")
    {
      continue;
    }
    out << "  " << std::left << std::setw(6) << gain.ratio << std::right << std::setw(11) << Cell(gain.withOcclusion, 2)
        << std::setw(9) << Cell(gain.without, 2) << std::setw(5) << Cell(gain.Gain(), 0, 100) << "%";
    for (const auto & p : paper)
    {
      if (p[0] == gain.ratio)
      {
        out << " | " << std::setw(10) << p[1] << std::setw(9) << p[2] << std::setw(5) << Cell(1 - p[1] / p[2], 0, 100) << "%";
      }
    }
    out << '\n';
  }
}

void
TableFour(const ExperimentResult & chest, std::ostream & out)
{
  out << "Table 4 (chest): LOD distribution        L16    L8    L4    L2    L1  discarded\n";
  const std::size_t paper[][6] = { { 6451, 818, 29, 2, 1131, 24337 },  { 6349, 1580, 476, 0, 26, 24337 },
                                   { 945, 5464, 130, 12, 1880, 24337 }, { 1115, 3912, 2210, 0, 1194, 24337 } };
  std::size_t row = 0;
  for (const char * ratio : { "10", "35" })
  {
    for (const char * scheme : { "hq", "fast" })
    {
      const std::string label = std::string(scheme) + "-" + ratio;
      for (const auto & [who, counts] :
           { std::make_pair(std::string("ours"), chest.Find(label) ? chest.Find(label)->distribution : std::array<std::size_t, 6>{}),
             std::make_pair(std::string("paper"), std::array<std::size_t, 6>{ paper[row][0], paper[row][1], paper[row][2],
                                                                            paper[row][3], paper[row][4], paper[row][5] }) })
      {
        out << "  " << std::left << std::setw(5) << ratio << std::setw(5) << scheme << std::setw(26) << who << std::right;
        for (std::size_t c : counts)
        {
          out << std::setw(6) << c;
        }
        out << '\n';
      }
      ++row;
    }
  }
}
} // namespace

namespace
{
/** A data set's settings with the view every paper-setting run shares. */
ExperimentSettings
ViewedSettings(const std::string & name, const TransferFunction & tf)
{
  ExperimentSettings settings;
  settings.name = name;
  settings.transferFunction = tf;
  settings.camera.azimuth = 30;
  settings.camera.elevation = 15;
  settings.camera.zoom = 1.3;
  return settings;
}
} // namespace

ExperimentSettings
PaperSettings(const std::string & phantom, const TransferFunction & tf)
{
  ExperimentSettings settings = ViewedSettings(phantom, tf);
  if (phantom == "heart")
  {
    settings.schemes = { "hq", "wq", "hq+wq" };
    settings.ratios = { 5, 10, 15, 20, 30, 40 };
  }
  else if (phantom == "chest")
  {
    settings.schemes = { "hq", "fast", "rece", "uni" };
    settings.ratios = { 4, 6, 10, 15, 35, 70 };
  }
  else
  {
    settings.schemes = { "hq", "fast", "rece", "uni" };
    settings.ratios = { 4, 6, 8, 17.5, 40.3, 100 };
  }
  return settings;
}

const std::vector<std::string> &
RealCtSeries()
{
  static const std::vector<std::string> series{ "philips-s2010", "philips-tilt-s3010" };
  return series;
}

ExperimentSettings
RealCtSettings(const std::string & series, const TransferFunction & tf)
{
  ExperimentSettings settings = ViewedSettings(series, tf);
  settings.schemes = { "hq", "fast", "hq-levels", "fast-levels", "rece", "rece-levels", "uni", "wq" };
  settings.ratios = { 8, 15, 30, 60 };
  return settings;
}

void
PrintPaperTables(const ExperimentResult & heart, const ExperimentResult & chest, const ExperimentResult & abdomen,
                 std::ostream & out)
{
  TableOne(heart, out);
  out << '\n';
  TableTwo(chest, { { 0.55, 15.1, 13.4, 5.15, 0 }, { 1.02, 31.8, 18.7, 13.1, 0 }, { 1.35, 66.8, 25.4, 18.5, 15.5 } },
           7.71, 0.06, out);
  out << '\n';
  TableTwo(abdomen, { { 0.52, 17.5, 14.1, 5.29, 0 }, { 2.03, 40.3, 23.7, 10.6, 0 }, { 4.16, 128.4, 43.7, 34.4, 18.5 } },
           8.89, 0.16, out);
  out << '\n';
  TableThree(abdomen, out);
  out << '\n';
  TableFour(chest, out);
  if (const RunRecord * fast = chest.Find("fast-15"))
  {
    out << "\nFast selection, chest at 15:1 from a fresh session: ours " << Cell(fast->select.median, 1)
        << " ms (median of " << CountText(chest.rounds, "round") << ", " << CountText(chest.threads, "thread") << ") | paper 370 ms (2.4 GHz, 2004)\n";
  }
}

} // namespace tfad
