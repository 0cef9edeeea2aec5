#include "torsion/analysis.hpp"

#include "torsion/error.hpp"
#include "torsion/response_solver.hpp"

namespace torsion {
namespace {

void FailIf(const std::optional<Violation>& violation, const std::string& key) {
  if (violation) throw ViolationUsageError(*violation, key);
}

}  // namespace

void Analysis::Require(const AnalysisNeeds& needs, const std::string& analysis) const {
  const ModelSpec& spec = model->spec();
  const auto lacks = [&](const std::string& key, const std::string& what) {
    throw ModelError(SourceMark{spec.file, 0, 0}, key,
                     analysis + " needs " + what + ", and the model has no '" + key + "'");
  };
  if (needs.torques && spec.torques.empty() && spec.engines.empty())
    lacks("torques", "torques that drive the network (or engines)");
  if (needs.speeds && !speeds_given) lacks("speeds", "a speed grid (the model's, or --speeds)");
  if (needs.protocol && !protocol_given)
    lacks("protocol", "a protocol (the model's, or --protocol)");
  if (needs.objectives && spec.objectives.empty()) lacks("objectives", "objectives");
}

double Analysis::ModesSpeed(std::optional<double> rpm, const std::string& key) const {
  if (rpm && !model->has_pendulums())
    throw UsageError(key,
                     "has no effect: the modes of this model do not change with the engine speed "
                     "(it has no centrifugal pendulums)");
  if (rpm) return *rpm;
  // Only pendulums move the modes; tabled torques change what drives them, not the modes.
  if (model->has_pendulums() && !speeds_given)
    throw UsageError(key,
                     "the modes of this model change with the engine speed (centrifugal "
                     "pendulums) and it has no speeds to take the first of: give " +
                         key);
  return speeds.from_rpm;
}

double Analysis::HistoryEnd(std::optional<double> end_s, const std::string& key) const {
  if (end_s) return *end_s;
  if (!protocol_given)
    throw UsageError(key,
                     "the model has no protocol whose window end a time history could take: "
                     "give " +
                         key);
  return protocol.start_s + protocol.duration_s;
}

Evaluator Analysis::MakeEvaluator() const {
  return Evaluator(model, parameters, protocol, speeds, solver);
}

std::vector<double> Analysis::Design() const {
  return std::vector<double>(parameters.begin(), parameters.begin() + model->design_space().size());
}

Analysis ResolveAnalysis(std::shared_ptr<const Model> model, const AnalysisRequest& request,
                         const AnalysisKeys& keys) {
  Analysis a;
  a.model = std::move(model);
  const Model& m = *a.model;
  const auto names = m.ScenarioNames();
  a.scenario = request.scenario ? *request.scenario : (names.empty() ? "" : names.front());
  a.parameters = m.ScenarioParameters(a.scenario);
  for (const auto& [name, value] : request.set) m.Override(a.parameters, name, value);
  if (!request.set.empty()) {
    const std::string problem = m.LawViolation(a.parameters.data());
    if (!problem.empty()) throw UsageError(keys.set, problem);
  }
  a.protocol = m.protocol();
  a.protocol_given = m.spec().protocol_given || request.protocol || request.duration_s;
  a.speeds_given = m.spec().speeds_given || request.speeds;
  if (request.protocol) {
    // A steady model's protocol has no window; asked for a transient, it starts at 0.
    if (*request.protocol == Protocol::Kind::kTransient &&
        a.protocol.kind == Protocol::Kind::kSteady)
      a.protocol.start_s = 0;
    a.protocol.kind = *request.protocol;
  }
  if (request.duration_s) a.protocol.duration_s = *request.duration_s;
  // A window asked for where there is none: refused, not ignored (and never unchecked).
  if (request.duration_s && a.protocol.kind == Protocol::Kind::kSteady)
    throw UsageError(keys.duration,
                     "has no effect with the steady protocol (a periodic orbit has no window): "
                     "give the transient protocol too, or leave it out");
  FailIf(a.protocol.Check(), keys.duration);
  a.speeds = m.speeds();
  if (request.speeds) {
    a.speeds = *request.speeds;
    FailIf(a.speeds.Check(), keys.speeds);
  }
  a.solver.method = request.method;
  a.solver.integrator_tolerance = request.tolerance;
  FailIf(a.solver.Check(), keys.tolerance);
  if (const std::string mismatch = SolverMismatch(a.protocol, a.solver, m.physics());
      !mismatch.empty())
    throw UsageError(keys.solver, mismatch);
  // One rule for a free network: an explicit 'exact' is refused, never replaced (auto picks).
  if (a.protocol.kind == Protocol::Kind::kTransient && a.solver.method == TransientMethod::kExact &&
      m.physics() == NetworkPhysics::kLinear && m.FindFreeParts(a.parameters.data()).count > 0)
    throw UsageError(keys.solver, ExactOnFreeNetwork());
  return a;
}

}  // namespace torsion
