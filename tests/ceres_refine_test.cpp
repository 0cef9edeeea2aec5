// Ceres refinement of Pareto points: never worse, better where the search left room.
#include "ceres_refine/ceres_refine.hpp"

#include <gtest/gtest.h>

#include "nsga2/nsga2.hpp"
#include "test_models.hpp"
#include "torsion/evaluator_problem.hpp"
#include "torsion/pareto.hpp"

namespace torsion {
namespace {

TEST(CeresRefine, ImprovesAShortTorsionSearchAndNeverWorsens) {
  const auto model = testing::ShippedModel("ptsTMF");
  const Evaluator evaluator(model, model->ScenarioParameters("low"), model->protocol(),
                            SpeedGrid{600, 2000, 29});
  const EvaluatorProblem problem(evaluator, {0, 1});
  ParetoOptions options;
  options.population = 20;
  options.generations = 10;
  options.reference = {400, 1.0};
  const auto search = Nsga2().Optimize(problem, options);
  RefineOptions refine;
  refine.max_iterations = 10;
  const auto refined = CeresRefiner().Refine(problem, search.front, refine);
  EXPECT_GT(refined.improved, 0);
  for (const auto& p : refined.front) {
    // Every refined point is no worse than some original point in both objectives.
    bool covered = false;
    for (const auto& q : search.front) covered = covered || (p.f[0] <= q.f[0] && p.f[1] <= q.f[1]);
    EXPECT_TRUE(covered);
    const auto lo = problem.lower(), hi = problem.upper();
    for (int i = 0; i < problem.dimension(); ++i) EXPECT_TRUE(p.x[i] >= lo[i] && p.x[i] <= hi[i]);
  }
  EXPECT_GT(FrontHypervolume(refined.front, {400, 1.0}),
            FrontHypervolume(search.front, {400, 1.0}));
}

TEST(CeresRefine, NeedsALinearConstraint) {
  const auto model = testing::ShippedModel("DMF");
  const Evaluator evaluator(model, model->NominalParameters(), model->protocol(),
                            SpeedGrid{600, 2000, 5});
  const EvaluatorProblem problem(evaluator, {0, 2});  // F1 against F3: F3 is not linear
  std::vector<ParetoPoint> front = {{model->design_space().nominal, {1, 1}, false}};
  RefineOptions options;
  EXPECT_THROW(CeresRefiner().Refine(problem, front, options), std::invalid_argument);
}

}  // namespace
}  // namespace torsion
