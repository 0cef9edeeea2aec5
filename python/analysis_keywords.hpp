// What every Python call that analyses a model takes as keywords — scenario, set, protocol,
// duration, speeds, solver, tolerance — parsed, then resolved by the library's ResolveAnalysis
// as torsion-sim's flags are: the same checks, the same ModelError texts (the keyword as key).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "torsion/analysis.hpp"

namespace torsion::python {

struct AnalysisKeywords {
  std::optional<std::string> scenario;  // none: the model's first
  std::map<std::string, double> set;    // like --set NAME=VALUE
  std::optional<std::string> protocol;  // "transient" | "steady"
  std::optional<double> duration;
  std::optional<std::tuple<double, double, int>> speeds;  // (from, to, points)
  std::string solver = "auto";
  double tolerance = SolverOptions().integrator_tolerance;
};

// Applies the keywords to the model. Throws ModelError on bad values.
Analysis Resolve(std::shared_ptr<const Model> model, const AnalysisKeywords& keywords);

}  // namespace torsion::python
