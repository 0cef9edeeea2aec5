// torsion-gsa, its results: the record (gsa_<method>.json), the tables (.csv and the transposed
// table the bar chart reads), the bar chart of the total indices (Figure 2) and the report on
// stdout.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app_support.hpp"
#include "torsion/plugin.hpp"

namespace torsion::gsa {

using Json = nlohmann::ordered_json;

// What one run computed, and what of the model and the flags it was computed for.
struct GsaRun {
  const Analysis* setup = nullptr;
  std::vector<std::string> sets;  // the --set values given
  std::string method;
  SensitivityOptions options;
  SensitivityResult result;
};

// The record of a run: model, scenario, what the flags changed in the model, the method and its
// settings, counts, time and the indices (with Sobol's bootstrap intervals).
Json RunRecord(const GsaRun& run);

// gsa_<method>.json, .csv, _by_objective.csv and .png in `dir`.
void WriteGsaFiles(const GsaRun& run, const Json& record, const std::string& dir);

// The indices on stdout: the record's short form as JSON, or a table.
void PrintGsa(const GsaRun& run, const Json& record, bool json);

}  // namespace torsion::gsa
