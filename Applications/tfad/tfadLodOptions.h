#ifndef tfadLodOptions_h
#define tfadLodOptions_h

#include "tfadLodSelector.h"

#include <CLI/App.hpp>
#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace tfad::cli
{
/** The LOD-selection flags shared by `tfad render` (for .tfad input) and `tfad select`. */
class LodOptions
{
public:
  void Add(CLI::App & command);
  /** The flags given on the command line, over `lod` (a scene's, or the defaults). */
  void Override(LodSettings & lod, const CLI::App & command) const;
  /** The LOD flags given on the command line ("--scheme, --ratio"), empty if none. */
  std::string Given(const CLI::App & command) const;

private:
  LodSettings m_Given; ///< scheme and occlusion parsed from the names below when given
  std::string m_Scheme = LodSchemeName(LodSettings{}.scheme);
  std::string m_Occlusion = OcclusionModeName(LodSettings{}.occlusion);
  bool        m_NoPrecisionLayers = false;
};

/** The LOD distribution (as the paper's table 4), bytes, achieved ratio and stage times. */
void PrintSelection(std::ostream & out, const SelectionOutcome & outcome, const LodSettings & lod, std::size_t blocks);
/** The same as JSON (docs/JsonOutput.md, "tfad-select/1"). */
nlohmann::ordered_json SelectionJson(const SelectionOutcome & outcome, const LodSettings & lod, std::size_t blocks);

} // namespace tfad::cli

#endif
