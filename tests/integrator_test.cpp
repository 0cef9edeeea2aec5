// The adaptive integrator and the exact solver must agree on every linear model: here the
// objectives F1..F5 of the ten published designs, at a tight tolerance.
#include "torsion/integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_models.hpp"

namespace torsion {
namespace {

#ifdef TORSION_SANITIZED
constexpr int kSpeeds = 4, kFullGridSpeeds = 15;  // sanitizers: ~30× slower code
#else
constexpr int kSpeeds = 15, kFullGridSpeeds = 141;
#endif

std::vector<double> Objectives(const testing::PublishedDesign& d, TransientMethod method,
                               SpeedGrid grid) {
  const auto model = testing::ShippedModel(d.model);
  SolverOptions options;
  options.method = method;
  options.integrator_tolerance = 1e-10;
  const Evaluator evaluator(model, model->ScenarioParameters(d.scenario), model->protocol(), grid,
                            options);
  std::vector<double> f(evaluator.objective_count());
  EXPECT_EQ(evaluator.Evaluate(d.design.data(), f.data()), EvalStatus::kOk);
  return f;
}

class PublishedDesignIntegration : public ::testing::TestWithParam<int> {};

TEST_P(PublishedDesignIntegration, ExactEqualsIntegratorToOnePpm) {
  const auto& d = testing::PublishedDesigns()[GetParam()];
  const SpeedGrid grid{600, 2000, kSpeeds};  // the same grid for both: it is the solver under test
  const auto exact = Objectives(d, TransientMethod::kExact, grid);
  const auto integrated = Objectives(d, TransientMethod::kIntegrator, grid);
  double worst = 0;
  for (std::size_t m = 0; m < exact.size(); ++m) {
    EXPECT_NEAR(integrated[m] / exact[m], 1.0, 1e-6) << d.model << " " << d.scenario << " F" << m;
    worst = std::max(worst, std::abs(integrated[m] / exact[m] - 1.0));
  }
  std::cout << d.model << " " << d.scenario << ": largest relative difference " << worst << "\n";
}

INSTANTIATE_TEST_SUITE_P(TablesOneAndTwo, PublishedDesignIntegration, ::testing::Range(0, 10));

TEST(Integrator, FullSpeedGridOfTheReferenceDesign) {
  const auto& d = testing::PublishedDesigns()[0];
  const auto model = testing::ShippedModel(d.model);
  const SpeedGrid grid{600, 2000, kFullGridSpeeds};
  const auto exact = Objectives(d, TransientMethod::kExact, grid);
  const auto integrated = Objectives(d, TransientMethod::kIntegrator, grid);
  for (std::size_t m = 0; m < exact.size(); ++m) EXPECT_NEAR(integrated[m] / exact[m], 1.0, 1e-6);
}

TEST(Integrator, TimeHistoryStartsFromRestAndSettlesOnTheMeanTorque) {
  const auto model = testing::ModelFromText(testing::OneDofYaml(0.5, 2e4, 40, 100, 0));
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
  const TimeHistory history = SimulateTimeHistory(net, 1200, 3.0, 1e-3);
  ASSERT_EQ(history.time_s.size(), 3001u);
  EXPECT_EQ(history.outputs[0].front(), 0.0);
  EXPECT_NEAR(history.outputs[0].back(), 100.0, 1e-6);
}

}  // namespace
}  // namespace torsion
