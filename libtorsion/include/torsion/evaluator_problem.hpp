/// @file
/// EvaluatorProblem: a model's Evaluator as a Problem over its design space, so that the
/// plugins, which see only Problem, can run on a model. The one place where the two meet.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "torsion/evaluator.hpp"
#include "torsion/problem.hpp"

namespace torsion {

/// With a choice of the model's objectives.
class EvaluatorProblem final : public Problem {
 public:
  /// `centre`: the centre of sensitivity analyses; empty: the model's nominal design.
  EvaluatorProblem(const Evaluator& evaluator, std::vector<int> objectives,
                   std::vector<double> centre = {});

  /// The number of design parameters.
  int dimension() const override { return evaluator_.dimension(); }
  /// The number of objectives chosen.
  int objective_count() const override { return static_cast<int>(objectives_.size()); }
  /// The design's lower bounds.
  std::vector<double> lower() const override { return evaluator_.design_space().lower; }
  /// The design's upper bounds.
  std::vector<double> upper() const override { return evaluator_.design_space().upper; }
  std::vector<double> nominal() const override {
    return centre_.empty() ? evaluator_.design_space().nominal : centre_;
  }
  /// The design parameters' names.
  std::vector<std::string> variable_names() const override {
    return evaluator_.design_space().names;
  }
  /// The chosen objectives' names.
  std::vector<std::string> objective_names() const override;
  /// A workspace for one thread.
  std::unique_ptr<Workspace> MakeWorkspace() const override;
  bool Evaluate(const double* x, double* f, Workspace* workspace) const override;
  int term_count(int m) const override;
  /// The terms of chosen objective m.
  bool EvaluateTerms(const double* x, int m, double* terms, Workspace* workspace) const override;
  bool EvaluateTermsJacobian(const double* x, int m, double* terms, double* jacobian,
                             Workspace* workspace) const override;
  std::optional<AffineForm> Affine(int m) const override;

  /// The evaluator it wraps.
  const Evaluator& evaluator() const { return evaluator_; }

 private:
  const Evaluator& evaluator_;
  std::vector<int> objectives_;  ///< indices into the model's objectives
  std::vector<double> centre_;
};

}  // namespace torsion
