/// @file
/// Evaluator: design vector(s) → objective vector(s) for one model, scenario and protocol.
/// Plugins see it through EvaluatorProblem (evaluator_problem.hpp), as a Problem. Thread-safe: the
/// model is shared read-only, each thread has its own Workspace; a batch is split over threads by
/// index, and each design is computed by the same code whatever the thread count, so results are
/// bit-identical for any number of threads.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "torsion/model.hpp"
#include "torsion/problem.hpp"
#include "torsion/solver.hpp"

namespace torsion {

/// How an evaluation of one design ended.
enum class EvalStatus {
  kOk,
  kSolverFailed,  ///< the design could not be decomposed or solved
  kNonFinite,     ///< some objective is not a finite number
  kInfeasible,    ///< a design value is physically impossible (Model::DesignProblem): not solved
};
/// The status's name, for messages and files.
const char* ToString(EvalStatus status);

/// The objectives of a model's designs under one analysis (parameters, protocol, speeds, solver):
/// thread-safe, one Workspace per thread.
class Evaluator {
 public:
  /// `parameters` is a full parameter vector of the model (nominal + scenario + --set);
  /// evaluating a design replaces its first design_space().size() entries. Throws
  /// std::invalid_argument if the speeds, protocol or options violate their Check().
  Evaluator(std::shared_ptr<const Model> model, std::vector<double> parameters, Protocol protocol,
            SpeedGrid speeds, SolverOptions options = {});

  /// The model evaluated.
  const Model& model() const { return *model_; }
  /// Its design parameters.
  const DesignSpace& design_space() const { return model_->design_space(); }
  /// The number of design parameters.
  int dimension() const { return design_space().size(); }
  /// The number of objectives.
  int objective_count() const { return static_cast<int>(model_->objectives().size()); }
  /// The objectives' names, in order.
  std::vector<std::string> objective_names() const;
  /// The full parameter vector designs are evaluated in.
  const std::vector<double>& parameters() const { return parameters_; }
  /// The speed grid [rpm].
  const std::vector<double>& speeds() const { return speeds_; }
  /// The protocol.
  const Protocol& protocol() const { return protocol_; }

  /// The full parameter vector of a design.
  std::vector<double> ParametersOf(const double* design) const;

  /// Per-thread scratch: the parameter vector being evaluated and a solver.
  struct Workspace {
    std::vector<double> params;  ///< the full parameter vector of the design being evaluated
    std::unique_ptr<ResponseSolver> solver;  ///< the response solver, prepared per design
    std::vector<SignalStats> grid;           ///< [speed][output]
    std::vector<Network> tangents;           ///< ∂network/∂design_j (EvaluateTermsJacobian)
    std::vector<double> std_derivatives;     ///< [speed][design parameter]
  };
  /// A workspace for one thread.
  std::unique_ptr<Workspace> MakeWorkspace() const;

  /// objectives[m] for m in objective order.
  EvalStatus Evaluate(const double* design, double* objectives, Workspace& workspace) const;
  /// The same with a workspace of its own (slower in loops).
  EvalStatus Evaluate(const double* design, double* objectives) const;

  /// Objective m as a sum of terms: one per speed (its trapezoid weight × std / divisor) for a
  /// std integral, one per parameter for a sum. Σ terms equals the objective.
  int TermCount(int m) const;
  /// The terms of objective m (TermCount(m) of them).
  EvalStatus EvaluateTerms(const double* design, int m, double* terms, Workspace& workspace) const;
  /// The terms and jacobian[i·dimension() + j] = ∂term_i/∂design_j. Exact where the solver has
  /// exact derivatives (the modal transient solver, ExactTransientSolver), else central
  /// differences of EvaluateTerms. `exact` (if given) tells which.
  EvalStatus EvaluateTermsJacobian(const double* design, int m, double* terms, double* jacobian,
                                   Workspace& workspace, bool* exact = nullptr) const;
  /// a and b with objective m = a·design + b, if objective m is a sum of parameters (design and
  /// fixed) over a constant (Model::WhyNotAffine).
  std::optional<AffineForm> Affine(int m) const;

  /// Row-major designs (count × dimension) → objectives (count × objective_count).
  std::vector<EvalStatus> EvaluateBatch(const std::vector<double>& designs,
                                        std::vector<double>& objectives, int threads) const;

  /// Mean and std of the given signals (model signal indices) at every speed:
  /// result[signal][speed]. `orbits` (if given): per speed, the periodic orbit the steady
  /// protocol found on a network with coupling laws (left empty otherwise). `descending`: the
  /// grid from its highest speed down (each periodic orbit from the one above it: the other
  /// side of a hysteresis), result and orbits in that order.
  std::vector<std::vector<SignalStats>> Sweep(const double* design, const std::vector<int>& signals,
                                              std::vector<OrbitStatus>* orbits = nullptr,
                                              bool descending = false) const;

 private:
  /// Assembles the network of `params` and fills ws.grid with the stats of every objective
  /// signal at every speed; false if the design cannot be solved.
  bool SolveGrid(const double* params, Workspace& ws) const;
  /// The std terms of objective m over `divisor` and their exact Jacobian (without the
  /// divisor's own derivative); false if the solver or the design has none.
  bool ExactStdJacobian(int m, double divisor, Workspace& ws, double* terms,
                        double* jacobian) const;
  /// What objective m's kind reads: the parameters, and its signal's column of a grid.
  ObjectiveInputs Inputs(int m, const double* params, const SignalStats* grid, int stride) const;
  ObjectiveInputs Inputs(int m, const double* params, const Workspace& ws) const;

  std::shared_ptr<const Model> model_;
  std::vector<double> parameters_;
  Protocol protocol_;
  std::vector<double> speeds_;
  std::vector<double> trapezoid_weights_;  ///< ∫ f dn ≈ Σ w_i f(n_i)
  SolverOptions options_;
  std::vector<int> signals_;           ///< distinct signals the objectives need
  std::vector<int> objective_output_;  ///< objective → output index (-1: a kind on parameters)
};

}  // namespace torsion
