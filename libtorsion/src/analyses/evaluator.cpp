#include "torsion/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "torsion/parallel.hpp"
#include "torsion/periodic_orbit.hpp"
#include "torsion/problem.hpp"
#include "torsion/response_solver.hpp"

namespace torsion {

const char* ToString(EvalStatus status) {
  switch (status) {
    case EvalStatus::kOk: return "ok";
    case EvalStatus::kSolverFailed: return "solver failed";
    case EvalStatus::kNonFinite: return "non-finite objective";
    case EvalStatus::kInfeasible: return "physically impossible design";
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
    if (!objective.kind->on_signal()) {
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
  if ((model_->physics() != NetworkPhysics::kLinear || !model_->spec().engines.empty()) &&
      !model_->LawViolation(params).empty())
    return false;  // e.g. breaks out of order, a conrod shorter than the crank radius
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
  if (!model_->DesignProblem(params).empty()) {
    std::fill(objectives, objectives + m, std::numeric_limits<double>::quiet_NaN());
    return EvalStatus::kInfeasible;
  }
  if (!signals_.empty() && !SolveGrid(params, ws)) {
    std::fill(objectives, objectives + m, std::numeric_limits<double>::quiet_NaN());
    return EvalStatus::kSolverFailed;
  }
  EvalStatus status = EvalStatus::kOk;
  for (int k = 0; k < m; ++k) {
    const auto& objective = model_objectives[k];
    objectives[k] = objective.kind->Value(Inputs(k, params, ws)) / objective.divide_by.Get(params);
    if (!std::isfinite(objectives[k])) status = EvalStatus::kNonFinite;
  }
  return status;
}

ObjectiveInputs Evaluator::Inputs(int m, const double* params, const SignalStats* grid,
                                  int stride) const {
  ObjectiveInputs in;
  in.params = params;
  in.design_size = dimension();
  in.parameters = &model_->objectives()[m].parameters;
  in.weights = &trapezoid_weights_;
  in.grid = grid;
  in.stride = stride;
  return in;
}

ObjectiveInputs Evaluator::Inputs(int m, const double* params, const Workspace& ws) const {
  const int output = objective_output_[m];
  return output < 0 ? Inputs(m, params, nullptr, 1)
                    : Inputs(m, params, ws.grid.data() + output, static_cast<int>(signals_.size()));
}

int Evaluator::TermCount(int m) const {
  return model_->objectives()[m].kind->TermCount(Inputs(m, nullptr, nullptr, 1));
}

EvalStatus Evaluator::EvaluateTerms(const double* design, int m, double* terms,
                                    Workspace& ws) const {
  std::copy(design, design + dimension(), ws.params.begin());
  const double* params = ws.params.data();
  const auto& objective = model_->objectives()[m];
  if (objective.kind->on_signal() && !SolveGrid(params, ws)) return EvalStatus::kSolverFailed;
  const ObjectiveInputs in = Inputs(m, params, ws);
  objective.kind->Terms(in, objective.divide_by.Get(params), terms);
  EvalStatus status = EvalStatus::kOk;
  const int count = objective.kind->TermCount(in);
  for (int i = 0; i < count; ++i)
    if (!std::isfinite(terms[i])) status = EvalStatus::kNonFinite;
  return status;
}

namespace {

// (plus − minus)/width in the members the derivatives read; false if the two networks differ
// in structure (then there is no tangent to take).
bool TangentNetwork(const Network& plus, const Network& minus, double width, Network& tangent) {
  if (plus.dofs() != minus.dofs() || plus.harmonics.size() != minus.harmonics.size() ||
      plus.outputs.size() != minus.outputs.size() || plus.rigid_modes != minus.rigid_modes)
    return false;
  tangent.M = (plus.M - minus.M) / width;
  tangent.C = (plus.C - minus.C) / width;
  tangent.K = (plus.K - minus.K) / width;
  tangent.mean_torque = (plus.mean_torque - minus.mean_torque) / width;
  tangent.harmonics.resize(plus.harmonics.size());
  for (std::size_t h = 0; h < plus.harmonics.size(); ++h)
    tangent.harmonics[h].torque = (plus.harmonics[h].torque - minus.harmonics[h].torque) / width;
  tangent.outputs.resize(plus.outputs.size());
  for (std::size_t o = 0; o < plus.outputs.size(); ++o) {
    tangent.outputs[o].angle = (plus.outputs[o].angle - minus.outputs[o].angle) / width;
    tangent.outputs[o].speed = (plus.outputs[o].speed - minus.outputs[o].speed) / width;
  }
  return true;
}

}  // namespace

bool Evaluator::ExactStdJacobian(int m, double divisor, Workspace& ws, double* terms,
                                 double* jacobian) const {
  if (model_->physics() != NetworkPhysics::kLinear || model_->speed_dependent()) return false;
  const int d = dimension();
  const double* params = ws.params.data();
  const Network net = model_->Assemble(params, signals_);
  if (!net.MeanTorqueBalanced() || !ws.solver->Prepare(net)) return false;
  // The network's derivative along each design parameter. Assembly is linear in inertias,
  // stiffnesses and dampings, where this difference is exact; elsewhere (gear ratios) it is
  // central, O(h²) with h = 1e-4 of the parameter's scale, and stays inside the bounds.
  const DesignSpace& space = design_space();
  ws.tangents.resize(d);
  std::vector<double> at = ws.params;
  for (int j = 0; j < d; ++j) {
    const double x = params[j];
    const double h = 1e-4 * std::max(std::abs(x), space.upper[j] - space.lower[j]);
    if (!(h > 0)) return false;
    const double up = x + h > space.upper[j] && x <= space.upper[j] ? x : x + h;
    const double down = x - h < space.lower[j] && x >= space.lower[j] ? x : x - h;
    at[j] = up;
    const Network plus = model_->Assemble(at.data(), signals_);
    at[j] = down;
    const Network minus = model_->Assemble(at.data(), signals_);
    at[j] = x;
    if (!TangentNetwork(plus, minus, up - down, ws.tangents[j])) return false;
  }
  const int speeds = static_cast<int>(speeds_.size());
  ws.grid.resize(speeds);
  ws.std_derivatives.resize(static_cast<std::size_t>(speeds) * d);
  if (!ws.solver->ComputeGridDerivatives(objective_output_[m], ws.tangents, speeds_, ws.grid.data(),
                                         ws.std_derivatives.data()))
    return false;
  model_->objectives()[m].kind->TermsJacobian(Inputs(m, params, ws.grid.data(), 1), divisor,
                                              ws.std_derivatives.data(), terms, jacobian);
  return true;
}

EvalStatus Evaluator::EvaluateTermsJacobian(const double* design, int m, double* terms,
                                            double* jacobian, Workspace& ws, bool* exact) const {
  const int d = dimension(), count = TermCount(m);
  std::copy(design, design + d, ws.params.begin());
  const auto& objective = model_->objectives()[m];
  const double divisor = objective.divide_by.Get(ws.params.data());
  std::fill(jacobian, jacobian + static_cast<std::size_t>(count) * d, 0.0);
  bool exact_here = true;
  if (!objective.kind->on_signal()) {
    objective.kind->TermsJacobian(Inputs(m, ws.params.data(), nullptr, 1), divisor, nullptr, terms,
                                  jacobian);
  } else if (!ExactStdJacobian(m, divisor, ws, terms, jacobian)) {
    exact_here = false;
    if (const EvalStatus status = EvaluateTerms(design, m, terms, ws); status != EvalStatus::kOk)
      return status;
    const bool ok = CentralDifferenceJacobian(
        d, count, design,
        [&](const double* x, double* f) { return EvaluateTerms(x, m, f, ws) == EvalStatus::kOk; },
        jacobian);
    std::copy(design, design + d, ws.params.begin());
    if (!ok) return EvalStatus::kSolverFailed;
  }
  // A term t = s/divisor with the divisor a design parameter: ∂t/∂divisor = −t/divisor.
  const int by = objective.divide_by.parameter;
  if (exact_here && by >= 0 && by < d)
    for (int i = 0; i < count; ++i)
      jacobian[static_cast<std::size_t>(i) * d + by] -= terms[i] / divisor;
  if (exact) *exact = exact_here;
  EvalStatus status = EvalStatus::kOk;
  for (int i = 0; i < count; ++i)
    if (!std::isfinite(terms[i])) status = EvalStatus::kNonFinite;
  return status;
}

std::optional<AffineForm> Evaluator::Affine(int m) const {
  if (!model_->WhyNotAffine(m).empty()) return std::nullopt;
  const auto& objective = model_->objectives()[m];
  const double divisor = objective.divide_by.Get(parameters_.data());
  const int d = dimension(), count = TermCount(m);
  // a: the terms' Jacobian summed over the terms; b: the value at the design x = 0, which only
  // the fixed parameters make up (computed as Evaluate does, sum then divide).
  std::vector<double> at_zero = parameters_;
  std::fill(at_zero.begin(), at_zero.begin() + d, 0.0);
  std::vector<double> terms(count), jacobian(static_cast<std::size_t>(count) * d, 0.0);
  const ObjectiveInputs inputs = Inputs(m, at_zero.data(), nullptr, 1);
  objective.kind->TermsJacobian(inputs, divisor, nullptr, terms.data(), jacobian.data());
  AffineForm form{std::vector<double>(d, 0.0), objective.kind->Value(inputs) / divisor};
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < d; ++j)
      form.coefficients[j] += jacobian[static_cast<std::size_t>(i) * d + j];
  return form;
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
                                                       const std::vector<int>& signals,
                                                       std::vector<OrbitStatus>* orbits,
                                                       bool descending) const {
  const std::vector<double> params = ParametersOf(design);
  const Network net = model_->Assemble(params.data(), signals);
  auto solver =
      MakeResponseSolver(protocol_, options_, model_->physics(), model_->speed_dependent());
  std::vector<std::vector<SignalStats>> result(signals.size(),
                                               std::vector<SignalStats>(speeds_.size()));
  if (orbits) orbits->clear();
  if (!net.MeanTorqueBalanced() || !solver->Prepare(net)) {
    for (auto& row : result)
      for (auto& s : row) s = {std::nan(""), std::nan("")};
    return result;
  }
  // The whole grid in one call, as the objectives are: a periodic orbit continues from the
  // previous speed's.
  std::vector<SignalStats> grid(speeds_.size() * signals.size());
  const std::vector<double> speeds =
      descending ? std::vector<double>(speeds_.rbegin(), speeds_.rend()) : speeds_;
  solver->ComputeGrid(speeds, grid.data());
  for (std::size_t i = 0; i < speeds_.size(); ++i)
    for (std::size_t s = 0; s < signals.size(); ++s) result[s][i] = grid[i * signals.size() + s];
  if (orbits && solver->speed_statuses()) *orbits = *solver->speed_statuses();
  return result;
}

}  // namespace torsion
