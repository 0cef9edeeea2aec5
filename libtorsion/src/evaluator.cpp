#include "torsion/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "torsion/parallel.hpp"

namespace torsion {

const char* ToString(EvalStatus status) {
  switch (status) {
    case EvalStatus::kOk: return "ok";
    case EvalStatus::kSolverFailed: return "solver failed";
    case EvalStatus::kNonFinite: return "non-finite objective";
  }
  return "?";
}

Evaluator::Evaluator(std::shared_ptr<const Model> model, std::vector<double> parameters,
                     Protocol protocol, SpeedGrid speeds, SolverOptions options)
    : model_(std::move(model)),
      parameters_(std::move(parameters)),
      protocol_(protocol),
      speeds_(speeds.Speeds()),
      options_(options) {
  if (const auto violation = speeds.Check())
    throw std::invalid_argument(violation->Message("SpeedGrid"));
  if (const auto violation = protocol.Check())
    throw std::invalid_argument(violation->Message("Protocol"));
  if (const auto violation = options.Check())
    throw std::invalid_argument(violation->Message("SolverOptions"));
  if (const std::string mismatch = SolverMismatch(protocol, options, model_->physics());
      !mismatch.empty())
    throw std::invalid_argument(mismatch);
  if (const std::string problem = model_->ForcedAnalysisProblem(parameters_.data());
      !problem.empty())
    throw ModelError(SourceMark{model_->spec().file, 0, 0}, "couplings", problem);
  const int n = static_cast<int>(speeds_.size());
  trapezoid_weights_.assign(n, 0.0);
  for (int i = 0; i + 1 < n; ++i) {
    const double half = 0.5 * (speeds_[i + 1] - speeds_[i]);
    trapezoid_weights_[i] += half;
    trapezoid_weights_[i + 1] += half;
  }
  for (const auto& objective : model_->objectives()) {
    if (objective.kind != ObjectiveSpec::Kind::kStdIntegral) {
      objective_output_.push_back(-1);
      continue;
    }
    auto it = std::find(signals_.begin(), signals_.end(), objective.signal);
    if (it == signals_.end()) it = signals_.insert(signals_.end(), objective.signal);
    objective_output_.push_back(static_cast<int>(it - signals_.begin()));
  }
}

std::vector<std::string> Evaluator::objective_names() const {
  std::vector<std::string> names;
  for (const auto& o : model_->objectives()) names.push_back(o.name);
  return names;
}

std::vector<double> Evaluator::ParametersOf(const double* design) const {
  std::vector<double> params = parameters_;
  std::copy(design, design + dimension(), params.begin());
  return params;
}

std::unique_ptr<Evaluator::Workspace> Evaluator::MakeWorkspace() const {
  auto ws = std::make_unique<Workspace>();
  ws->params = parameters_;
  ws->solver =
      MakeResponseSolver(protocol_, options_, model_->physics(), model_->speed_dependent());
  return ws;
}

bool Evaluator::SolveGrid(const double* params, Workspace& ws) const {
  if (model_->physics() != NetworkPhysics::kLinear && !model_->LawViolation(params).empty())
    return false;  // e.g. breaks out of order
  const Network net = model_->Assemble(params, signals_);
  // (A free part whose mean torques do not balance leaves the rotating frame.)
  if (!net.MeanTorqueBalanced() || !ws.solver->Prepare(net)) return false;
  const std::size_t no = signals_.size();
  ws.grid.resize(speeds_.size() * no);
  ws.solver->ComputeGrid(speeds_, ws.grid.data());
  return true;
}

EvalStatus Evaluator::Evaluate(const double* design, double* objectives) const {
  return Evaluate(design, objectives, *MakeWorkspace());
}

EvalStatus Evaluator::Evaluate(const double* design, double* objectives, Workspace& ws) const {
  std::copy(design, design + dimension(), ws.params.begin());
  const double* params = ws.params.data();
  const auto& model_objectives = model_->objectives();
  const int m = objective_count();
  std::fill(objectives, objectives + m, 0.0);

  if (!signals_.empty()) {
    if (!SolveGrid(params, ws)) {
      std::fill(objectives, objectives + m, std::numeric_limits<double>::quiet_NaN());
      return EvalStatus::kSolverFailed;
    }
    const std::size_t no = signals_.size();
    for (std::size_t i = 0; i < speeds_.size(); ++i)
      for (int k = 0; k < m; ++k)
        if (objective_output_[k] >= 0)
          objectives[k] += trapezoid_weights_[i] * ws.grid[i * no + objective_output_[k]].std;
  }
  EvalStatus status = EvalStatus::kOk;
  for (int k = 0; k < m; ++k) {
    const auto& objective = model_objectives[k];
    if (objective.kind == ObjectiveSpec::Kind::kSum)
      for (int p : objective.sum_params) objectives[k] += params[p];
    objectives[k] /= objective.divide_by.Get(params);
    if (!std::isfinite(objectives[k])) status = EvalStatus::kNonFinite;
  }
  return status;
}

int Evaluator::TermCount(int m) const {
  const auto& objective = model_->objectives()[m];
  return objective.kind == ObjectiveSpec::Kind::kStdIntegral
             ? static_cast<int>(speeds_.size())
             : static_cast<int>(objective.sum_params.size());
}

EvalStatus Evaluator::EvaluateTerms(const double* design, int m, double* terms,
                                    Workspace& ws) const {
  std::copy(design, design + dimension(), ws.params.begin());
  const double* params = ws.params.data();
  const auto& objective = model_->objectives()[m];
  const double divisor = objective.divide_by.Get(params);
  if (objective.kind == ObjectiveSpec::Kind::kSum) {
    for (std::size_t i = 0; i < objective.sum_params.size(); ++i)
      terms[i] = params[objective.sum_params[i]] / divisor;
    return EvalStatus::kOk;
  }
  if (!SolveGrid(params, ws)) return EvalStatus::kSolverFailed;
  const int output = objective_output_[m];
  const std::size_t no = signals_.size();
  EvalStatus status = EvalStatus::kOk;
  for (std::size_t i = 0; i < speeds_.size(); ++i) {
    terms[i] = trapezoid_weights_[i] * ws.grid[i * no + output].std / divisor;
    if (!std::isfinite(terms[i])) status = EvalStatus::kNonFinite;
  }
  return status;
}

std::optional<std::vector<double>> Evaluator::LinearCoefficients(int m) const {
  const auto& objective = model_->objectives()[m];
  if (objective.kind != ObjectiveSpec::Kind::kSum) return std::nullopt;
  if (objective.divide_by.parameter >= 0 && objective.divide_by.parameter < dimension())
    return std::nullopt;  // divided by a design parameter: not linear
  const double divisor = objective.divide_by.Get(parameters_.data());
  std::vector<double> a(dimension(), 0.0);
  for (int p : objective.sum_params) {
    if (p >= dimension()) return std::nullopt;  // a fixed parameter: affine, not linear
    a[p] += 1.0 / divisor;
  }
  return a;
}

std::vector<EvalStatus> Evaluator::EvaluateBatch(const std::vector<double>& designs,
                                                 std::vector<double>& objectives,
                                                 int threads) const {
  const int d = dimension(), m = objective_count();
  const int count = d == 0 ? 0 : static_cast<int>(designs.size() / d);
  objectives.assign(static_cast<std::size_t>(count) * m, 0.0);
  std::vector<EvalStatus> status(count, EvalStatus::kOk);
  ParallelRanges(count, threads, [&](int begin, int end) {
    auto ws = MakeWorkspace();
    for (int i = begin; i < end; ++i)
      status[i] = Evaluate(&designs[static_cast<std::size_t>(i) * d],
                           &objectives[static_cast<std::size_t>(i) * m], *ws);
  });
  return status;
}

std::vector<std::vector<SignalStats>> Evaluator::Sweep(const double* design,
                                                       const std::vector<int>& signals) const {
  const std::vector<double> params = ParametersOf(design);
  const Network net = model_->Assemble(params.data(), signals);
  auto solver =
      MakeResponseSolver(protocol_, options_, model_->physics(), model_->speed_dependent());
  std::vector<std::vector<SignalStats>> result(signals.size(),
                                               std::vector<SignalStats>(speeds_.size()));
  std::vector<SignalStats> stats(signals.size());
  if (!net.MeanTorqueBalanced() || !solver->Prepare(net)) {
    for (auto& row : result)
      for (auto& s : row) s = {std::nan(""), std::nan("")};
    return result;
  }
  for (std::size_t i = 0; i < speeds_.size(); ++i) {
    solver->Compute(speeds_[i], stats.data());
    for (std::size_t s = 0; s < signals.size(); ++s) result[s][i] = stats[s];
  }
  return result;
}

}  // namespace torsion
