/// @file
/// Gauss quadrature rules for expectations: E[g(X)] ≈ Σ_l w_l g(x_l), with Σ w_l = 1.
/// Nodes and weights by the Golub–Welsch method (eigenvalues of the Jacobi matrix), exact for
/// polynomials of degree ≤ 2n − 1.
#pragma once

#include <vector>

namespace torsion {

/// A quadrature rule: ∫ f ≈ Σ weights·f(nodes).
struct QuadratureRule {
  std::vector<double> nodes;    ///< the nodes
  std::vector<double> weights;  ///< the weights
};

/// X ~ N(0, 1): Gauss–Hermite for the probabilists' weight e^{−x²/2}/√(2π).
QuadratureRule GaussHermite(int n);
/// X ~ U(a, b): Gauss–Legendre, composite over `intervals` equal parts of [a, b].
QuadratureRule GaussLegendre(int n, double a, double b, int intervals = 1);

}  // namespace torsion
