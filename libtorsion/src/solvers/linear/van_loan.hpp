// Transient statistics by matrix exponentials (Van Loan, "Computing integrals involving the
// matrix exponential", IEEE TAC 1978). The forced network is made autonomous by adding the
// states 1, cos Ω_h t, sin Ω_h t; then over the window
//   ∫ z dt = cᵀ ∫ e^{Āτ}dτ s(t0),   ∫ z² dt = cᵀ (∫ e^{Āτ} s sᵀ e^{Āᵀτ} dτ) c,
// both blocks of the exponential of one augmented matrix. Exact, needs no eigenvectors, so it
// stays accurate for defective or nearly repeated eigenvalues; ~100× slower than the modal
// closed form. The exact solver's fallback and an independent check in the tests.
#pragma once

#include "torsion/solver.hpp"

namespace torsion {

class VanLoanSolver final : public ResponseSolver {
 public:
  VanLoanSolver(double start_s, double duration_s) : t0_(start_s), duration_(duration_s) {}
  bool Prepare(const Network& net) override;
  void Compute(double speed_rpm, SignalStats* stats) override;
  void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) override {
    ComputeSpeedBySpeed(*this, static_cast<int>(net_->outputs.size()), speeds_rpm, stats);
  }

 private:
  double t0_, duration_;
  const Network* net_ = nullptr;
  Eigen::MatrixXd a_;     // state matrix
  Eigen::VectorXd b0_;    // mean forcing, state form
  Eigen::MatrixXd rows_;  // output rows over x, one per output
  Eigen::VectorXd static_output_;
  double decay_ = 0.0;  // fastest decay rate max|Re λ| [1/s]
};

}  // namespace torsion
