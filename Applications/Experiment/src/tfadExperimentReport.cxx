#include "tfadExperimentReport.h"

#include "tfadAtomicFile.h"
#include "tfadReadableText.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace tfad
{
namespace
{
std::string
Optional(const std::optional<double> & value, int precision = 2)
{
  if (!value)
  {
    return "-";
  }
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << *value;
  return text.str();
}

std::optional<double>
Quotient(const std::optional<double> & a, const std::optional<double> & b)
{
  if (!a || !b || *b <= 0)
  {
    return std::nullopt;
  }
  return *a / *b;
}
} // namespace

std::vector<CurvePoint>
SchemeCurve(const ExperimentResult & result, const std::string & scheme, double RunRecord::*figure)
{
  std::vector<CurvePoint> curve;
  // The TF-driven schemes ran with occlusion when it applied, and again without for the gain.
  const std::string base = BaseScheme(scheme);
  const bool        withOcclusion =
    result.occlusionApplies && (base == "hq" || base == "fast" || base == "fast-exact" || base == "hq+wq");
  for (const RunRecord & run : result.runs)
  {
    const bool targeted = run.targetRatio > 0 && run.occlusion == withOcclusion;
    if (run.scheme == scheme && (targeted || scheme == "uni"))
    {
      curve.push_back({ run.achievedRatio, run.*figure });
    }
  }
  return curve;
}

std::vector<EqualDeltaERow>
CompareAtEqualDeltaE(const ExperimentResult & result, const std::vector<double> & levels)
{
  const auto hq = SchemeCurve(result, "hq"), fast = SchemeCurve(result, "fast"), rece = SchemeCurve(result, "rece"),
             uni = SchemeCurve(result, "uni"), hqLevels = SchemeCurve(result, "hq-levels"),
             receLevels = SchemeCurve(result, "rece-levels");
  const auto row = [&](double level, bool atUniform) {
    EqualDeltaERow r;
    r.deltaE = level;
    r.atUniform = atUniform;
    r.hq = RatioAtDeltaE(hq, level);
    r.fast = RatioAtDeltaE(fast, level);
    r.rece = RatioAtDeltaE(rece, level);
    r.uni = RatioAtDeltaE(uni, level);
    r.hqLevels = RatioAtDeltaE(hqLevels, level);
    r.receLevels = RatioAtDeltaE(receLevels, level);
    return r;
  };
  std::vector<EqualDeltaERow> rows;
  for (double level : levels)
  {
    rows.push_back(row(level, false));
  }
  if (uni.size() == 1)
  {
    rows.push_back(row(uni[0].deltaE, true));
  }
  return rows;
}

std::string
OcclusionGain::GainText() const
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(Gain() > -0.1 && Gain() < 0.1 ? 2 : 1) << 100 * std::abs(Gain()) << " % "
       << (Gain() >= 0 ? "lower" : "higher");
  return text.str();
}

std::vector<OcclusionGain>
OcclusionGains(const ExperimentResult & result)
{
  std::vector<OcclusionGain> gains;
  for (const RunRecord & on : result.runs)
  {
    if (!on.occlusion || !on.quantization.empty() || on.targetRatio <= 0)
    {
      continue;
    }
    for (const RunRecord & off : result.runs)
    {
      if (off.scheme == on.scheme && !off.occlusion && off.quantization.empty() && off.targetRatio == on.targetRatio)
      {
        gains.push_back({ on.scheme, on.targetRatio, on.deltaERms, off.deltaERms, on.achievedRatio, off.achievedRatio });
      }
    }
  }
  return gains;
}

namespace
{
/** A CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break. */
std::string
CsvField(const std::string & text)
{
  if (text.find_first_of(",\"\r\n") == std::string::npos)
  {
    return text;
  }
  std::string quoted = "\"";
  for (const char c : text)
  {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + '"';
}
} // namespace

void
WriteResultsCsv(const ExperimentResult & result, const std::string & path)
{
  AtomicFile    file(path);
  std::ofstream out(file.TemporaryPath());
  out << "dataset,label,scheme,occlusion,quantization,target_ratio,achieved_ratio,bytes_read,dE_rms,dE6,max_dE,"
         "volume_psnr_db,L16,L8,L4,L2,L1,discarded,reduced_precision,select_ms,decode_ms,render_ms,total_ms,total_ms_min,"
         "total_ms_max,rounds,threads,step_mm,"
         "pre_integration,resident_bytes,interblock_dE_rms,interblock_dE6,interblock_max_dE,interblock_render_ms,"
         "interblock_samples,interblock_samples_in_l16,interblock_fixed_dE_rms,interblock_fixed_dE6,interblock_fixed_max_dE,"
         "interblock_fixed_render_ms,interblock_fixed_samples,resident_decode_ms,from_blocks_ms,image,note\n";
  out << std::setprecision(10);
  for (const RunRecord & r : result.runs)
  {
    out << CsvField(result.name) << ',' << r.label << ',' << r.scheme << ',' << (r.occlusion ? "on" : "off") << ','
        << r.quantization << ',';
    if (r.targetRatio > 0)
    {
      out << r.targetRatio;
    }
    out << ',' << r.achievedRatio << ',' << r.bytesRead << ',' << r.deltaERms << ',' << r.deltaE6 << ','
        << r.maxDeltaE << ',' << (std::isfinite(r.volumePsnr) ? std::to_string(r.volumePsnr) : "inf");
    for (std::size_t count : r.distribution)
    {
      out << ',' << count;
    }
    out << ',' << r.reducedPrecision << ',' << r.select.median << ',' << r.decode.median << ',' << r.render.median << ','
        << r.total.median << ',' << r.total.min << ',' << r.total.max << ',' << r.total.rounds << ',' << result.threads << ',' << r.step << ',' << (r.preIntegration ? "on" : "off")
        << ',' << r.residentBytes;
    const auto multiresolution = [&](const RunRecord::MultiresolutionRender & m) {
      out << ',' << m.deltaERms << ',' << m.deltaE6 << ',' << m.maxDeltaE << ',' << m.render.median << ',' << m.samples;
    };
    multiresolution(r.interblockAdaptive);
    out << ',' << r.interblockAdaptive.samplesInL16; // counted with adaptive sampling only
    multiresolution(r.interblockFixed);
    out << ',' << r.residentDecode.median << ',' << r.fromBlocks.median;
    out << ',' << r.label << ".png," << CsvField(r.note) << '\n';
  }
  out.close();
  if (!out)
  {
    throw std::runtime_error(path + ": cannot write");
  }
  file.Commit();
}

void
PrintHeadline(const ExperimentResult & result, std::ostream & out)
{
  out << std::fixed << std::setprecision(2) << result.name << " " << result.size[0] << "x" << result.size[1] << "x"
      << result.size[2] << ", lossless " << result.losslessRatio << ":1; timings are medians of " << CountText(result.rounds, "round")
      << " on " << CountText(result.threads, "thread") << ", load average " << result.loadBefore[0] << " before, "
      << result.loadAfter[0] << " after\n";
  if (result.LargestSpread() > kLargeSpread)
  {
    out << "  warning: timings spread up to " << std::setprecision(0) << 100 * result.LargestSpread()
        << " % (max - min over the median): the machine was busy; compare times with care\n"
        << std::setprecision(2);
  }
  if (const RunRecord * vl = result.Find("virtually-lossless"))
  {
    out << "  virtually lossless: " << vl->achievedRatio << ":1 (" << vl->achievedRatio / result.losslessRatio
        << "x lossless), ΔE_RMS " << std::setprecision(3) << vl->deltaERms << std::setprecision(2) << ", ΔE6 "
        << 100 * vl->deltaE6 << " %\n";
  }
  for (const RunRecord & run : result.runs)
  {
    if ((run.scheme == "hq" || run.scheme == "fast") && run.targetRatio == result.panelRatio && run.occlusion == result.occlusionApplies)
    {
      const double full = 2e-6 * double(result.size[0] * result.size[1] * result.size[2]);
      out << "  " << run.label << " (" << run.achievedRatio << ":1) from its blocks at their levels: ΔE_RMS " << std::setprecision(3)
          << run.interblockAdaptive.deltaERms << " (expanded " << run.deltaERms << ")" << std::setprecision(2) << ", render "
          << run.interblockAdaptive.render.median << " ms adaptive, " << run.interblockFixed.render.median << " ms fixed (expanded "
          << run.render.median << " ms), resident " << 1e-6 * double(run.residentBytes) << " of " << full << " MB\n";
    }
  }
  out << "  ratio at equal ΔE_RMS HQ  Fast   RecE   Uni    HQ/RecE HQ/Uni Fast/HQ Fast/RecE | levels only: HQ/RecE\n";
  for (const EqualDeltaERow & row : CompareAtEqualDeltaE(result))
  {
    std::ostringstream level;
    level << std::fixed << std::setprecision(2) << row.deltaE << (row.atUniform ? " (Uni)" : "");
    out << "  " << std::left << std::setw(17) << level.str() << std::right << std::setw(7) << Optional(row.hq)
        << std::setw(7) << Optional(row.fast) << std::setw(7) << Optional(row.rece) << std::setw(7)
        << Optional(row.uni) << std::setw(8) << Optional(Quotient(row.hq, row.rece)) << std::setw(7)
        << Optional(Quotient(row.hq, row.uni)) << std::setw(8) << Optional(Quotient(row.fast, row.hq)) << std::setw(10)
        << Optional(Quotient(row.fast, row.rece)) << " | " << std::setw(19)
        << Optional(Quotient(row.hqLevels, row.receLevels)) << '\n';
  }
  for (const OcclusionGain & gain : OcclusionGains(result))
  {
    out << "  occlusion, " << gain.scheme << " at target " << gain.ratio << ":1 (achieved " << gain.achievedWith
        << " with, " << gain.achievedWithout << " without): ΔE_RMS " << gain.withOcclusion << " vs " << gain.without
        << " (" << gain.GainText() << ")\n";
  }
  double hqMs = 0, fastMs = 0;
  int    hqRuns = 0, fastRuns = 0;
  for (const RunRecord & run : result.runs)
  {
    if (run.scheme == "hq")
    {
      hqMs += run.select.median, ++hqRuns;
    }
    if (run.scheme == "fast")
    {
      fastMs += run.select.median, ++fastRuns;
    }
  }
  if (hqRuns > 0 && fastRuns > 0)
  {
    out << "  selection time: HQ " << hqMs / hqRuns << " ms, Fast " << fastMs / fastRuns << " ms (mean over their runs)\n";
  }
  out << std::defaultfloat << std::setprecision(6);
}

} // namespace tfad
