/// @file
/// The plugin layer: three small interfaces that take a Problem (an Evaluator of a model, or an
/// analytic test function) and return plain result structs, and a registry from the names used
/// in model files (`nsga2`; `slsqp`, `cobyla`, `ceres`; `mdrm`, `sobol`) to implementations.
/// Each plugin lives in its own folder under plugins/ and registers itself in one explicit
/// Register function.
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

/// What a Pareto search reports after each generation.
struct GenerationReport {
  int generation = 0;      ///< 0: the initial population
  long evaluations = 0;    ///< so far
  double hypervolume = 0;  ///< of the current first front (0 without a reference)
  double best_first = 0;   ///< lowest first objective in the population
  double seconds = 0;      ///< since the start
};
/// A callback of each generation's report.
using ParetoProgress = std::function<void(const GenerationReport&)>;

/// Everything needed to continue a search after a generation, exactly as if it had not stopped.
struct ParetoState {
  int generation = -1;              ///< the last completed generation (0: initial population)
  std::vector<double> x;            ///< the population's designs, row-major
  std::vector<double> f;            ///< their objectives, row-major
  std::string random_state;         ///< the generator's state, as text
  std::vector<double> hypervolume;  ///< per generation so far
  long evaluations = 0;             ///< so far
  long failed_evaluations = 0;      ///< designs that could not be evaluated, so far
};

/// Optional hooks of a search: progress, checkpoints, interruption, resumption.
struct ParetoHooks {
  ParetoProgress progress;  ///< after every generation
  /// After every generation, and once more with the last state when stopped by `stop` (the
  /// hook may skip a state it has already written).
  std::function<void(const ParetoState&)> checkpoint;
  std::function<bool()> stop;           ///< polled after every generation
  const ParetoState* resume = nullptr;  ///< continue from this state
};

/// What a Pareto search found.
struct ParetoResult {
  std::vector<ParetoPoint> front;   ///< non-dominated, sorted by the first objective
  std::vector<double> hypervolume;  ///< per generation (index 0: initial population)
  long evaluations = 0;             ///< designs evaluated
  long failed_evaluations = 0;      ///< designs that could not be evaluated
  double seconds = 0;               ///< wall time [s]
  bool interrupted = false;         ///< stopped by ParetoHooks::stop before the end
  int generations_done = 0;         ///< generations completed
  /// One line: points, evaluations, time.
  std::string BriefReport() const;
};

/// A multi-objective search (a plugin: NSGA-II).
class ParetoSearch {
 public:
  virtual ~ParetoSearch() = default;
  /// The front of `problem` under `options`, with progress, checkpoints and resumption by `hooks`.
  virtual ParetoResult Optimize(const Problem& problem, const ParetoOptions& options,
                                const ParetoHooks& hooks = {}) const = 0;
};

// ---- Local refinement of a front -----------------------------------------------------------

/// What a local refinement of a front did.
struct RefineResult {
  std::vector<ParetoPoint> front;  ///< the refined front, non-dominated, sorted
  int improved = 0;                ///< points replaced by a better one
  int added = 0;                   ///< new points (the anchor, the gaps' middles) kept
  long evaluations = 0;            ///< of the objective (its terms) alone
  long jacobians = 0;              ///< of the terms with their Jacobian
  double seconds = 0;              ///< wall time [s]
  /// One line: improved, added, evaluations, time.
  std::string BriefReport() const;
};

/// A local refinement of a front (a plugin: SLSQP, COBYLA, Ceres).
class LocalRefiner {
 public:
  virtual ~LocalRefiner() = default;
  /// The refined front.
  virtual RefineResult Refine(const Problem& problem, const std::vector<ParetoPoint>& front,
                              const RefineOptions& options) const = 0;
};

// ---- Global sensitivity --------------------------------------------------------------------

/// Sensitivity indices per objective and parameter.
struct SensitivityResult {
  std::vector<std::string> parameters;  ///< their names
  std::vector<std::string> objectives;  ///< their names
  /// [objective][parameter]
  std::vector<std::vector<double>> total;       ///< total indices
  std::vector<std::vector<double>> first;       ///< first-order indices
  std::vector<std::vector<double>> total_low;   ///< 95% bootstrap interval, low end (if any)
  std::vector<std::vector<double>> total_high;  ///< high end
  std::vector<std::vector<double>>
      first_low;  ///< 95% bootstrap interval of the first-order indices, low end (if any)
  std::vector<std::vector<double>> first_high;  ///< high end
  long evaluations = 0;                         ///< designs evaluated
  long failed_evaluations = 0;                  ///< designs that could not be evaluated
  double seconds = 0;                           ///< wall time [s]
  std::vector<std::string> warnings;            ///< degenerate cut points and the like
  /// One line: method, evaluations, time.
  std::string BriefReport() const;
  /// Names from the problem, evaluation counts from a batch's ok flags, indices all NaN.
  static SensitivityResult Start(const Problem& problem, const std::vector<char>& ok);
};

/// A global sensitivity method (a plugin: M-DRM, Sobol).
class SensitivityMethod {
 public:
  virtual ~SensitivityMethod() = default;
  /// The indices of `problem`'s objectives.
  virtual SensitivityResult Analyze(const Problem& problem,
                                    const SensitivityOptions& options) const = 0;
};

// ---- Registry ------------------------------------------------------------------------------

/// The plugins by name: what a model's `method:` keys and the programs' flags choose from.
class PluginRegistry {
 public:
  /// Makes a Pareto search.
  using ParetoFactory = std::function<std::unique_ptr<ParetoSearch>()>;
  /// Makes a local refiner.
  using RefinerFactory = std::function<std::unique_ptr<LocalRefiner>()>;
  /// Makes a sensitivity method.
  using SensitivityFactory = std::function<std::unique_ptr<SensitivityMethod>()>;

  /// Registers a Pareto search as `name`.
  void AddParetoSearch(const std::string& name, ParetoFactory factory);
  /// Registers a local refiner as `name`.
  void AddRefiner(const std::string& name, RefinerFactory factory);
  /// Registers a sensitivity method as `name`.
  void AddSensitivity(const std::string& name, SensitivityFactory factory);

  /// Throw std::invalid_argument naming the known plugins if `name` is not registered.
  std::unique_ptr<ParetoSearch> MakeParetoSearch(const std::string& name) const;
  /// As MakeParetoSearch.
  std::unique_ptr<LocalRefiner> MakeRefiner(const std::string& name) const;
  /// As MakeParetoSearch.
  std::unique_ptr<SensitivityMethod> MakeSensitivity(const std::string& name) const;
  /// The registered names, sorted: for the study check, command-line checks and messages.
  std::vector<std::string> ParetoNames() const;
  /// As ParetoNames.
  std::vector<std::string> RefinerNames() const;
  /// As ParetoNames.
  std::vector<std::string> SensitivityNames() const;

 private:
  std::map<std::string, ParetoFactory> pareto_;
  std::map<std::string, RefinerFactory> refiners_;
  std::map<std::string, SensitivityFactory> sensitivity_;
};

}  // namespace torsion
