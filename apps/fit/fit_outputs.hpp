// What torsion-fit writes and prints of a calibration: fit.json (the estimates, their standard
// errors, intervals and correlations, the starts), fit.csv (every measured point against the
// fitted and the starting model), fitted.yaml (the model with the estimates as nominal), a plot
// per signal and order and one of the residuals.
#pragma once

#include <string>

#include "fit_record.hpp"

namespace torsion::fit {

// Every file into `dir`; fitted.yaml's relative references rebased there.
void WriteFitFiles(const FitRun& run, const std::string& dir);
// The table of estimates on stdout; the unidentified combination, a start that did not
// converge, estimates on their bounds as warnings on stderr.
void PrintFit(const FitRun& run);

}  // namespace torsion::fit
