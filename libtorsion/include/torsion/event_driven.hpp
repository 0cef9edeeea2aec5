/// @file
/// The event-driven exact solver for networks with piecewise-linear laws (stages, backlash,
/// Coulomb friction). Between events every regime is a linear time-invariant system under the
/// same constant and harmonic forcing; with the forcing as states (1, cos Ω_h t, sin Ω_h t) it is
/// autonomous, ζ̇ = Ā_r ζ, so the state follows exactly from matrix exponentials, and the window
/// integrals of every output and its square are Van Loan's integrals of the same exponentials.
/// Both are built per regime for pieces of 2^j·δ (δ = step/2⁴⁰) by doubling from a Taylor
/// start. Events — a twist crossing a break or a gap edge, a slip rate reaching zero, a stuck
/// coupling's torque reaching ±T_s — are located on the exact solution to δ (≈ 1e-15 s) by
/// dyadic descent: each step is at most an eighth of the shortest forcing and free period, and
/// a crossing and back within a step is caught from the cubic through the values and slopes at
/// its ends. Once the motion provably stays in its regime for the rest of the window (a stable
/// regime whose decaying transient and periodic forced response together cannot reach any
/// switching surface: regime_bound.hpp), the window is finished in closed form. Once the state
/// repeats over a forcing period (to 1e-12, with the convergence rate taken into account), the
/// periods left in the window are copies of that one: its sums are counted once per period.
/// No time stepping error: it agrees with the linear exact solver on laws that are linear in
/// fact, and with the event-locating integrator to the integrator's tolerance.
#pragma once

#include <vector>

#include "torsion/solver.hpp"

namespace torsion {

/// The exact solver of piecewise-linear networks (stages, backlash, Coulomb friction): linear flow
/// between events, each event located exactly.
class EventDrivenSolver final : public ResponseSolver {
 public:
  /// finish_in_closed_form: false walks every step to the window's end (to check the finish and
  /// the repeated periods). step_scale < 1 takes shorter steps (to tell a motion that is
  /// sensitive to rounding — chaotic rattling — by the change it makes).
  EventDrivenSolver(double start_s, double duration_s, bool finish_in_closed_form = true,
                    double step_scale = 1.0)
      : start_(start_s),
        duration_(duration_s),
        finish_in_closed_form_(finish_in_closed_form),
        step_scale_(step_scale) {}
  /// false for a network with tanh or LuGre friction (not piecewise linear).
  bool Prepare(const Network& net) override;
  /// stats are NaN if the events do not end (more than 10⁶ at one speed).
  void Compute(double speed_rpm, SignalStats* stats) override;
  void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) override;
  long events() const { return events_; }    ///< of the last Compute()
  long regimes() const { return regimes_; }  ///< distinct regimes met in the last Compute()
  /// When the last Compute() stopped walking: finished in closed form, or the periods from there
  /// repeated (the window's end if neither).
  double settled_at() const { return settled_at_; }
  long periods_repeated() const { return periods_repeated_; }  ///< forcing periods copied

 private:
  double start_, duration_;
  bool finish_in_closed_form_;
  double step_scale_;
  const Network* net_ = nullptr;
  long events_ = 0, regimes_ = 0, periods_repeated_ = 0;
  double settled_at_ = 0.0;
};

}  // namespace torsion
