// Front refinement (front_refinement.hpp) with NLopt's SLSQP (Kraft's sequential quadratic
// programming) as the local solver: the objective F̃1 itself with its exact gradient (the sum
// of the terms' Jacobian, Evaluator::EvaluateTermsJacobian), a·x = S as an equality
// constraint, the box as bounds, in variables scaled to the box. A quasi-Newton (BFGS) model of
// the Hessian, where Levenberg–Marquardt's Gauss–Newton model JᵀJ drops the curvature of the
// residuals √(2t_i), which are not small at the optimum.
#pragma once

#include "torsion/plugin.hpp"

namespace torsion {

class SlsqpRefiner final : public LocalRefiner {
 public:
  RefineResult Refine(const Problem& problem, const std::vector<ParetoPoint>& front,
                      const RefineOptions& options) const override;
};

void RegisterSlsqpRefine(PluginRegistry& registry);

}  // namespace torsion
