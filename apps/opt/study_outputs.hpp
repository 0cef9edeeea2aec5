// torsion-opt, the results of one study in its folder: pareto.csv, summary.json, the front
// (Figure 3), std of the first search objective's signal against speed for the best design and
// the baseline (Figures 4–5) and its time history (Figure 6), each plot with its gnuplot script.
#pragma once

#include <string>

#include "study_run.hpp"

namespace torsion::opt {

// Writes every result of `r`, and fills its Figures 4–6 data for the comparison.
void WriteStudyOutputs(StudyResult& r, const OptOptions& options);

// " lc rgb '<colour>'" from the model's study.report.colour, or "" (gnuplot's palette).
std::string PlotColour(const Model& model);

// The Figure 6 sampling step [s].
inline constexpr double kTimeStep = 5e-4;

}  // namespace torsion::opt
