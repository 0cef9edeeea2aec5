// torsion-opt, the model a study runs on: the model file with the command line's --protocol,
// --set and --speeds applied before it is compiled, so that every step of the study — search,
// refinement, plots, summary — sees the same model, as torsion-sim and torsion-gsa see it.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "torsion/model.hpp"

namespace torsion::opt {

struct ModelOverrides {
  std::string protocol;           // "" = the model's
  std::vector<std::string> sets;  // NAME=VALUE of fixed parameters (scenarios' values too)
  std::string speeds;             // FROM:TO:POINTS, "" = the model's

  bool empty() const { return protocol.empty() && sets.empty() && speeds.empty(); }
  // What the checkpoint fingerprint and summary.json record: null when none is given (the
  // fingerprint of a study without them is unchanged).
  nlohmann::ordered_json ToJson() const;
};

// Throws ModelError naming the flag for an unknown or design parameter, a value outside its
// domain, a bad grid, or a protocol the model's physics has no solver for.
std::shared_ptr<const Model> LoadStudyModel(const std::string& path,
                                            const ModelOverrides& overrides);

}  // namespace torsion::opt
