#include "torsion/problem.hpp"

#include <algorithm>

#include "torsion/parallel.hpp"

namespace torsion {

std::vector<double> Problem::nominal() const {
  const auto lo = lower(), hi = upper();
  std::vector<double> mid(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) mid[i] = 0.5 * (lo[i] + hi[i]);
  return mid;
}

std::vector<std::string> Problem::variable_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < dimension(); ++i) names.push_back("x" + std::to_string(i + 1));
  return names;
}

std::vector<std::string> Problem::objective_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < objective_count(); ++i) names.push_back("f" + std::to_string(i + 1));
  return names;
}

int Problem::term_count(int) const { return 1; }

bool Problem::EvaluateTerms(const double* x, int m, double* terms, Workspace* workspace) const {
  std::vector<double> f(objective_count());
  const bool ok = Evaluate(x, f.data(), workspace);
  terms[0] = f[m];
  return ok;
}

std::optional<std::vector<double>> Problem::LinearCoefficients(int) const { return std::nullopt; }

std::vector<char> EvaluateBatch(const Problem& problem, const std::vector<double>& designs,
                                std::vector<double>& objectives, int threads) {
  const int d = problem.dimension(), m = problem.objective_count();
  const int count = static_cast<int>(designs.size() / d);
  objectives.assign(static_cast<std::size_t>(count) * m, 0.0);
  std::vector<char> ok(count, 1);
  ParallelRanges(count, threads, [&](int begin, int end) {
    auto workspace = problem.MakeWorkspace();
    for (int i = begin; i < end; ++i)
      ok[i] = problem.Evaluate(&designs[static_cast<std::size_t>(i) * d],
                               &objectives[static_cast<std::size_t>(i) * m], workspace.get());
  });
  return ok;
}

namespace {
struct EvaluatorWorkspace final : Problem::Workspace {
  std::unique_ptr<Evaluator::Workspace> evaluator;
  std::vector<double> all;  // every objective of the model
};
}  // namespace

EvaluatorProblem::EvaluatorProblem(const Evaluator& evaluator, std::vector<int> objectives)
    : evaluator_(evaluator), objectives_(std::move(objectives)) {}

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

std::optional<std::vector<double>> EvaluatorProblem::LinearCoefficients(int m) const {
  return evaluator_.LinearCoefficients(objectives_[m]);
}

}  // namespace torsion
