// The modal decomposition of a linear network's state matrix A = [0 I; −M⁻¹K −M⁻¹C]: the
// eigenvalues λ, the right eigenvectors V (columns of unit length) and the left ones W = V⁻¹
// (rows), and the reciprocal condition number 1/(‖V‖₁‖W‖₁) by which the exact solver decides
// whether modal sums can be trusted.
#pragma once

#include <Eigen/Dense>

#include "torsion/network.hpp"

namespace torsion {

struct StateModes {
  Eigen::VectorXcd lambda;
  Eigen::MatrixXcd v, w;
  double rcond = 0.0;
};

// false: the decomposition failed or V is singular. `a` is net.StateMatrix().
bool DecomposeState(const Network& net, const Eigen::MatrixXd& a, StateModes& modes);

}  // namespace torsion
