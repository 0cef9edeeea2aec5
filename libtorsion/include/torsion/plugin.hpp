// The plugin layer: three small interfaces that take a Problem (an Evaluator of a model, or an
// analytic test function) and return plain result structs, and a registry from the names used
// in model files (`nsga2`; `slsqp`, `cobyla`, `ceres`; `mdrm`, `sobol`) to implementations.
// Each plugin lives in its own folder under plugins/ and registers itself in one explicit
// Register function.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "torsion/pareto.hpp"
#include "torsion/problem.hpp"
#include "torsion/study_options.hpp"

namespace torsion {

// ---- Pareto search -------------------------------------------------------------------------

struct GenerationReport {
  int generation = 0;      // 0: the initial population
  long evaluations = 0;    // so far
  double hypervolume = 0;  // of the current first front (0 without a reference)
  double best_first = 0;   // lowest first objective in the population
  double seconds = 0;      // since the start
};
using ParetoProgress = std::function<void(const GenerationReport&)>;

// Everything needed to continue a search after a generation, exactly as if it had not stopped.
struct ParetoState {
  int generation = -1;              // the last completed generation (0: initial population)
  std::vector<double> x, f;         // the population, row-major
  std::string random_state;         // the generator's state, as text
  std::vector<double> hypervolume;  // per generation so far
  long evaluations = 0, failed_evaluations = 0;
};

// Optional hooks of a search: progress, checkpoints, interruption, resumption.
struct ParetoHooks {
  ParetoProgress progress;  // after every generation
  // After every generation, and once more with the last state when stopped by `stop` (the
  // hook may skip a state it has already written).
  std::function<void(const ParetoState&)> checkpoint;
  std::function<bool()> stop;           // polled after every generation
  const ParetoState* resume = nullptr;  // continue from this state
};

struct ParetoResult {
  std::vector<ParetoPoint> front;   // non-dominated, sorted by the first objective
  std::vector<double> hypervolume;  // per generation (index 0: initial population)
  long evaluations = 0;
  long failed_evaluations = 0;  // designs that could not be evaluated
  double seconds = 0;
  bool interrupted = false;  // stopped by ParetoHooks::stop before the end
  int generations_done = 0;
  std::string BriefReport() const;
};

class ParetoSearch {
 public:
  virtual ~ParetoSearch() = default;
  virtual ParetoResult Optimize(const Problem& problem, const ParetoOptions& options,
                                const ParetoHooks& hooks = {}) const = 0;
};

// ---- Local refinement of a front -----------------------------------------------------------

struct RefineResult {
  std::vector<ParetoPoint> front;  // the refined front, non-dominated, sorted
  int improved = 0;                // points replaced by a better one
  int added = 0;                   // new points (the anchor, the gaps' middles) kept
  long evaluations = 0;            // of the objective (its terms) alone
  long jacobians = 0;              // of the terms with their Jacobian
  double seconds = 0;
  std::string BriefReport() const;
};

class LocalRefiner {
 public:
  virtual ~LocalRefiner() = default;
  virtual RefineResult Refine(const Problem& problem, const std::vector<ParetoPoint>& front,
                              const RefineOptions& options) const = 0;
};

// ---- Global sensitivity --------------------------------------------------------------------

struct SensitivityResult {
  std::vector<std::string> parameters, objectives;
  // [objective][parameter]
  std::vector<std::vector<double>> total, first;
  std::vector<std::vector<double>> total_low, total_high;  // 95% bootstrap interval (if any)
  std::vector<std::vector<double>> first_low, first_high;
  long evaluations = 0;
  long failed_evaluations = 0;
  double seconds = 0;
  std::vector<std::string> warnings;  // degenerate cut points and the like
  std::string BriefReport() const;
  // Names from the problem, evaluation counts from a batch's ok flags, indices all NaN.
  static SensitivityResult Start(const Problem& problem, const std::vector<char>& ok);
};

class SensitivityMethod {
 public:
  virtual ~SensitivityMethod() = default;
  virtual SensitivityResult Analyze(const Problem& problem,
                                    const SensitivityOptions& options) const = 0;
};

// ---- Registry ------------------------------------------------------------------------------

class PluginRegistry {
 public:
  using ParetoFactory = std::function<std::unique_ptr<ParetoSearch>()>;
  using RefinerFactory = std::function<std::unique_ptr<LocalRefiner>()>;
  using SensitivityFactory = std::function<std::unique_ptr<SensitivityMethod>()>;

  void AddParetoSearch(const std::string& name, ParetoFactory factory);
  void AddRefiner(const std::string& name, RefinerFactory factory);
  void AddSensitivity(const std::string& name, SensitivityFactory factory);

  // Throw std::invalid_argument naming the known plugins if `name` is not registered.
  std::unique_ptr<ParetoSearch> MakeParetoSearch(const std::string& name) const;
  std::unique_ptr<LocalRefiner> MakeRefiner(const std::string& name) const;
  std::unique_ptr<SensitivityMethod> MakeSensitivity(const std::string& name) const;
  // The registered names, sorted: for the study check, command-line checks and messages.
  std::vector<std::string> ParetoNames() const;
  std::vector<std::string> RefinerNames() const;
  std::vector<std::string> SensitivityNames() const;

 private:
  std::map<std::string, ParetoFactory> pareto_;
  std::map<std::string, RefinerFactory> refiners_;
  std::map<std::string, SensitivityFactory> sensitivity_;
};

}  // namespace torsion
