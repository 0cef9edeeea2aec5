#include "torsion/quadrature.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace torsion {
namespace {

// Golub–Welsch: symmetric tridiagonal Jacobi matrix with zero diagonal and the given
// off-diagonal; nodes are its eigenvalues, weights the squared first eigenvector components.
QuadratureRule GolubWelsch(const Eigen::VectorXd& off_diagonal, int n) {
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) jacobi(i, i + 1) = jacobi(i + 1, i) = off_diagonal(i);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(jacobi);
  QuadratureRule rule;
  double total = 0;
  for (int i = 0; i < n; ++i) {
    rule.nodes.push_back(eigen.eigenvalues()(i));
    rule.weights.push_back(eigen.eigenvectors()(0, i) * eigen.eigenvectors()(0, i));
    total += rule.weights.back();
  }
  for (double& w : rule.weights) w /= total;
  return rule;
}

}  // namespace

QuadratureRule GaussHermite(int n) {
  Eigen::VectorXd b(std::max(n - 1, 1));
  for (int k = 1; k < n; ++k)
    b(k - 1) = std::sqrt(static_cast<double>(k));  // He_{k+1} = x He_k − k He_{k−1}
  return GolubWelsch(b, n);
}

QuadratureRule GaussLegendre(int n, double a, double b, int intervals) {
  Eigen::VectorXd off(std::max(n - 1, 1));
  for (int k = 1; k < n; ++k) off(k - 1) = k / std::sqrt(4.0 * k * k - 1.0);
  const QuadratureRule unit = GolubWelsch(off, n);  // on [−1, 1], weights summing to 1
  QuadratureRule rule;
  const double width = (b - a) / intervals;
  for (int part = 0; part < intervals; ++part) {
    const double centre = a + (part + 0.5) * width;
    for (int l = 0; l < n; ++l) {
      rule.nodes.push_back(centre + 0.5 * width * unit.nodes[l]);
      rule.weights.push_back(unit.weights[l] / intervals);
    }
  }
  return rule;
}

}  // namespace torsion
