// `mean: balance`: a torque whose mean balances the free part of the network it acts on — the
// road load of a free-rolling vehicle, which must take the engine's mean torque through every
// gear exactly — against the means worked out by hand, and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_models.hpp"
#include "torsion/error.hpp"
#include "torsion/evaluator.hpp"

namespace torsion {
namespace {

// Engine, gearbox ratio i (θ_e = i·θ_w) and a free vehicle; `road` is the vehicle's mean.
std::string FreeDriveline(const std::string& road, const std::string& engine_mean = "150") {
  return "format: 1\nname: free\n"
         "parameters: {i_g: 3.6}\n"
         "nodes: {e: {inertia: 0.2}, g: {inertia: 0.01}, w: {inertia: 1.5}, car: {inertia: 120}}\n"
         "couplings: {dmf: {between: [e, g], stiffness: 500, damping: 1},"
         " half: {between: [w, car], stiffness: 6e4, damping: 60}}\n"
         "gears: {box: {between: [g, w], ratio: i_g}}\n"
         "torques: {engine: {on: e, mean: " +
         engine_mean +
         ", harmonics: [{order: 2, amplitude: 100}]},"
         " road: {on: car, mean: " +
         road +
         "}}\n"
         "speeds: {from: 1000, to: 3000, points: 5}\nprotocol: {kind: steady}\n"
         "objectives: {F: {std_of: dmf.torque, over: speeds}}\n";
}

TEST(MeanBalance, TheRoadLoadTakesTheEngineMeanThroughTheGears) {
  const auto model = testing::ModelFromText(FreeDriveline("balance"));
  for (const double ratio : {3.6, 1.0, 0.8}) {
    std::vector<double> params = model->NominalParameters();
    params[0] = ratio;
    const Network net = model->Assemble(params.data(), {});
    ASSERT_EQ(net.balanced_means.size(), 1u);
    EXPECT_NEAR(net.balanced_means[0], -150 * ratio, 1e-12 * 150 * ratio);
    EXPECT_TRUE(net.MeanTorqueBalanced());
  }
  // The same objective as the mean typed in (to rounding: the typed-in one is balanced to it).
  const auto typed = testing::ModelFromText(FreeDriveline("-540"));
  std::vector<double> balanced(1), by_hand(1);
  const Evaluator a(model, model->NominalParameters(), model->protocol(), model->speeds());
  const Evaluator b(typed, typed->NominalParameters(), typed->protocol(), typed->speeds());
  ASSERT_EQ(a.Evaluate(a.design_space().nominal.data(), balanced.data()), EvalStatus::kOk);
  ASSERT_EQ(b.Evaluate(b.design_space().nominal.data(), by_hand.data()), EvalStatus::kOk);
  EXPECT_NEAR(balanced[0], by_hand[0], 1e-12 * by_hand[0]);
}

TEST(MeanBalance, AMeanThatFollowsTheSpeedIsBalancedAtEachSpeed) {
  const auto model =
      testing::ModelFromText(FreeDriveline("balance", "{table: [[1000, 100], [3000, 200]]}"));
  const Network net = model->Assemble(model->NominalParameters().data(), {});
  for (const double rpm : {1000.0, 2000.0, 3000.0}) {
    const Network at = net.AtSpeed(rpm);
    const double engine = 100 + 100 * (rpm - 1000) / 2000;
    EXPECT_NEAR(at.balanced_means[0], -3.6 * engine, 1e-12 * 3.6 * engine) << rpm;
    EXPECT_TRUE(at.MeanTorqueBalanced());
  }
}

// Refused where there is nothing to balance, or no one way to: located at the `balance`.
std::string CompileError(const std::string& yaml) {
  try {
    testing::ModelFromText(yaml);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(MeanBalance, IsRefusedWhereItCannotBeDetermined) {
  // Held by a shaft: nothing is free.
  std::string grounded = FreeDriveline("balance");
  grounded.replace(grounded.find("car: {inertia: 120}"), 19, "car: {shaft: engine}");
  grounded.replace(grounded.find("road: {on: car"), 14, "road: {on: w");
  EXPECT_NE(CompileError(grounded).find("torques.road.mean: balance: every node is held by a "
                                        "spring to a shaft"),
            std::string::npos)
      << CompileError(grounded);
  // Two on one free part.
  std::string two = FreeDriveline("balance");
  two.replace(two.find("harmonics: [{order: 2, amplitude: 100}]"), 39,
              "mean: balance, harmonics: [{order: 2, amplitude: 100}]");
  two.replace(two.find("mean: 150, "), 11, "");
  const std::string message = CompileError(two);
  EXPECT_NE(message.find("test.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("torques.road.mean: balance: it and an earlier balancing torque act on "
                         "the same free part"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace torsion
