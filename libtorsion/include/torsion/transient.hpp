// Exact transient statistics of a linear network, in closed form.
//
// From zero relative state (no twist, every wheel at the engine's mean speed), the state is
//   x(t) = x_static + Σ_h Re(X_h e^{iΩ_h t}) + Σ_k v_k C_k e^{λ_k t},
// with λ_k, v_k the eigenpairs of the state matrix and C_k fixed by x(0) = 0. Every output is
// therefore a finite sum of exponentials, and its mean and mean square over a window [t0, t1]
// are sums of ∫ e^{st} dt — no time stepping, exact to rounding. The eigen-decomposition is
// done once per design and reused for every speed; per speed only the harmonic factors
// 1/(±iΩ − λ_k) and a few window integrals change. Conjugate eigenpairs are folded (one
// representative each), which halves the per-speed work.
//
// When the eigenvector basis is ill-conditioned (nearly repeated or defective eigenvalues,
// critical damping) the modal sums lose accuracy; Prepare() detects it (reciprocal condition
// number of V) and the solver then uses VanLoanSolver for that design instead.
#pragma once

#include <complex>
#include <memory>
#include <vector>

#include "torsion/response_solver.hpp"

namespace torsion {

class VanLoanSolver;

class ExactTransientSolver final : public ResponseSolver {
 public:
  // Statistics over [start_s, start_s + duration_s].
  ExactTransientSolver(double start_s, double duration_s);
  ~ExactTransientSolver() override;

  bool Prepare(const LinearNetwork& net) override;
  void Compute(double speed_rpm, SignalStats* stats) override;
  void SetSpeedGrid(const std::vector<double>& speeds_rpm) override;
  // All speeds at once, structure-of-arrays over the speeds so the compiler vectorizes it.
  bool ComputeGrid(SignalStats* stats) override;

  // True if the last Prepare() fell back to the Van Loan method.
  bool used_fallback() const { return use_fallback_; }
  // Below this reciprocal condition number of V the modal sums are not trusted.
  static constexpr double kMinEigenvectorRcond = 1e-9;

 private:
  using Complex = std::complex<double>;
  double t0_, duration_;
  bool use_fallback_ = false;
  double rcond_ = 1.0;
  std::unique_ptr<VanLoanSolver> fallback_;

  int reps_ = 0, outputs_ = 0, harmonics_ = 0;
  std::vector<Complex> lambda_;       // representative eigenvalues (Im ≥ 0)
  std::vector<double> weight_;        // 2 for a conjugate pair, 1 for a real eigenvalue
  std::vector<Complex> exp_t0_, exp_d_;  // e^{λ t0}, e^{λ D}
  std::vector<Complex> mean_integral_;   // ∫ e^{λt} over the window
  std::vector<Complex> beta0_over_lambda_;  // (w_k·b0)/λ_k
  std::vector<Complex> beta_plus_, beta_minus_;  // [h][k]: w_k·b_h, w_k·conj(b_h)
  std::vector<Complex> gamma_;        // [o][k]: c_o·v_k
  std::vector<Complex> p_plus_, p_minus_;  // [o][h][k]: γ_ok·β±_hk
  std::vector<double> order_;         // harmonic orders
  std::vector<double> phi_;           // [2R×2R] real Gram matrix of the homogeneous part
  std::vector<double> static_output_;
  // Per-speed scratch (sized in Prepare, so Compute() never allocates).
  std::vector<Complex> d_plus_, d_minus_, e_plus_, e_minus_, c_, u_, y_;
  std::vector<double> xi_;
  // What depends on the speed and the window only, per harmonic: e^{iΩt0}, e^{iΩD},
  // ∫e^{iΩt}, ∫e^{i(Ω_h+Ω_g)t}, ∫e^{i(Ω_h−Ω_g)t}: for one speed by Compute(), for the
  // whole grid (as arrays_) by ComputeGrid().
  struct SpeedFactors {
    std::vector<Complex> rot_t0, rot_d, harmonic, sum, difference;
  };
  void FillSpeedFactors(double speed_rpm, int harmonics, SpeedFactors& f) const;
  void ComputeWith(double speed_rpm, const SpeedFactors& f, SignalStats* stats);
  std::vector<double> grid_orders_;  // the orders arrays_ was made for
  SpeedFactors single_;
  void EnsureGridTable();
  // The speed factors of the grid as arrays over the speeds ([h][speed] or [h·H + g][speed]).
  struct GridArrays {
    std::vector<double> omega, rot_t0_re, rot_t0_im, rot_d_re, rot_d_im, harmonic_re, harmonic_im;
    std::vector<double> sum_re, sum_im, difference_re, difference_im;
  } arrays_;
  // Scratch of ComputeGrid, sized once per grid and network shape.
  std::vector<double> c_re_, c_im_, dp_re_, dp_im_, dm_re_, dm_im_, ep_re_, ep_im_, em_re_, em_im_;
  std::vector<double> u_re_, u_im_, y_re_, y_im_, integral_, integral_sq_;
};

// ∫_{t0}^{t0+D} e^{s t} dt, accurate also for |s·D| ≪ 1 (where e^{sD} − 1 cancels).
std::complex<double> WindowIntegral(std::complex<double> s, double t0, double duration);

}  // namespace torsion
