/// @file
/// Exact transient statistics of a linear network, in closed form.
///
/// From zero relative state (no twist, every wheel at the engine's mean speed), the state is
///   x(t) = x_static + Σ_h Re(X_h e^{iΩ_h t}) + Σ_k v_k C_k e^{λ_k t},
/// with λ_k, v_k the eigenpairs of the state matrix and C_k fixed by x(0) = 0. Every output is
/// therefore a finite sum of exponentials, and its mean and mean square over a window [t0, t1]
/// are sums of ∫ e^{st} dt — no time stepping, exact to rounding. The eigen-decomposition is
/// done once per design and reused for every speed; per speed only the harmonic factors
/// 1/(±iΩ − λ_k) and a few window integrals change. Conjugate eigenpairs are folded (one
/// representative each), which halves the per-speed work.
///
/// When the eigenvector basis is ill-conditioned (nearly repeated or defective eigenvalues,
/// critical damping) the modal sums lose accuracy; Prepare() detects it (reciprocal condition
/// number of V) and the solver then uses VanLoanSolver for that design instead.
#pragma once

#include <complex>
#include <memory>
#include <vector>

#include "torsion/solver.hpp"

namespace torsion {

/// The exact transient solver of linear networks: the modal closed form of the statistics over the
/// window (see the file's description).
class ExactTransientSolver final : public ResponseSolver {
 public:
  /// Statistics over [start_s, start_s + duration_s].
  ExactTransientSolver(double start_s, double duration_s);
  ~ExactTransientSolver() override;

  bool Prepare(const Network& net) override;
  void Compute(double speed_rpm, SignalStats* stats) override;
  /// All speeds at once, structure-of-arrays over the speeds so the compiler vectorizes it.
  void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) override;
  /// From the eigenpairs' perturbation (transient_derivatives.hpp); false after a Van Loan
  /// fallback.
  bool ComputeGridDerivatives(int output, const std::vector<Network>& tangents,
                              const std::vector<double>& speeds_rpm, SignalStats* stats,
                              double* std_derivatives) override;

  /// True if the last Prepare() fell back to the Van Loan method.
  bool used_fallback() const;
  /// Below this reciprocal condition number of V the modal sums are not trusted.
  static constexpr double kMinEigenvectorRcond = 1e-9;

 private:
  struct Impl;  ///< the modal products and the per-speed scratch (transient.cpp)
  std::unique_ptr<Impl> impl_;
};

/// ∫_{t0}^{t0+D} e^{s t} dt, accurate also for |s·D| ≪ 1 (where e^{sD} − 1 cancels).
std::complex<double> WindowIntegral(std::complex<double> s, double t0, double duration);

}  // namespace torsion
