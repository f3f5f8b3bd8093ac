#include "tfadLodOptions.h"

#include "tfadCommands.h"

#include <CLI/CLI.hpp>

#include <iomanip>

namespace tfad::cli
{
void
LodOptions::Add(CLI::App & command)
{
  command.add_option("--scheme", m_Scheme, "full, virtually-lossless, hq, fast, rece or uni")
    ->check(CLI::IsMember(LodSchemeNames()))
    ->capture_default_str();
  command.add_option("--ratio", m_Given.ratio, "Target de facto ratio against 12 bits per voxel")
    ->check(CLI::Range(1.0, 1e6))
    ->capture_default_str();
  command.add_option("--occlusion", m_Occlusion, "auto (on when the TF reaches opacity 0.25 per mm), on or off")
    ->check(CLI::IsMember(OcclusionModeNames()))
    ->capture_default_str();
  command.add_flag("--no-precision-layers", m_NoPrecisionLayers,
                   "Read L8 and L16 exact only (the paper's levels), not at a lower precision");
  command.add_option("--c-alpha", m_Given.occlusionParameters.cAlpha, "Fast's occlusion constant c_alpha (eq. 7)")
    ->check(PositiveNumber())
    ->capture_default_str();
  command.add_option("--c-n", m_Given.occlusionParameters.cN, "Fast's occlusion constant c_n (eq. 7)")
    ->check(PositiveNumber())
    ->capture_default_str();
  command.add_option("--light-exponent", m_Given.occlusionParameters.lightExponent,
                     "HQ's occlusion: the exponent of the decoded voxels' light")
    ->check(PositiveNumber())
    ->capture_default_str();
}

void
LodOptions::Override(LodSettings & lod, const CLI::App & command) const
{
  const auto given = [&](const char * option) { return command.get_option(option)->count() > 0; };
  if (given("--scheme"))
    lod.scheme = ParseLodScheme(m_Scheme);
  if (given("--ratio"))
    lod.ratio = m_Given.ratio;
  if (given("--occlusion"))
    lod.occlusion = ParseOcclusionMode(m_Occlusion);
  if (m_NoPrecisionLayers)
    lod.precisionLayers = false;
  if (given("--c-alpha"))
    lod.occlusionParameters.cAlpha = m_Given.occlusionParameters.cAlpha;
  if (given("--c-n"))
    lod.occlusionParameters.cN = m_Given.occlusionParameters.cN;
  if (given("--light-exponent"))
    lod.occlusionParameters.lightExponent = m_Given.occlusionParameters.lightExponent;
}

std::string
LodOptions::Given(const CLI::App & command) const
{
  std::string given;
  for (const char * option : { "--scheme", "--ratio", "--occlusion", "--no-precision-layers", "--c-alpha", "--c-n", "--light-exponent" })
  {
    if (command.get_option(option)->count() > 0)
    {
      given += (given.empty() ? "" : ", ") + std::string(option);
    }
  }
  return given;
}

void
PrintSelection(std::ostream & out, const SelectionOutcome & o, const LodSettings & lod, std::size_t blocks)
{
  const LevelCounts & d = o.selection.distribution;
  out << std::fixed << std::setprecision(2) << "scheme " << LodSchemeName(lod.scheme);
  if (TakesTargetRatio(lod.scheme))
  {
    out << ", target ratio " << lod.ratio;
  }
  out << ", occlusion " << (o.occlusionUsed ? "on" : "off") << '\n' << "  blocks   ";
  for (const Level level : kLevelsFinestFirst)
  {
    out << (level == Level::L16 ? " " : ", ") << LevelName(level) << ' ' << d[level];
  }
  out << " (of " << blocks << "; " << o.selection.ReducedPrecisionCount() << " of them at L8 or L16 below exact precision)\n"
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

nlohmann::ordered_json
SelectionJson(const SelectionOutcome & o, const LodSettings & lod, std::size_t blocks)
{
  nlohmann::ordered_json levels = nlohmann::ordered_json::object();
  for (const Level level : kLevelsFinestFirst)
  {
    levels[LevelName(level)] = o.selection.distribution[level];
  }
  return { { "schema", "tfad-select/1" },
           { "scheme", LodSchemeName(lod.scheme) },
           { "targetRatio", TakesTargetRatio(lod.scheme) ? nlohmann::ordered_json(lod.ratio) : nlohmann::ordered_json() },
           { "occlusion", o.occlusionUsed },
           { "precisionLayers", lod.precisionLayers },
           { "blocks", { { "total", blocks }, { "levels", levels }, { "reducedPrecision", o.selection.ReducedPrecisionCount() } } },
           { "bytes", { { "total", o.bytes }, { "blockData", o.selection.dataBytes } } },
           { "achievedRatio", o.achievedRatio },
           { "milliseconds", { { "significance", o.significanceMs }, { "occlusion", o.occlusionMs }, { "queue", o.queueMs } } },
           { "note", o.note } };
}

} // namespace tfad::cli
