// Front refinement with each local solver, taken from the plugin registry by the names model
// files use (ceres: Levenberg–Marquardt; slsqp and cobyla: NLopt's): never worse, better where
// the search left room, the anchor and the gaps' middles where they belong.
#include <gtest/gtest.h>

#include <cmath>

#include "nsga2/nsga2.hpp"
#include "register_plugins.hpp"
#include "test_models.hpp"
#include "torsion/evaluator_problem.hpp"
#include "torsion/pareto.hpp"

namespace torsion {
namespace {

std::unique_ptr<LocalRefiner> MakeRefiner(const std::string& name) {
  return Plugins().MakeRefiner(name);
}
// Local iterations per point: COBYLA's take one evaluation each, the others' a gradient too.
int Iterations(const std::string& name, int with_gradients) {
  return name == "cobyla" ? 20 * with_gradients : with_gradients;
}

class Refine : public ::testing::TestWithParam<std::string> {};

TEST_P(Refine, ImprovesAShortTorsionSearchAndNeverWorsens) {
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
  refine.max_iterations = Iterations(GetParam(), 10);
  const auto refined = MakeRefiner(GetParam())->Refine(problem, search.front, refine);
  EXPECT_GT(refined.improved, 0);
  for (const auto& p : refined.front) {
    // No point of the refined front is dominated by a point of the search's.
    for (const auto& q : search.front) EXPECT_FALSE(Dominates(q.f.data(), p.f.data(), 2));
    const auto lo = problem.lower(), hi = problem.upper();
    for (int i = 0; i < problem.dimension(); ++i) EXPECT_TRUE(p.x[i] >= lo[i] && p.x[i] <= hi[i]);
  }
  EXPECT_GT(FrontHypervolume(refined.front, {400, 1.0}),
            FrontHypervolume(search.front, {400, 1.0}));
}

// f1 = |x − (0.8, 0.9)|², f2 = x0 + x1 + b on the unit square: on x0 + x1 = S the minimum of
// f1 is at x0 = (S − 0.1)/2 with f1 = (1.7 − S)²/2, and its unconstrained minimum is 0 at
// S = 1.7. The offset b is a weight's fixed part (a sum_of with a fixed parameter).
class Quadratic final : public Problem {
 public:
  explicit Quadratic(double offset = 0.0) : offset_(offset) {}
  int dimension() const override { return 2; }
  int objective_count() const override { return 2; }
  std::vector<double> lower() const override { return {0, 0}; }
  std::vector<double> upper() const override { return {1, 1}; }
  bool Evaluate(const double* x, double* f, Workspace*) const override {
    f[0] = (x[0] - 0.8) * (x[0] - 0.8) + (x[1] - 0.9) * (x[1] - 0.9);
    f[1] = x[0] + x[1] + offset_;
    return true;
  }
  std::optional<AffineForm> Affine(int m) const override {
    if (m == 1) return AffineForm{{1.0, 1.0}, offset_};
    return std::nullopt;
  }
  ParetoPoint At(double level) const {  // the ε-constrained optimum at x0 + x1 = level
    const double x0 = (level - 0.1) / 2;
    return {{x0, level - x0}, {0.5 * (1.7 - level) * (1.7 - level), level + offset_}, false};
  }

 private:
  double offset_;
};

TEST_P(Refine, AddsTheAnchorAndFillsTheLargestGap) {
  const Quadratic problem;
  // A front that stops short of the anchor, with one gap much wider than the others.
  const std::vector<ParetoPoint> front = {problem.At(0.2), problem.At(0.25), problem.At(0.3),
                                          problem.At(1.0)};
  RefineOptions options;
  options.max_iterations = Iterations(GetParam(), 25);
  options.gap_points = 1;
  const auto refined = MakeRefiner(GetParam())->Refine(problem, front, options);
  EXPECT_EQ(refined.added, 2);
  bool anchor = false, middle = false;
  for (const auto& p : refined.front) {
    // The anchor: f1's own minimum, at f2 = 1.7.
    if (std::abs(p.f[1] - 1.7) < 1e-6 && p.f[0] < 1e-10) anchor = true;
    // The gap (0.3, 1.0): its middle level 0.65, where f1 = (1.7 − 0.65)²/2.
    if (std::abs(p.f[1] - 0.65) < 1e-12) {
      middle = true;
      EXPECT_NEAR(p.f[0], 0.5 * 1.05 * 1.05, 1e-9);
      if (GetParam() == "cobyla")
        EXPECT_TRUE(std::isnan(p.optimality));  // derivative-free: no Jacobian spent on it
      else
        EXPECT_LT(p.optimality, 1e-5);
    }
  }
  EXPECT_TRUE(anchor);
  EXPECT_TRUE(middle);
  // Without them, the front keeps its four points (each already at its ε-optimum).
  options.anchor = false;
  options.gap_points = 0;
  const auto plain = MakeRefiner(GetParam())->Refine(problem, front, options);
  EXPECT_EQ(plain.added, 0);
  EXPECT_EQ(plain.front.size(), 4u);
}

// The same with f2 = x0 + x1 + 2.5: the levels are f2's, the elimination of x_e must take the
// offset off (ignoring it would put x_e 2.5 outside the box and no point would be kept).
TEST_P(Refine, KeepsTheLevelsOfAnAffineConstraint) {
  const Quadratic problem(2.5);
  const std::vector<ParetoPoint> front = {problem.At(0.2), problem.At(0.3), problem.At(1.0)};
  RefineOptions options;
  options.max_iterations = Iterations(GetParam(), 25);
  options.gap_points = 1;
  options.anchor = false;
  const auto refined = MakeRefiner(GetParam())->Refine(problem, front, options);
  ASSERT_EQ(refined.added, 1);
  bool middle = false;
  for (const auto& p : refined.front) {
    EXPECT_LE(p.f[1], 3.5);  // no point beyond the front's own levels
    if (std::abs(p.f[1] - (0.65 + 2.5)) < 1e-12) {
      middle = true;
      // COBYLA stops when F changes by less than function_tolerance (1e-7) relative.
      const double tolerance = GetParam() == "cobyla" ? 2 * options.function_tolerance : 1e-9;
      EXPECT_NEAR(p.f[0], 0.5 * 1.05 * 1.05, tolerance);
      EXPECT_NEAR(p.x[0] + p.x[1], 0.65, 1e-12);
    }
  }
  EXPECT_TRUE(middle);
}

TEST_P(Refine, NeedsALinearConstraint) {
  const auto model = testing::ShippedModel("DMF");
  const Evaluator evaluator(model, model->NominalParameters(), model->protocol(),
                            SpeedGrid{600, 2000, 5});
  const EvaluatorProblem problem(evaluator, {0, 2});  // F1 against F3: F3 is not linear
  std::vector<ParetoPoint> front = {{model->design_space().nominal, {1, 1}, false}};
  RefineOptions options;
  EXPECT_THROW(MakeRefiner(GetParam())->Refine(problem, front, options), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(LocalSolvers, Refine, ::testing::Values("ceres", "slsqp", "cobyla"));

}  // namespace
}  // namespace torsion
