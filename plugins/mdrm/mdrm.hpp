// Global sensitivity by the multiplicative dimensional reduction method (M-DRM; Zhang & Pandey,
// "Multiplicative dimensional reduction method for uncertainty quantification", Struct. Safety
// 2013), the reference paper's eq. 11. F is approximated by a product of one-variable cuts
// through the cut point c, so with α_j = E[F(d_j, c_−j)] and β_j = E[F(d_j, c_−j)²] (Gauss
// quadrature along parameter j):
//   total index        S_i^T = (1 − α_i²/β_i) / (1 − Π_j α_j²/β_j)          (eq. 11)
//   first-order index  S_i   = (β_i/α_i² − 1) / (Π_j β_j/α_j² − 1)
// Exact for products of one-variable functions (given exact quadrature). k·N + 1 evaluations.
// Inputs: normal (mean nominal, sd cov·|nominal|, Gauss–Hermite, not clipped to the bounds) or
// uniform within the bounds (Gauss–Legendre). A cut point where F ≈ 0, or a cut with α_j ≈ 0,
// makes the ratios meaningless: that objective's indices are NaN and a warning says why.
#pragma once

#include "torsion/plugin.hpp"

namespace torsion {

class Mdrm final : public SensitivityMethod {
 public:
  SensitivityResult Analyze(const Problem& problem,
                            const SensitivityOptions& options) const override;
};

void RegisterMdrm(PluginRegistry& registry);

}  // namespace torsion
