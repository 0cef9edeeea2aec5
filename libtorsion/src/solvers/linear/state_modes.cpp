#include "solvers/linear/state_modes.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace torsion {
namespace {

using Complex = std::complex<double>;

// Eigenvalues and eigenvectors from Eigen's real Schur form. Fixed-size matrices for the common
// small networks: Eigen then unrolls the Householder steps and allocates nothing (Prepare() of
// psptsTMF, 6 states: 9.6 → 9.0 µs).
template <int N>
bool FixedEigen(const Eigen::MatrixXd& a, StateModes& modes) {
  const Eigen::EigenSolver<Eigen::Matrix<double, N, N>> eigen(a);
  if (eigen.info() != Eigen::Success) return false;
  modes.lambda = eigen.eigenvalues();
  modes.v = eigen.eigenvectors();
  return true;
}

bool Eigenpairs(const Eigen::MatrixXd& a, StateModes& modes) {
  switch (a.rows()) {
    case 2: return FixedEigen<2>(a, modes);
    case 4: return FixedEigen<4>(a, modes);
    case 6: return FixedEigen<6>(a, modes);
    case 8: return FixedEigen<8>(a, modes);
    default: break;
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(a);
  if (eigen.info() != Eigen::Success) return false;
  modes.lambda = eigen.eigenvalues();
  modes.v = eigen.eigenvectors();  // (computed anew on every call)
  return true;
}

// W = V⁻¹ from the symmetry of M, C and K: the eigenvectors are orthogonal in the symmetric
// form 𝒜 = [C M; M 0] of the first-order system, so W₀ = diag(1/v_kᵀ𝒜v_k)·Vᵀ𝒜 without a
// factorization. The computed eigenvectors are 𝒜-orthogonal only to ~1e-10 (the state mixes
// angles and speeds), so one Newton step W = W₀ + (I − W₀V)W₀ makes W the inverse of the V
// the sums use, to rounding. false where W₀ is far from that (nearly repeated eigenvalues).
bool SymmetricLeftEigenvectors(const Network& net, StateModes& modes) {
  const Eigen::MatrixXcd& v = modes.v;
  Eigen::MatrixXcd& w = modes.w;
  const int n = net.dofs(), ns = 2 * n;
  const auto top = v.topRows(n), bottom = v.bottomRows(n);
  w.resize(ns, ns);
  w.leftCols(n) = top.transpose() * net.C + bottom.transpose() * net.M;
  w.rightCols(n) = top.transpose() * net.M;
  for (int k = 0; k < ns; ++k) {
    const Complex norm = w.row(k) * v.col(k);
    if (norm == 0.0) return false;
    w.row(k) /= norm;
  }
  Eigen::MatrixXcd residual = -w * v;
  residual.diagonal().array() += 1.0;
  if (!(residual.cwiseAbs().maxCoeff() <= 1e-6)) return false;
  w += residual * w;
  return true;
}

}  // namespace

bool DecomposeState(const Network& net, const Eigen::MatrixXd& a, StateModes& modes) {
  if (!Eigenpairs(a, modes)) return false;
  if (SymmetricLeftEigenvectors(net, modes)) {
    modes.rcond = 1.0 / (modes.v.cwiseAbs().colwise().sum().maxCoeff() *
                         modes.w.cwiseAbs().colwise().sum().maxCoeff());
    return std::isfinite(modes.rcond);
  }
  // Nearly repeated eigenvalues: W by LU, and the rcond check decides.
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(modes.v);
  modes.rcond = lu.rcond();
  if (!std::isfinite(modes.rcond)) return false;
  modes.w = lu.inverse();
  return true;
}

}  // namespace torsion
