// torsion-opt, planning: the command line, the studies it asks for (model × scenario), and the
// guard of each results folder — a lock against a concurrent run, the fingerprint of the
// study that wrote it, the checkpoint to resume — all checked before any result is written.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "folder_lock.hpp"
#include "study_model.hpp"
#include "torsion/model.hpp"
#include "torsion/plugin.hpp"
#include "torsion/study.hpp"

namespace torsion::opt {

using Json = nlohmann::ordered_json;

// The command line; an option not given leaves the model's study.pareto value.
struct OptOptions {
  std::vector<std::string> models;
  std::string scenario = "all";
  std::string out;      // "": results/<model>
  GivenOptions search;  // --population, --generations, --seed: over the model's study.pareto
  int threads = 0;      // resolved: all cores if not given
  Distributor* ranks = nullptr;  // the MPI ranks every batch is spread over (null: one process)
  bool no_refine = false;
  bool quiet = false;
  bool resume = false;
  bool force = false;
  double time_rpm = 1200;  // Figure 6
  double checkpoint_every_s =
      1;                     // at most one checkpoint per this many seconds (0: every generation)
  ModelOverrides overrides;  // --protocol, --set, --speeds
};

// One model × scenario study as planned before anything runs.
struct PlannedStudy {
  std::size_t model = 0;  // index into OptOptions::models
  std::string scenario;   // "": the model has none
  std::string dir;        // its results folder
  ParetoOptions options;
  bool refine = true;
  Json fingerprint;  // what must match to reuse a checkpoint or a results folder
  std::optional<ParetoState> resume;
  std::shared_ptr<const Model> baseline;  // drawn beside the best design (study.report.baseline)
};

struct Plan {
  std::vector<PlannedStudy> studies;   // scenario by scenario, the models in command-line order
  std::vector<app::FolderLock> locks;  // held until the run ends
};

// Plans every study of `models` for the scenarios asked for. Throws ModelError (exit status
// 2) for an unknown scenario or objective, invalid options, a folder another run holds, a
// folder of another study (without --force) or a checkpoint that does not match (--resume).
Plan PlanStudies(const OptOptions& options,
                 const std::vector<std::shared_ptr<const Model>>& models);

// The comparison folder of one scenario when several models run.
std::string ComparisonDir(const OptOptions& options, const std::string& scenario);

// The search settings as the fingerprint and summary.json record them: every declared field
// of the options but the run settings (threads).
Json SearchSettingsJson(const ParetoOptions& options);

// A search state in a checkpoint file, and back.
Json StateToJson(const ParetoState& state);
ParetoState StateFromJson(const Json& json);

}  // namespace torsion::opt
