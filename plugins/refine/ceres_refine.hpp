// Front refinement (front_refinement.hpp) with Ceres' bounded trust-region Levenberg–Marquardt
// as the local solver: the objective F̃1 = Σ_i t_i, one non-negative term per speed (trapezoid
// weight × std / T_m), as ½‖r‖² with r_i = √(2 t_i), so Gauss–Newton sees 141 residuals
// instead of one; their Jacobian is the problem's (exact for linear models under the transient
// protocol, Evaluator::EvaluateTermsJacobian; central differences otherwise). The level
// a·x + b = S is kept exactly by eliminating one variable x_e (the one with the most room inside
// its bounds), x_e = (S − b − Σ_{i≠e} a_i x_i)/a_e; the others keep their box bounds and x_e's
// own are a penalty residual that is zero inside them.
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
