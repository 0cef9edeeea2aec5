/// @file
/// Problem: what the plugins (Pareto search, refinement, sensitivity) see — box bounds and an
/// evaluation, never YAML or matrices (after pagmo's "fitness + bounds"). EvaluatorProblem
/// (evaluator_problem.hpp) adapts the Evaluator of a model; tests implement analytic problems
/// (ZDT, Ishigami) directly.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace torsion {

class Distributor;  ///< distributed.hpp

/// f(x) = coefficients·x + offset.
struct AffineForm {
  std::vector<double> coefficients;  ///< a
  double offset = 0.0;               ///< b
};

/// A box-bounded multi-objective problem: what the search, refinement and sensitivity plugins work
/// on.
class Problem {
 public:
  /// Per-thread scratch of a problem (an evaluator workspace, say); may be null.
  struct Workspace {
    virtual ~Workspace() = default;
  };

  virtual ~Problem() = default;
  /// The number of variables.
  virtual int dimension() const = 0;
  /// The number of objectives.
  virtual int objective_count() const = 0;
  /// The variables' lower bounds.
  virtual std::vector<double> lower() const = 0;
  /// The variables' upper bounds.
  virtual std::vector<double> upper() const = 0;
  /// Centre of sensitivity analyses; default the middle of the box.
  virtual std::vector<double> nominal() const;
  /// The variables' names (default x0, x1, …).
  virtual std::vector<std::string> variable_names() const;
  /// The objectives' names (default f0, f1, …).
  virtual std::vector<std::string> objective_names() const;

  /// A workspace for one thread (null: none needed).
  virtual std::unique_ptr<Workspace> MakeWorkspace() const { return nullptr; }
  /// f[m] for every objective; false if the design could not be evaluated. Thread-safe when each
  /// thread uses its own workspace.
  virtual bool Evaluate(const double* x, double* f, Workspace* workspace) const = 0;

  /// Objective m as a sum of non-negative terms (the residual form used by local refinement);
  /// by default the objective itself is the one term.
  virtual int term_count(int m) const;
  /// The terms of objective m (term_count(m) of them); false if not evaluated.
  virtual bool EvaluateTerms(const double* x, int m, double* terms, Workspace* workspace) const;
  /// The terms and their Jacobian, jacobian[i·dimension() + j] = ∂term_i/∂x_j. By default
  /// central differences of EvaluateTerms (CentralDifferenceJacobian); problems with exact
  /// derivatives override it.
  virtual bool EvaluateTermsJacobian(const double* x, int m, double* terms, double* jacobian,
                                     Workspace* workspace) const;
  /// f_m(x) = a·x + b when objective m is affine in x (a weight with fixed parts), else nullopt.
  virtual std::optional<AffineForm> Affine(int m) const;
};

/// ∂f_i/∂x_j of f: R^dimension → R^count by central differences with Ceres' step,
/// 1e-6·|x_j| (1e-6 at 0): jacobian[i·dimension + j]. false if an evaluation failed.
bool CentralDifferenceJacobian(int dimension, int count, const double* x,
                               const std::function<bool(const double* x, double* f)>& f,
                               double* jacobian);

/// Row-major designs (count × dimension) → objectives (count × objective_count), split over
/// threads by index, and over the processes of `ranks` if given, so the result depends on
/// neither count. ok[i] false: failed.
std::vector<char> EvaluateBatch(const Problem& problem, const std::vector<double>& designs,
                                std::vector<double>& objectives, int threads,
                                Distributor* ranks = nullptr);

}  // namespace torsion
