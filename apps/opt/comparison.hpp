// torsion-opt with several models: in DIR/comparison/<scenario>/ all fronts in one plot
// (Figure 3), the minimum-F1 design of each model (table.md, table.csv, like Tables 1–2) and
// Figures 4–6 for all of them.
#pragma once

#include <string>
#include <vector>

#include "study_run.hpp"

namespace torsion::opt {

void WriteComparison(const std::vector<StudyResult>& results, const std::string& dir,
                     const std::string& scenario);

}  // namespace torsion::opt
