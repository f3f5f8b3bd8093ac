#ifndef tfadLodOptions_h
#define tfadLodOptions_h

#include "tfadLodSelector.h"

#include <CLI/App.hpp>

#include <ostream>
#include <string>

namespace tfad::cli
{
/** The LOD-selection flags shared by `tfad render` (for .tfad input) and `tfad select`. */
struct LodOptions
{
  std::string scheme = "fast";
  double      ratio = 15;
  std::string occlusion = "auto";
  double      cAlpha = 1.3;
  double      cN = 0.5;

  void             Add(CLI::App & command);
  SelectionRequest Request(const TransferFunction & tf, double renderStep, unsigned threads) const;
};

/** The LOD distribution (as the paper's table 4), bytes, achieved ratio and stage times. */
void PrintSelection(std::ostream & out, const SelectionOutcome & outcome, const SelectionRequest & request,
                    std::size_t blocks);

} // namespace tfad::cli

#endif
