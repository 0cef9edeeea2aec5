#include "torsion/response_solver.hpp"

#include "torsion/integrator.hpp"
#include "torsion/steady_state.hpp"
#include "torsion/transient.hpp"
#include "torsion/van_loan.hpp"

namespace torsion {

void ComputeSpeedBySpeed(ResponseSolver& solver, int outputs, const std::vector<double>& speeds_rpm,
                         SignalStats* stats) {
  for (std::size_t i = 0; i < speeds_rpm.size(); ++i)
    solver.Compute(speeds_rpm[i], stats + i * outputs);
}

std::optional<Violation> SolverOptions::Check() const {
  // The tolerance is the integrator's; the other methods do not read it.
  if (method == TransientMethod::kIntegrator &&
      !(integrator_tolerance >= 1e-14 && integrator_tolerance <= 1e-2))
    return Violation{"integrator_tolerance", "1e-14 <= tolerance <= 1e-2",
                     ShortestText(integrator_tolerance)};
  return std::nullopt;
}

bool SolverOptions::IsValid(std::string* error) const {
  return NoViolation(Check(), "SolverOptions", error);
}

std::unique_ptr<ResponseSolver> MakeResponseSolver(const Protocol& protocol,
                                                   const SolverOptions& options) {
  if (protocol.kind == Protocol::Kind::kSteady) return std::make_unique<SteadyStateSolver>();
  switch (options.method) {
    case TransientMethod::kVanLoan:
      return std::make_unique<VanLoanSolver>(protocol.start_s, protocol.duration_s);
    case TransientMethod::kIntegrator:
      return std::make_unique<IntegratorSolver>(protocol.start_s, protocol.duration_s,
                                                options.integrator_tolerance);
    case TransientMethod::kExact: break;
  }
  return std::make_unique<ExactTransientSolver>(protocol.start_s, protocol.duration_s);
}

}  // namespace torsion
