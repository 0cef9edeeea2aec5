// The shipped models reproduce the paper's Tables 1–2: the ten published optima give the
// published F̃1 within 2% (measured: 1.6% at worst), and ptsTMF is the best concept in both
// scenarios, as published.
#include <gtest/gtest.h>

#include <map>

#include "test_models.hpp"

namespace torsion {
namespace {

double F1(const testing::PublishedDesign& d) {
  const auto model = testing::ShippedModel(d.model);
  const Evaluator evaluator(model, model->ScenarioParameters(d.scenario), model->protocol(),
                            model->speeds());
  std::vector<double> f(evaluator.objective_count());
  EXPECT_EQ(evaluator.Evaluate(d.design.data(), f.data()), EvalStatus::kOk);
  return f[0];
}

TEST(PublishedDesigns, ReproduceTablesOneAndTwoWithinTwoPercent) {
  for (const auto& d : testing::PublishedDesigns())
    EXPECT_NEAR(F1(d) / d.f1, 1.0, 0.02) << d.model << " " << d.scenario;
}

TEST(PublishedDesigns, PtsTmfIsLowestInBothScenarios) {
  std::map<std::string, std::map<std::string, double>> f1;
  for (const auto& d : testing::PublishedDesigns()) f1[d.scenario][d.model] = F1(d);
  for (const auto& [scenario, values] : f1)
    for (const auto& [model, value] : values)
      if (model != "ptsTMF") {
        EXPECT_LT(values.at("ptsTMF"), value) << scenario << " " << model;
      }
}

TEST(PublishedDesigns, SteadyStateGivesAboutSixTenthsOfThePublishedValues) {
  for (const auto& d : testing::PublishedDesigns()) {
    const auto model = testing::ShippedModel(d.model);
    Protocol steady = model->protocol();
    steady.kind = Protocol::Kind::kSteady;
    const Evaluator evaluator(model, model->ScenarioParameters(d.scenario), steady,
                              model->speeds());
    std::vector<double> f(evaluator.objective_count());
    evaluator.Evaluate(d.design.data(), f.data());
    EXPECT_GT(f[0] / d.f1, 0.50);
    EXPECT_LT(f[0] / d.f1, 0.65);
  }
}

}  // namespace
}  // namespace torsion
