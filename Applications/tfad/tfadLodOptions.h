#ifndef tfadLodOptions_h
#define tfadLodOptions_h

#include "tfadLodSelector.h"
#include "tfadScene.h"

#include <CLI/App.hpp>

#include <ostream>
#include <string>

namespace tfad::cli
{
/** The LOD-selection flags shared by `tfad render` (for .tfad input) and `tfad select`. */
struct LodOptions
{
  SceneLod values;

  void Add(CLI::App & command);
  /** The flags given on the command line, over `lod` (a scene's). */
  void Override(SceneLod & lod, const CLI::App & command) const;
};

/** The selection request of LOD settings, for a TF and a render step. */
SelectionRequest MakeSelectionRequest(const SceneLod & lod, const TransferFunction & tf, double renderStep,
                                      unsigned threads);

/** The LOD distribution (as the paper's table 4), bytes, achieved ratio and stage times. */
void PrintSelection(std::ostream & out, const SelectionOutcome & outcome, const SelectionRequest & request,
                    std::size_t blocks);

} // namespace tfad::cli

#endif
