/// @file
/// The periodic steady state of a network with coupling laws, by shooting: the unknown is the
/// state x₀ at a forcing period's start, the residual Φ_P(x₀) − x₀, and Newton's matrix the
/// monodromy ∂Φ_P/∂x₀ − I. Piecewise-linear laws (stages, backlash, Coulomb friction): Φ_P is
/// the exact march, event by event, and the monodromy is carried exactly through it (the
/// pieces' transition matrices and the saltation matrix at every event: piecewise_march.hpp) —
/// no harmonic truncation. Smooth laws (tanh, LuGre): Φ_P is the CVODES integration and the
/// monodromy comes from its forward sensitivities (smooth_march.hpp). States are deviations from
/// the static state.
///
/// Per speed, stable orbits of period ≤ 4P are sought from every start in turn, and the first
/// found is the answer:
///  1. the previous speed's orbit (its period; moved on by a secant along the grid);
///  2. the motion marched on from there until it repeats: blocks of periods, each followed by
///     the change of the state over 1 … 4 periods, while that change keeps shrinking (a slowly
///     decaying transient after a jump off a fold, or a passage near the orbit that vanished
///     there, is not chaos); Newton whenever the motion repeats to 1e-3, then P … 4P from where
///     the march stopped. A march whose finite-time Lyapunov estimate grows (a chaotic rattle)
///     stops early.
/// Newton stops at its step tolerance, or where the period map's own noise leaves it (an
/// integrated map: its steps no longer shrink, and are below 1e-7). The Floquet multipliers are
/// the monodromy's eigenvalues (a free part's rigid motion left out: floquet.hpp); an orbit with
/// max |μ| > 1 is unstable and not the steady state. Where no stable orbit is found, the speed
/// is aperiodic and its statistics those of a window of periods grown (doubled) until its two
/// halves agree to kWindowTolerance (or kMaxWindowPeriods is reached: the agreement reached is
/// reported): never a number taken from an unstable or unconverged orbit.
#pragma once

#include <string>
#include <vector>

#include "torsion/solver.hpp"

namespace torsion {

/// How a speed's periodic orbit was found.
struct OrbitStatus {
  /// How the orbit was found; in this order: counts index it.
  enum class Kind { kPeriodic, kSubharmonic, kAperiodic };
  Kind kind = Kind::kPeriodic;  ///< its kind
  int periods = 1;              ///< the orbit's period in forcing periods (subharmonic: 2 … 4)
  double floquet_max = 0.0;     ///< max |μ| of the orbit used; NaN for aperiodic
  int newton_iterations = 0;    ///< Newton iterations of the shooting
  /// Not reached from the previous speed's orbit: the motion changed branch (a jump off a fold,
  /// into or out of a subharmonic or aperiodic range). Never at a grid's first speed.
  bool jump = false;
  int settle_periods = 0;  ///< forcing periods marched to settle before the orbit was found
  /// Aperiodic: the forcing periods its statistics are taken over, and how far the statistics
  /// of the window's two halves differ (the largest over the outputs of |Δmean| and |Δstd|, as a
  /// fraction of the output's RMS). 0 for orbits.
  int window_periods = 0;
  double window_tolerance = 0.0;  ///< see window_periods
  /// "periodic", "subharmonic:K", "aperiodic": the sweep's `orbit` column.
  std::string Name() const;
};

/// The periodic steady state of a network with coupling laws, by shooting (exact for
/// piecewise-linear laws, CVODES for smooth ones), with its Floquet stability; subharmonics and
/// aperiodic motion recognized.
class PeriodicOrbitSolver final : public ResponseSolver {
 public:
  static constexpr int kMaxPeriods = 4;  ///< subharmonic orbits tried up to 4P
  /// the most forcing periods marched to settle before shooting is given up
  static constexpr int kMaxSettlePeriods = 3000;
  /// an aperiodic speed's statistics: over a window of at least kAperiodicPeriods forcing
  /// periods, doubled until its halves agree to kWindowTolerance or it reaches kMaxWindowPeriods
  static constexpr int kAperiodicPeriods = 200;
  static constexpr int kMaxWindowPeriods = 6400;    ///< see kAperiodicPeriods
  static constexpr double kWindowTolerance = 0.01;  ///< see kAperiodicPeriods

  /// `integrator_tolerance`: CVODES's relative tolerance for smooth laws (tanh, LuGre), whose
  /// period map is integrated; piecewise-linear laws are marched exactly.
  explicit PeriodicOrbitSolver(double integrator_tolerance = 1e-8);
  bool Prepare(const Network& net) override;
  void Compute(double speed_rpm, SignalStats* stats) override;
  /// Speed after speed, each orbit started from the previous speed's (continuation along the
  /// grid): the grid's order matters, its split over threads does not (one grid per call).
  void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) override;
  /// Per speed of the last Compute() (one) or ComputeGrid().
  const std::vector<OrbitStatus>* speed_statuses() const override { return &statuses_; }
  /// After Prepare(), before computing: the orbits' Fourier coefficients at these orders are
  /// taken too (exact for piecewise-linear laws, integrated for smooth ones). Throws
  /// std::invalid_argument for an order no harmonic of the network excites.
  void SetOrders(const std::vector<double>& orders);
  /// Per speed, (output, order): the output's order-q part is Re(Y·e^{iqΩt}), Y = (2/T)·∫(y − r)·
  /// e^{−iqΩt} dt over the orbit's period T (an aperiodic speed: over the periods marched).
  const std::vector<Eigen::MatrixXcd>& order_parts() const { return order_parts_; }

 private:
  double tolerance_;
  const Network* net_ = nullptr;
  int states_ = 0;         ///< the orbit's unknowns
  Eigen::MatrixXd rigid_;  ///< the rigid states of its free parts (floquet.hpp)
  std::vector<OrbitStatus> statuses_;
  std::vector<int> fourier_;  ///< the harmonic whose state carries each order of SetOrders()
  std::vector<Eigen::MatrixXcd> order_parts_;
};

}  // namespace torsion
