#ifndef tfadPaperTables_h
#define tfadPaperTables_h

#include "tfadExperiment.h"

#include <ostream>

namespace tfad
{
/** The experiment settings of the paper's data sets (heart: table 1; chest: tables 2 and 4; abdomen: 2 and 3). */
ExperimentSettings PaperSettings(const std::string & phantom, const TransferFunction & tf);

/** The real CT series `--paper` adds (../shared/data/dcm_qa_ct), and their settings: every
 *  scheme with and without precision layers, WQ, at 8 to 60:1. */
const std::vector<std::string> & RealCtSeries();
ExperimentSettings               RealCtSettings(const std::string & series, const TransferFunction & tf);

/** \brief Tables in the shape of the paper's tables 1-4, ours beside the paper's figures.
 *
 * Table 1 compares HQ with WQ at the ratios the WQ files reach (HQ interpolated on its
 * curve), tables 2 and 3 at the paper's ΔE_RMS levels and ratios, table 4 at 10:1 and 35:1.
 */
void PrintPaperTables(const ExperimentResult & heart, const ExperimentResult & chest, const ExperimentResult & abdomen,
                      std::ostream & out);

} // namespace tfad

#endif
