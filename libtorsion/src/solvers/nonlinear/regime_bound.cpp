#include "solvers/nonlinear/regime_bound.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace torsion::internal {

RegimeBound::RegimeBound(const Eigen::MatrixXd& a, const Eigen::MatrixXd& roots,
                         const Eigen::MatrixXd& constraints) {
  const int s = static_cast<int>(constraints.cols()), nf = static_cast<int>(a.rows()) - s;
  forcing_ = nf;
  // y = W·α + T·u: α = Wᵀy spans what the constraints fix, T the motion left free.
  if (constraints.rows() > 0) {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(constraints.transpose());
    const Eigen::MatrixXd q = qr.householderQ();
    fixed_ = q.leftCols(qr.rank());
    free_ = q.rightCols(s - qr.rank());
  } else {
    fixed_ = Eigen::MatrixXd::Zero(s, 0);
    free_ = Eigen::MatrixXd::Identity(s, s);
  }
  // u̇ = Tᵀ·A·T·u + Tᵀ·[B, A·W]·[f; α]: α joins the forcing as constant inputs.
  const int nu = static_cast<int>(free_.cols()), ni = nf + static_cast<int>(fixed_.cols());
  const Eigen::MatrixXd big_a = free_.transpose() * a.topLeftCorner(s, s) * free_;
  Eigen::MatrixXd b(nu, ni), f = Eigen::MatrixXd::Zero(ni, ni);
  b << free_.transpose() * a.topRightCorner(s, nf),
      free_.transpose() * a.topLeftCorner(s, s) * fixed_;
  f.topLeftCorner(nf, nf) = a.bottomRightCorner(nf, nf);

  Eigen::EigenSolver<Eigen::MatrixXd> eigen(big_a);
  if (eigen.info() != Eigen::Success) return;
  const Eigen::VectorXcd lambda = eigen.eigenvalues();
  const double scale = std::max(1.0, lambda.cwiseAbs().maxCoeff());
  if (nu > 0 && lambda.real().maxCoeff() >= -1e-9 * scale) return;  // a mode that does not decay
  const Eigen::MatrixXcd v = eigen.eigenvectors();
  v_inv_ = v.partialPivLu().inverse();
  const double condition =
      v.cwiseAbs().colwise().sum().maxCoeff() * v_inv_.cwiseAbs().colwise().sum().maxCoeff();
  if (!std::isfinite(condition) || condition > 1e10) return;
  // A·P − P·F = −B as one linear system in vec(P): (I ⊗ A − Fᵀ ⊗ I)·vec(P) = −vec(B). A stable
  // A and the inputs' imaginary spectrum share no eigenvalue, so it is regular.
  Eigen::MatrixXd sylvester = Eigen::MatrixXd::Zero(nu * ni, nu * ni);
  for (int j = 0; j < ni; ++j) {
    sylvester.block(j * nu, j * nu, nu, nu) += big_a;
    for (int i = 0; i < ni; ++i)
      sylvester.block(j * nu, i * nu, nu, nu).diagonal().array() -= f(i, j);
  }
  const Eigen::VectorXd vec_p =
      sylvester.partialPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(b.data(), nu * ni));
  periodic_ = Eigen::Map<const Eigen::MatrixXd>(vec_p.data(), nu, ni);
  const Eigen::MatrixXd root_u = roots.leftCols(s) * free_;
  root_q_.resize(roots.rows(), ni);
  root_q_ << roots.rightCols(nf), roots.leftCols(s) * fixed_;
  root_q_ += root_u * periodic_;
  root_modes_ = (root_u.cast<std::complex<double>>() * v).cwiseAbs();
  usable_ = periodic_.allFinite() && root_q_.allFinite() && root_modes_.allFinite();
}

bool RegimeBound::NeverLeaves(const Eigen::Ref<const Eigen::VectorXd>& zeta,
                              const std::vector<int>& active) const {
  if (!usable_) return false;
  const int s = static_cast<int>(free_.rows()), nf = forcing_;
  Eigen::VectorXd inputs(periodic_.cols());
  inputs << zeta.tail(nf), fixed_.transpose() * zeta.head(s);
  const Eigen::VectorXd w = free_.transpose() * zeta.head(s) - periodic_ * inputs;
  const Eigen::VectorXd modal = (v_inv_ * w.cast<std::complex<double>>()).cwiseAbs();
  for (int k : active) {
    // The constant part of g's band and its half width.
    const double centre =
        std::abs(root_q_(k, 0) +
                 root_q_.row(k).tail(inputs.size() - nf).dot(inputs.tail(inputs.size() - nf)));
    double reach = root_modes_.row(k).dot(modal);
    for (int h = 1; h + 1 < nf; h += 2) reach += std::hypot(root_q_(k, h), root_q_(k, h + 1));
    // A margin far above the rounding of P, V⁻¹ and the sums above.
    if (centre - reach <= 1e-6 * (centre + reach)) return false;
  }
  return true;
}

}  // namespace torsion::internal
