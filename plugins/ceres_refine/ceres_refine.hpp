// Local refinement of a Pareto front with Ceres (ε-constraint method). For each point with
// constraint value S = F̃2(point): minimize F̃1 subject to F̃2 ≤ S and the box bounds, by
// Ceres' bounded trust-region (Levenberg–Marquardt) solver.
//
// Residual formulation: F̃1 = Σ_i t_i with one non-negative term per speed (trapezoid weight ×
// std / T_m), so r_i = √(2 t_i) gives ½‖r‖² = F̃1 exactly, and Gauss–Newton sees 141 residuals
// instead of one. Derivatives: the problem's Jacobian of the terms (exact for linear models
// under the transient protocol, Evaluator::EvaluateTermsJacobian; central differences else).
//
// The constraint is handled exactly: F̃2 is linear, a·x = S, so one variable e (the one with the
// most room inside its bounds) is eliminated, x_e = (S − Σ_{i≠e} a_i x_i)/a_e, and the others
// keep their box bounds; x_e's own bounds are a penalty residual that is zero inside them. A
// refined point is kept only if it is no worse in both objectives, so refinement never makes
// the front worse.
#pragma once

#include "torsion/plugin.hpp"

namespace torsion {

class CeresRefiner final : public LocalRefiner {
 public:
  RefineResult Refine(const Problem& problem, const std::vector<ParetoPoint>& front,
                      const RefineOptions& options) const override;
};

void RegisterCeresRefine(PluginRegistry& registry);

}  // namespace torsion
