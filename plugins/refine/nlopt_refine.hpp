// Front refinement (front_refinement.hpp) with a local solver of NLopt, in variables scaled to
// the box, a·x + b = S as an equality constraint and the box as bounds:
//  - slsqp: Kraft's sequential quadratic programming on F̃1 with its exact gradient (the sum of
//    the terms' Jacobian, Evaluator::EvaluateTermsJacobian). A quasi-Newton (BFGS) model of the
//    Hessian, where Levenberg–Marquardt's Gauss–Newton model JᵀJ drops the curvature of the
//    residuals √(2t_i), which are not small at the optimum.
//  - cobyla: Powell's derivative-free linear-approximation trust region, one evaluation per
//    iteration. For models without exact derivatives (coupling laws: the event-driven solver),
//    where a gradient costs 2d evaluations by central differences and the statistics of a
//    rattling gap are not smooth in the design anyway.
#pragma once

#include "torsion/plugin.hpp"

namespace torsion {

class NloptRefiner final : public LocalRefiner {
 public:
  enum class Method { kSlsqp, kCobyla };
  explicit NloptRefiner(Method method) : method_(method) {}
  RefineResult Refine(const Problem& problem, const std::vector<ParetoPoint>& front,
                      const RefineOptions& options) const override;

 private:
  Method method_;
};

// "slsqp" and "cobyla".
void RegisterNloptRefine(PluginRegistry& registry);

}  // namespace torsion
