#include "analysis_setup.hpp"

#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"

namespace torsion::python {
namespace {

void FailIf(const std::optional<Violation>& violation, const std::string& keyword) {
  if (violation) throw ViolationError(*violation, SourceMark{}, keyword);
}

}  // namespace

AnalysisSetup Resolve(std::shared_ptr<const Model> model, const SetupKeywords& keywords) {
  AnalysisSetup setup;
  setup.model = std::move(model);
  const Model& m = *setup.model;
  const auto names = m.ScenarioNames();
  setup.scenario = keywords.scenario ? *keywords.scenario : (names.empty() ? "" : names.front());
  setup.parameters = m.ScenarioParameters(setup.scenario);
  for (const auto& [name, value] : keywords.set) m.Override(setup.parameters, name, value);
  if (!keywords.set.empty()) {
    const std::string problem = m.LawViolation(setup.parameters.data());
    if (!problem.empty()) throw ModelError(SourceMark{}, "set", problem);
  }
  setup.protocol = m.protocol();
  if (keywords.protocol) {
    const auto kind = Parse<Protocol::Kind>(*keywords.protocol);
    if (!kind)
      throw ModelError(
          SourceMark{}, "protocol",
          "expected " + NameList<Protocol::Kind>() + ", found '" + *keywords.protocol + "'");
    if (*kind == Protocol::Kind::kTransient && setup.protocol.kind == Protocol::Kind::kSteady)
      setup.protocol.start_s = 0;
    setup.protocol.kind = *kind;
  }
  if (keywords.duration) setup.protocol.duration_s = *keywords.duration;
  FailIf(setup.protocol.Check(), "duration");
  setup.speeds = m.speeds();
  if (keywords.speeds) {
    std::tie(setup.speeds.from_rpm, setup.speeds.to_rpm, setup.speeds.points) = *keywords.speeds;
    FailIf(setup.speeds.Check(), "speeds");
  }
  const auto method = Parse<TransientMethod>(keywords.solver);
  if (!method)
    throw ModelError(
        SourceMark{}, "solver",
        "expected " + NameList<TransientMethod>() + ", found '" + keywords.solver + "'");
  setup.solver.method = *method;
  setup.solver.integrator_tolerance = keywords.tolerance;
  FailIf(setup.solver.Check(), "tolerance");
  const std::string mismatch = SolverMismatch(setup.protocol, setup.solver, m.physics());
  if (!mismatch.empty()) throw ModelError(SourceMark{}, "solver", mismatch);
  return setup;
}

}  // namespace torsion::python
