// The evaluator: objectives by the trapezoid rule, batches bit-identical for any thread count.
#include "torsion/evaluator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_models.hpp"

namespace torsion {
namespace {

TEST(Evaluator, SumObjectiveAndDivisor) {
  const auto model = testing::ShippedModel("psptsTMF");
  const Evaluator evaluator(model, model->ScenarioParameters("low"), model->protocol(),
                            model->speeds());
  const auto& d = testing::PublishedDesigns()[0].design;
  std::vector<double> f(evaluator.objective_count());
  ASSERT_EQ(evaluator.Evaluate(d.data(), f.data()), EvalStatus::kOk);
  EXPECT_DOUBLE_EQ(f[1], (1.48 + 0.11 + 0.34) / 4.05);
}

TEST(Evaluator, TrapezoidRuleOverTheSpeedGrid) {
  const auto model = testing::ShippedModel("DMF");
  const auto params = model->ScenarioParameters("low");
  const SpeedGrid grid{600, 2000, 8};
  const Evaluator evaluator(model, params, model->protocol(), grid);
  const auto& d = evaluator.design_space().nominal;
  std::vector<double> f(evaluator.objective_count());
  evaluator.Evaluate(d.data(), f.data());
  const auto sweep = evaluator.Sweep(d.data(), {model->FindSignal("g.torque")});
  double integral = 0;
  const auto speeds = grid.Speeds();
  for (int i = 0; i + 1 < 8; ++i)
    integral += 0.5 * (sweep[0][i].std + sweep[0][i + 1].std) * (speeds[i + 1] - speeds[i]);
  EXPECT_NEAR(f[0], integral / 300.0, 1e-12 * f[0]);
}

TEST(Evaluator, BatchIsBitIdenticalForAnyThreadCount) {
  const auto model = testing::ShippedModel("psptsTMF");
  const Evaluator evaluator(model, model->ScenarioParameters("high"), model->protocol(),
                            model->speeds());
  const auto& space = evaluator.design_space();
  std::mt19937_64 rng(7);
  const int count = 37;
  std::vector<double> designs;
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < space.size(); ++j)
      designs.push_back(
          std::uniform_real_distribution<double>(space.lower[j], space.upper[j])(rng));
  std::vector<double> one, two, three;
  const auto s1 = evaluator.EvaluateBatch(designs, one, 1);
  evaluator.EvaluateBatch(designs, two, 2);
  evaluator.EvaluateBatch(designs, three, 3);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
  for (auto s : s1) EXPECT_EQ(s, EvalStatus::kOk);
  // And each row equals a single evaluation.
  std::vector<double> f(evaluator.objective_count());
  evaluator.Evaluate(&designs[5 * space.size()], f.data());
  for (int m = 0; m < evaluator.objective_count(); ++m)
    EXPECT_EQ(f[m], one[5 * evaluator.objective_count() + m]);
}

TEST(Evaluator, SteadyProtocolIsBelowTransient) {
  const auto model = testing::ShippedModel("DMF");
  Protocol steady = model->protocol();
  steady.kind = Protocol::Kind::kSteady;
  const Evaluator transient(model, model->NominalParameters(), model->protocol(), model->speeds());
  const Evaluator periodic(model, model->NominalParameters(), steady, model->speeds());
  std::vector<double> a(transient.objective_count()), b(periodic.objective_count());
  transient.Evaluate(model->design_space().nominal.data(), a.data());
  periodic.Evaluate(model->design_space().nominal.data(), b.data());
  EXPECT_LT(b[0], a[0]);
  EXPECT_EQ(a[1], b[1]);
}

}  // namespace
}  // namespace torsion
