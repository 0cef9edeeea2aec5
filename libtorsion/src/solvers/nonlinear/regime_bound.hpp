// RegimeBound (internal): proves that the motion stays in one regime for the rest of a window,
// so the event-driven solver can finish it in closed form. In a regime ζ̇ = a·ζ with
// ζ = [y; f] (y the mechanical states, f the forcing states 1, cos Ω_h t, sin Ω_h t), the
// constraints of stuck couplings fix part of y (their twists and zero twist rates: α = Wᵀy, as
// constant inputs); the rest, u = Tᵀy, obeys u̇ = Ã·u + B̃·[f; α]. If Ã is stable (every
// eigenvalue with negative real part), u is the periodic forced response P·[f; α] plus a
// transient w(t) = Σ_m c_m e^{λ_m t} v_m that only decays. A root function g then stays
// within q·[f; α] ± Σ_m |r_u·v_m|·|c_m| for all t ≥ 0, and q·[f; α] within its constant part
// ± Σ_h |(q_ch, q_sh)|; if that whole band keeps one sign, g never reaches zero.
// Regimes with a zero or undamped eigenvalue (a network floating inside a gap) are never
// proven: the solver walks them step by step.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace torsion::internal {

class RegimeBound {
 public:
  // a: the regime's matrix over ζ; roots: the root functions as rows over ζ; constraints: rows
  // over y whose values the regime keeps constant (its column count is y's size).
  RegimeBound(const Eigen::MatrixXd& a, const Eigen::MatrixXd& roots,
              const Eigen::MatrixXd& constraints);

  // False if the regime cannot be bounded (not stable, or eigenvectors too ill-conditioned).
  bool usable() const { return usable_; }
  // True if none of the root functions `active` can reach zero from ζ on, ever.
  bool NeverLeaves(const Eigen::Ref<const Eigen::VectorXd>& zeta,
                   const std::vector<int>& active) const;

 private:
  bool usable_ = false;
  int forcing_ = 0;             // the size of f
  Eigen::MatrixXd fixed_;       // W
  Eigen::MatrixXd free_;        // T
  Eigen::MatrixXd periodic_;    // P: the forced response u_p = P·[f; α]
  Eigen::MatrixXcd v_inv_;      // V⁻¹: modal coordinates of the transient
  Eigen::MatrixXd root_q_;      // q per root function, over [f; α]
  Eigen::MatrixXd root_modes_;  // |r_u·v_m| per root function and mode
};

}  // namespace torsion::internal
