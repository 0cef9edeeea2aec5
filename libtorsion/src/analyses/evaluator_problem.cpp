#include "torsion/evaluator_problem.hpp"

namespace torsion {

namespace {
struct EvaluatorWorkspace final : Problem::Workspace {
  std::unique_ptr<Evaluator::Workspace> evaluator;
  std::vector<double> all;  // every objective of the model
};
}  // namespace

EvaluatorProblem::EvaluatorProblem(const Evaluator& evaluator, std::vector<int> objectives,
                                   std::vector<double> centre)
    : evaluator_(evaluator), objectives_(std::move(objectives)), centre_(std::move(centre)) {}

std::vector<std::string> EvaluatorProblem::objective_names() const {
  const auto all = evaluator_.objective_names();
  std::vector<std::string> names;
  for (int m : objectives_) names.push_back(all[m]);
  return names;
}

std::unique_ptr<Problem::Workspace> EvaluatorProblem::MakeWorkspace() const {
  auto ws = std::make_unique<EvaluatorWorkspace>();
  ws->evaluator = evaluator_.MakeWorkspace();
  ws->all.resize(evaluator_.objective_count());
  return ws;
}

bool EvaluatorProblem::Evaluate(const double* x, double* f, Workspace* workspace) const {
  auto* ws = static_cast<EvaluatorWorkspace*>(workspace);
  const EvalStatus status = evaluator_.Evaluate(x, ws->all.data(), *ws->evaluator);
  for (std::size_t i = 0; i < objectives_.size(); ++i) f[i] = ws->all[objectives_[i]];
  return status == EvalStatus::kOk;
}

int EvaluatorProblem::term_count(int m) const { return evaluator_.TermCount(objectives_[m]); }

bool EvaluatorProblem::EvaluateTerms(const double* x, int m, double* terms,
                                     Workspace* workspace) const {
  auto* ws = static_cast<EvaluatorWorkspace*>(workspace);
  return evaluator_.EvaluateTerms(x, objectives_[m], terms, *ws->evaluator) == EvalStatus::kOk;
}

bool EvaluatorProblem::EvaluateTermsJacobian(const double* x, int m, double* terms,
                                             double* jacobian, Workspace* workspace) const {
  auto* ws = static_cast<EvaluatorWorkspace*>(workspace);
  return evaluator_.EvaluateTermsJacobian(x, objectives_[m], terms, jacobian, *ws->evaluator) ==
         EvalStatus::kOk;
}

std::optional<AffineForm> EvaluatorProblem::Affine(int m) const {
  return evaluator_.Affine(objectives_[m]);
}

}  // namespace torsion
