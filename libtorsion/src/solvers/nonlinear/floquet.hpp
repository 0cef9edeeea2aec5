// Floquet multipliers of a periodic orbit (internal): the monodromy's eigenvalues, without
// those of the rigid-body motion of a network's free parts. A free part turned as a whole
// (θ + φ, φ a rigid mode) moves on an orbit of its own, and, where no damper holds it, so does
// one turning at a constant extra speed (its angle drifting): the monodromy keeps the subspace
// of those states, with multipliers 1. The elastic motion's multipliers are those of the
// monodromy on the quotient, which tell whether the orbit is stable.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>

#include "torsion/network.hpp"

namespace torsion::internal {

// An orbit is stable when no multiplier leaves the unit circle by more than this (a coupling
// stuck all period has a multiplier of 1, to rounding).
constexpr double kStableMargin = 1e-6;

// Orthonormal columns spanning the rigid states among `states` ([θ; θ̇], then any LuGre
// bristles): [φ; 0] for every rigid mode φ, and [0; φ] where no damper acts on it.
inline Eigen::MatrixXd RigidStates(const Network& net, int states) {
  const int n = net.dofs();
  const Eigen::MatrixXd modes = net.RigidModes();
  Eigen::MatrixXd basis(states, 2 * modes.cols());
  int columns = 0;
  for (int k = 0; k < modes.cols(); ++k) {
    basis.col(columns).setZero();
    basis.col(columns++).head(n) = modes.col(k);
    if ((net.C * modes.col(k)).norm() <= 1e-12 * std::max(net.C.norm(), 1e-300)) {
      basis.col(columns).setZero();
      basis.col(columns++).segment(n, n) = modes.col(k);
    }
  }
  if (columns == 0) return Eigen::MatrixXd::Zero(states, 0);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis.leftCols(columns));
  return qr.householderQ() * Eigen::MatrixXd::Identity(states, columns);
}

// The multipliers of the elastic motion: the eigenvalues of the monodromy on the complement of
// `rigid`, largest modulus first.
inline Eigen::VectorXcd ElasticMultipliers(const Eigen::MatrixXd& monodromy,
                                           const Eigen::MatrixXd& rigid) {
  const int m = static_cast<int>(monodromy.rows()), r = static_cast<int>(rigid.cols());
  Eigen::VectorXcd mu;
  if (r == 0) {
    mu = monodromy.eigenvalues();
  } else if (r < m) {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(rigid);
    const Eigen::MatrixXd q = qr.householderQ();
    const Eigen::MatrixXd complement = q.rightCols(m - r);
    // The rigid subspace is invariant: in the basis [rigid, complement] the monodromy is block
    // upper triangular, its lower block the map on the quotient.
    const Eigen::MatrixXd quotient = complement.transpose() * monodromy * complement;
    mu = quotient.eigenvalues();
  }
  std::sort(mu.begin(), mu.end(), [](const std::complex<double>& a, const std::complex<double>& b) {
    return std::abs(a) > std::abs(b);
  });
  return mu;
}

// The largest |μ| of the elastic motion (0 for a network that is all rigid motion).
inline double ElasticFloquetMax(const Eigen::MatrixXd& monodromy, const Eigen::MatrixXd& rigid) {
  const Eigen::VectorXcd mu = ElasticMultipliers(monodromy, rigid);
  return mu.size() == 0 ? 0.0 : std::abs(mu(0));
}

}  // namespace torsion::internal
