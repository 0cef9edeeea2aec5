/// @file
/// ResponseSolver: statistics (mean, std) of a network's outputs under one protocol, at one
/// engine speed or over a whole speed grid. Prepare() does the per-design work (an
/// eigen-decomposition, say) once; Compute() and ComputeGrid() then give the statistics.
/// A solver keeps a reference to the network it was prepared with: the network must live until
/// the last Compute() or ComputeGrid() before the next Prepare(). One instance per thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"
#include "torsion/network.hpp"
#include "torsion/option_fields.hpp"

namespace torsion {

struct OrbitStatus;  ///< periodic_orbit.hpp

class ResponseSolver {
 public:
  virtual ~ResponseSolver() = default;
  /// false: the design cannot be solved (non-finite matrices, failed decomposition).
  virtual bool Prepare(const Network& net) = 0;
  /// stats[o] for every output o of the prepared network at one speed.
  virtual void Compute(double speed_rpm, SignalStats* stats) = 0;
  /// stats[i * outputs + o] at every speed i of the grid. An evaluator gives the same grid for
  /// every design, so what depends on the grid alone may be tabulated on the first call.
  virtual void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) = 0;
  /// Output `output`'s stats at every speed (stats[i]) and the exact derivatives of its std
  /// along tangent networks (std_derivatives[i·P + j]; tangents[j] is ∂network/∂p_j at the
  /// prepared design: only its M, C, K, torques and output rows are read). false: this solver,
  /// or this design, has no exact derivatives (the caller then differentiates numerically).
  virtual bool ComputeGridDerivatives(int /*output*/, const std::vector<Network>& /*tangents*/,
                                      const std::vector<double>& /*speeds_rpm*/,
                                      SignalStats* /*stats*/, double* /*std_derivatives*/) {
    return false;
  }
  /// Per speed of the last Compute() or ComputeGrid(), how the steady state was found (a
  /// periodic orbit, its stability); null for solvers that do not shoot.
  virtual const std::vector<OrbitStatus>* speed_statuses() const { return nullptr; }
};

/// ComputeGrid() as Compute() at one speed after the other, for solvers with no faster way.
void ComputeSpeedBySpeed(ResponseSolver& solver, int outputs, const std::vector<double>& speeds_rpm,
                         SignalStats* stats);

/// How transient statistics are computed. All agree on linear networks (tests).
enum class TransientMethod {
  kAuto,        ///< exact where the physics allows it, else the integrator
  kExact,       ///< linear: modal closed form (transient.hpp), Van Loan where eigenvectors are
                ///< ill-conditioned; piecewise-linear laws: event-driven (event_driven.hpp)
  kVanLoan,     ///< matrix exponentials (van_loan.hpp): exact, slower, no eigenvectors needed
  kIntegrator,  ///< time stepping with error control: Dormand–Prince for linear networks
                ///< (integrator.hpp), CVODES with events for coupling laws
                ///< (nonlinear_integrator.hpp)
};

/// The transient solver and the integrator's tolerance (torsion-sim's --solver, --tolerance).
struct SolverOptions {
  TransientMethod method = TransientMethod::kAuto;  ///< which solver
  double integrator_tolerance = 1e-8;  ///< relative; the absolute one is scaled from it

  /// torsion-sim's --solver and --tolerance, Python's solver= and tolerance= (option_fields.hpp).
  template <typename Self, typename Visit>
  static void Fields(Self& o, Visit&& visit) {
    visit(o.method,
          OptionInfo{"solver", Domain::Any(),
                     "transient solver: auto (exact where the physics allows: closed form for "
                     "linear models, event-driven for stages, backlash, Coulomb friction; else "
                     "the integrator) | exact | vanloan | integrator"});
    visit(o.integrator_tolerance,
          OptionInfo{"tolerance", Domain::Closed(1e-14, 1e-2), "integrator relative tolerance"});
  }
  /// The tolerance's domain where it is read (the integrator's, auto's for smooth laws).
  std::optional<Violation> Check() const;
  bool IsValid(std::string* error) const;  ///< false with Check()'s message
};

/// The solvers' names: "auto", "exact", "vanloan", "integrator".
template <>
struct EnumNames<TransientMethod> {
  /// each solver with its name
  static constexpr std::pair<TransientMethod, const char*> kTable[] = {
      {TransientMethod::kAuto, "auto"},
      {TransientMethod::kExact, "exact"},
      {TransientMethod::kVanLoan, "vanloan"},
      {TransientMethod::kIntegrator, "integrator"}};
};

}  // namespace torsion
