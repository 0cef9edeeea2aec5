/// @file
/// One analysis of a model as a user asks for it — scenario, parameter overrides, protocol,
/// speed grid, solver — resolved and checked once for every front end: torsion-sim and
/// torsion-gsa (flags) and the Python module (keywords). Errors name the flag or keyword.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "torsion/evaluator.hpp"
#include "torsion/model.hpp"

namespace torsion {

/// What the user overrides, parsed; unset: the model's own.
struct AnalysisRequest {
  std::optional<std::string> scenario;              ///< none: the model's first (or none)
  std::vector<std::pair<std::string, double>> set;  ///< parameter overrides, in order
  std::optional<Protocol::Kind> protocol;           ///< transient or steady; none: the model's
  std::optional<double> duration_s;  ///< the transient window's length [s]; none: the model's
  std::optional<SpeedGrid> speeds;   ///< the speed grid; none: the model's
  TransientMethod method = TransientMethod::kAuto;          ///< the transient solver
  double tolerance = SolverOptions().integrator_tolerance;  ///< the integrator's relative tolerance
};

/// How errors name each request field: command-line flags or Python keywords.
struct AnalysisKeys {
  std::string set;        ///< the name of the parameter overrides ("--set", "set")
  std::string duration;   ///< of the window length
  std::string speeds;     ///< of the speed grid
  std::string solver;     ///< of the transient solver
  std::string tolerance;  ///< of the integrator's tolerance
};

/// What an analysis takes from the model file beyond its network. A model for its modes alone
/// needs no torques, speeds, protocol or objectives; each analysis that does asks for them.
struct AnalysisNeeds {
  bool torques = false;     ///< something drives the network
  bool speeds = false;      ///< the model's `speeds` (or the request's)
  bool protocol = false;    ///< the model's `protocol` (or the request's)
  bool objectives = false;  ///< the model's `objectives`

  static AnalysisNeeds Evaluation() { return {true, true, true, true}; }  ///< and studies
  /// What a speed sweep takes.
  static AnalysisNeeds Sweep() { return {true, true, true, false}; }
  static AnalysisNeeds TimeHistory() { return {true, false, false, false}; }  ///< and run-ups
  static AnalysisNeeds Campbell() { return {false, true, false, false}; }     ///< the speed range
};

/// A model with a request resolved and checked: what an analysis runs on.
struct Analysis {
  std::shared_ptr<const Model> model;  ///< the compiled model
  std::string scenario;                ///< resolved name ("" if the model has none)
  std::vector<double> parameters;      ///< full parameter vector
  Protocol protocol;                   ///< the protocol in force
  SpeedGrid speeds;                    ///< the speed grid in force
  SolverOptions solver;                ///< the solver options in force
  bool speeds_given = true;            ///< the speeds come from the model file or the request
  bool protocol_given = true;          ///< the protocol comes from the model file or the request

  /// Throws ModelError naming `analysis` (a flag, a function) and what the model lacks.
  void Require(const AnalysisNeeds& needs, const std::string& analysis) const;
  /// The engine speed of the modes: `rpm`, else the grid's lowest. Throws UsageError under `key`
  /// when the modes follow the speed (pendulums, tables) and there is neither, or when `rpm` is
  /// given and would not act (no pendulums).
  double ModesSpeed(std::optional<double> rpm, const std::string& key) const;
  /// The end of a time history: `end_s`, else the protocol window's end. Throws ModelError under
  /// `key` when there is neither.
  double HistoryEnd(std::optional<double> end_s, const std::string& key) const;
  /// An evaluator of this analysis's objectives (model, scenario, protocol, speeds, solver).
  Evaluator MakeEvaluator() const;
  std::vector<double> Design() const;  ///< the design part of `parameters`
};

/// Applies the request to the model. Throws ModelError (an unknown scenario or parameter, a law
/// the overrides break, a protocol, grid or tolerance out of range, no solver for the physics).
Analysis ResolveAnalysis(std::shared_ptr<const Model> model, const AnalysisRequest& request,
                         const AnalysisKeys& keys);

}  // namespace torsion
