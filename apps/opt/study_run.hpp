// torsion-opt, running one planned study: the Pareto search (progress on stderr, a checkpoint
// after every generation, the stop flag of SIGINT/SIGTERM), the refinement of its front, and
// every objective of the model at each front point.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "study_plan.hpp"
#include "torsion/distributed.hpp"
#include "torsion/model.hpp"
#include "torsion/plugin.hpp"

namespace torsion::opt {

// What one model × scenario study produced.
struct StudyResult {
  std::shared_ptr<const Model> model;
  std::string model_path;
  const PlannedStudy* plan = nullptr;
  std::string scenario;            // as labelled in titles and summaries
  std::vector<double> parameters;  // the scenario's parameter vector
  std::vector<std::string> design_names, objective_names;
  std::vector<int> search_objectives;  // indices into objective_names
  std::vector<ParetoPoint> front;      // with every objective of the model in f
  int best_f1 = 0;                     // front index of the lowest first search objective
  ParetoResult search;                 // its front before refinement
  RefineResult refinement;
  bool refined = false;  // the refinement ran
  // Stopped (SIGINT, SIGTERM) in the search or the refinement; on every MPI rank alike.
  bool interrupted = false;
  double hypervolume_search = 0, hypervolume_refined = 0;
  double search_s = 0, refine_s = 0;
  std::chrono::steady_clock::time_point start;
  Distributor::Stats processes_at_start;  // the MPI ranks' counts when the study began
  // Figures 4–6 of the best design and of the baseline (filled by WriteSweepAndTime).
  std::vector<double> sweep_speeds, best_sweep, baseline_sweep, best_time, baseline_time;
  std::string baseline_name;

  double Seconds() const;  // since start
};

StudyResult RunStudy(const OptOptions& options, const std::shared_ptr<const Model>& model,
                     const PlannedStudy& plan, const std::atomic<bool>& stop);

}  // namespace torsion::opt
