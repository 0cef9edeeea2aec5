#include "torsion/response_solver.hpp"

#include <stdexcept>

#include "analyses/speed_by_speed_solver.hpp"
#include "solvers/linear/van_loan.hpp"
#include "solvers/nonlinear/nonlinear_integrator.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/event_driven.hpp"
#include "torsion/integrator.hpp"
#include "torsion/periodic_orbit.hpp"
#include "torsion/steady_state.hpp"
#include "torsion/transient.hpp"

namespace torsion {

std::string SolverMismatch(const Protocol& protocol, const SolverOptions& options,
                           NetworkPhysics physics) {
  if (physics == NetworkPhysics::kLinear) return "";
  if (protocol.kind == Protocol::Kind::kSteady) return "";
  if (options.method == TransientMethod::kVanLoan)
    return "the vanloan solver needs a linear model; this one has coupling laws (stages, "
           "backlash or friction): use the solver 'auto', 'exact' or 'integrator'";
  if (options.method == TransientMethod::kExact && physics == NetworkPhysics::kSmooth)
    return "no exact solver for tanh or LuGre friction (not piecewise linear): use the solver "
           "'auto' or 'integrator'";
  return "";
}

std::string ExactOnFreeNetwork() {
  return "the exact solver is the modal closed form, which needs every part of the network held "
         "by a spring: a part that turns freely has a rigid-body mode (a double zero eigenvalue) "
         "without a basis of eigenvectors; 'auto' chooses what fits (Van Loan's matrix "
         "exponentials for responses, as exact: 'vanloan'; the integrator for time histories)";
}

bool ReadsIntegratorTolerance(const Protocol& protocol, const SolverOptions& options,
                              NetworkPhysics physics) {
  if (physics == NetworkPhysics::kSmooth) return true;
  return protocol.kind == Protocol::Kind::kTransient &&
         options.method == TransientMethod::kIntegrator;
}

namespace {

std::unique_ptr<ResponseSolver> MakeSolverOfOneNetwork(const Protocol& protocol,
                                                       const SolverOptions& options,
                                                       NetworkPhysics physics) {
  if (const std::string mismatch = SolverMismatch(protocol, options, physics); !mismatch.empty())
    throw std::invalid_argument(mismatch);
  if (protocol.kind == Protocol::Kind::kSteady && physics != NetworkPhysics::kLinear)
    return std::make_unique<PeriodicOrbitSolver>(options.integrator_tolerance);
  if (protocol.kind == Protocol::Kind::kSteady) return std::make_unique<SteadyStateSolver>();
  if (physics != NetworkPhysics::kLinear && ReadsIntegratorTolerance(protocol, options, physics))
    return std::make_unique<NonlinearIntegratorSolver>(protocol.start_s, protocol.duration_s,
                                                       options.integrator_tolerance);
  if (physics == NetworkPhysics::kPiecewiseLinear)
    return std::make_unique<EventDrivenSolver>(protocol.start_s, protocol.duration_s);
  switch (options.method) {
    case TransientMethod::kVanLoan:
      return std::make_unique<VanLoanSolver>(protocol.start_s, protocol.duration_s);
    case TransientMethod::kIntegrator:
      return std::make_unique<IntegratorSolver>(protocol.start_s, protocol.duration_s,
                                                options.integrator_tolerance);
    case TransientMethod::kAuto:
    case TransientMethod::kExact: break;
  }
  return std::make_unique<ExactTransientSolver>(protocol.start_s, protocol.duration_s);
}

}  // namespace

std::unique_ptr<ResponseSolver> MakeResponseSolver(const Protocol& protocol,
                                                   const SolverOptions& options,
                                                   NetworkPhysics physics, bool speed_dependent) {
  auto solver = MakeSolverOfOneNetwork(protocol, options, physics);
  if (!speed_dependent) return solver;
  return std::make_unique<internal::SpeedBySpeedSolver>(std::move(solver));
}

}  // namespace torsion
