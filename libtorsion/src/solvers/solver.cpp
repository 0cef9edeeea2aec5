#include "torsion/solver.hpp"

namespace torsion {

void ComputeSpeedBySpeed(ResponseSolver& solver, int outputs, const std::vector<double>& speeds_rpm,
                         SignalStats* stats) {
  for (std::size_t i = 0; i < speeds_rpm.size(); ++i)
    solver.Compute(speeds_rpm[i], stats + i * outputs);
}

std::optional<Violation> SolverOptions::Check() const {
  // The tolerance is the integrator's (auto's, for models with tanh or LuGre friction).
  if (method == TransientMethod::kIntegrator || method == TransientMethod::kAuto)
    return DomainViolation(*this);
  return std::nullopt;
}

bool SolverOptions::IsValid(std::string* error) const {
  return NoViolation(Check(), "SolverOptions", error);
}

}  // namespace torsion
