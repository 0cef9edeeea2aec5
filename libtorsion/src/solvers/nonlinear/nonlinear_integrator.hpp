// The integrator for networks with coupling laws: SUNDIALS CVODES (BDF, dense Newton with the
// laws' analytic Jacobians), with every kink and switch of a law located as an event — a twist
// crossing a stage break or a gap edge, a Coulomb slip rate reaching zero, a stuck coupling's
// torque reaching ±T_s, a LuGre slip rate changing sign — and the integration restarted there.
// Between events the right-hand side is smooth, so the error control holds to the tolerance.
// Coulomb friction is true stick–slip: a stuck coupling is a constraint (its twist rate stays
// zero) whose torque is solved for, not a smoothed sign. Window statistics are CVODES
// quadratures under error control.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "torsion/solver.hpp"

namespace torsion {

class NonlinearIntegratorSolver final : public ResponseSolver {
 public:
  NonlinearIntegratorSolver(double start_s, double duration_s, double tolerance);
  ~NonlinearIntegratorSolver() override;
  bool Prepare(const Network& net) override;
  // stats are NaN when the integration fails (too many events, a step-size collapse).
  void Compute(double speed_rpm, SignalStats* stats) override;
  void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) override;
  long steps() const;   // of the last Compute()
  long events() const;  // of the last Compute()

 private:
  double start_, duration_, tolerance_;
  const Network* net_ = nullptr;
  long steps_ = 0, events_ = 0;
};

// Energy of the relative motion over [0, t] from zero relative state: the work of the engine's
// torques, the work the dampers and the friction absorbed (dissipated, or held by LuGre
// bristles), friction's share of it, and the energy stored (kinetic + springs).
// input_work = absorbed + stored is the balance a correct integration keeps.
struct EnergyAccount {
  double input_work = 0.0;
  double absorbed = 0.0;
  double friction_work = 0.0;
  double stored = 0.0;
};

struct NonlinearHistory {
  std::vector<double> time_s;
  std::vector<std::vector<double>> outputs;  // outputs[o][i] at time_s[i]
  std::vector<EnergyAccount> energy;         // at time_s[i]
  long events = 0;
  bool ok = true;
};

// Outputs (and the energy account) sampled every `step_s` over [0, end_s], from zero relative
// state; `progress` as SimulateTimeHistory's.
NonlinearHistory SimulateNonlinear(const Network& net, double speed_rpm, double end_s,
                                   double step_s, double tolerance = 1e-9,
                                   const std::function<void(double done)>& progress = {});

}  // namespace torsion
