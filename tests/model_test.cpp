// Compiled models: parameters, scenarios, --set checks, assembly of the matrices.
#include "torsion/model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_models.hpp"

namespace torsion {
namespace {

using ::testing::HasSubstr;

TEST(Model, ShippedModelsHaveThePapersParameters) {
  const auto model = testing::ShippedModel("psptsTMF");
  const std::vector<std::string> names = {"J_p",  "J_s",  "J_t",  "k_ps", "c_ps",
                                          "k_pt", "c_pt", "k_ts", "c_ts"};
  EXPECT_EQ(model->design_space().names, names);
  EXPECT_EQ(model->ScenarioNames(), (std::vector<std::string>{"low", "high"}));
  const auto high = model->ScenarioParameters("high");
  EXPECT_EQ(high[model->FindParameter("T_m")], 3000);
  EXPECT_EQ(high[model->FindParameter("a_e")], 3000);
  EXPECT_EQ(testing::ShippedModel("DMF")->design_space().size(), 4);
  EXPECT_EQ(testing::ShippedModel("ptsTMF")->design_space().size(), 7);
}

TEST(Model, AssemblesTheTmfMatricesOfEquations1And2) {
  const auto model = testing::ShippedModel("psptsTMF");
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
  // dofs p, s, t; k_ps = 12732, k_pt = k_ts = 2000, k_v = 1e5.
  EXPECT_DOUBLE_EQ(net.K(0, 0), 12732 + 2000);
  EXPECT_DOUBLE_EQ(net.K(1, 1), 12732 + 2000 + 1e5);
  EXPECT_DOUBLE_EQ(net.K(0, 1), -12732);
  EXPECT_DOUBLE_EQ(net.K(2, 1), -2000);
  EXPECT_DOUBLE_EQ(net.C(1, 1), 30 + 30 + 0.1);
  EXPECT_DOUBLE_EQ(net.M(2, 2), 0.3);
  EXPECT_DOUBLE_EQ(net.mean_torque(0), 300);
  ASSERT_EQ(net.harmonics.size(), 1u);
  EXPECT_DOUBLE_EQ(net.harmonics[0].order, 3);
  // a·sin = Re(−i·a·e^{iΩt})
  EXPECT_DOUBLE_EQ(net.harmonics[0].torque(0).imag(), -500);
  // T_g = k_v θ_s + c_v θ̇_s
  EXPECT_DOUBLE_EQ(net.outputs[0].angle(1), 1e5);
  EXPECT_DOUBLE_EQ(net.outputs[0].speed(1), 0.1);
}

TEST(Model, SetRejectsUnknownParameterWithSuggestion) {
  const auto model = testing::ShippedModel("psptsTMF");
  auto params = model->NominalParameters();
  try {
    model->Override(params, "J_pp", 1.0);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("no parameter 'J_pp'"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("did you mean 'J_p'"));
  }
}

TEST(Model, SetRejectsPhysicallyImpossibleValues) {
  const auto model = testing::ShippedModel("psptsTMF");
  auto params = model->NominalParameters();
  EXPECT_THROW(model->Override(params, "J_s", 0.0), UsageError);
  EXPECT_THROW(model->Override(params, "c_ps", -1.0), UsageError);
  EXPECT_THROW(model->Override(params, "T_m", 0.0), UsageError);  // F1 divides by it
  try {
    model->Override(params, "k_pt", -5.0);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("stiffness of coupling 'pt'"));
  }
  model->Override(params, "k_ps", 20000.0);  // outside the bounds is allowed
  EXPECT_EQ(params[model->FindParameter("k_ps")], 20000.0);
}

TEST(Model, UnknownScenarioIsAnError) {
  const auto model = testing::ShippedModel("DMF");
  try {
    model->ScenarioParameters("hihg");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("did you mean 'high'"));
  }
}

TEST(Model, SignalsCoverCouplingsAndInertias) {
  const auto model = testing::ShippedModel("DMF");
  EXPECT_GE(model->FindSignal("g.torque"), 0);
  EXPECT_GE(model->FindSignal("ps.torque"), 0);
  EXPECT_GE(model->FindSignal("p.speed"), 0);
  EXPECT_GE(model->FindSignal("s.angle"), 0);
  EXPECT_EQ(model->FindSignal("v.angle"), -1);  // a shaft has no degree of freedom
}

}  // namespace
}  // namespace torsion
