#include "tfadLodOptions.h"

#include <CLI/CLI.hpp>

#include <iomanip>

namespace tfad::cli
{
void
LodOptions::Add(CLI::App & command)
{
  command.add_option("--scheme", values.scheme, "full, virtually-lossless, hq, fast, rece or uni")
    ->check(CLI::IsMember({ "full", "virtually-lossless", "hq", "fast", "rece", "uni" }));
  command.add_option("--ratio", values.ratio, "Target de facto ratio against 12 bits per voxel")->check(CLI::Range(1.0, 1e6));
  command.add_option("--occlusion", values.occlusion, "auto (on when the TF reaches opacity 0.25 per mm), on or off")
    ->check(CLI::IsMember({ "auto", "on", "off" }));
  command.add_option("--c-alpha", values.cAlpha, "Occlusion constant c_alpha (eq. 7)")->check(CLI::PositiveNumber);
  command.add_option("--c-n", values.cN, "Occlusion constant c_n (eq. 7)")->check(CLI::PositiveNumber);
}

void
LodOptions::Override(SceneLod & lod, const CLI::App & command) const
{
  const auto given = [&](const char * option) { return command.get_option(option)->count() > 0; };
  if (given("--scheme"))
    lod.scheme = values.scheme;
  if (given("--ratio"))
    lod.ratio = values.ratio;
  if (given("--occlusion"))
    lod.occlusion = values.occlusion;
  if (given("--c-alpha"))
    lod.cAlpha = values.cAlpha;
  if (given("--c-n"))
    lod.cN = values.cN;
}

SelectionRequest
MakeSelectionRequest(const SceneLod & lod, const TransferFunction & tf, double renderStep, unsigned threads)
{
  SelectionRequest request;
  request.scheme = ParseLodScheme(lod.scheme);
  request.ratio = lod.ratio;
  request.transferFunction = tf;
  request.occlusion = ParseOcclusionMode(lod.occlusion);
  request.occlusionParameters = { lod.cAlpha, lod.cN };
  request.renderStep = renderStep;
  request.threads = threads;
  return request;
}

void
PrintSelection(std::ostream & out, const SelectionOutcome & o, const SelectionRequest & request, std::size_t blocks)
{
  const auto & d = o.selection.distribution;
  out << std::fixed << std::setprecision(2) << "scheme " << LodSchemeName(request.scheme) << ", target ratio "
      << request.ratio << ", occlusion " << (o.occlusionUsed ? "on" : "off") << '\n'
      << "  blocks    L16 " << d[0] << ", L8 " << d[1] << ", L4 " << d[2] << ", L2 " << d[3] << ", L1 " << d[4]
      << ", discarded " << d[5] << " (of " << blocks << ")\n"
      << "  bytes     " << o.bytes << " (block data " << o.selection.dataBytes << ")\n"
      << "  ratio     " << o.achievedRatio << ":1 against 12 bits per voxel\n"
      << "  stages    significance " << o.significanceMs << " ms, occlusion " << o.occlusionMs << " ms, queue "
      << o.queueMs << " ms\n";
  if (!o.note.empty())
  {
    out << "  note: " << o.note << '\n';
  }
  out << std::defaultfloat << std::setprecision(6);
}

} // namespace tfad::cli
