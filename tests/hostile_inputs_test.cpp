// Inputs a user gets wrong, each refused (or warned about) before any work, with the file, line,
// column and key, or the flag or keyword (issue 26): the model file's physics, the study's
// settings, designs a solver must not be handed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "test_models.hpp"
#include "torsion/analysis.hpp"
#include "torsion/error.hpp"

namespace torsion {
namespace {

using ::testing::HasSubstr;

// A small car-like chain: a design inertia and spring, a massless node between two springs.
const std::string kBase = R"(format: 1
name: hostile
parameters: {T_m: 100, a: 50}
nodes:
  p: {inertia: J_p}
  s: {inertia: 0.5}
  m: {inertia: 0}
  v: {shaft: engine}
couplings:
  ps: {between: [p, s], stiffness: k, damping: 2}
  sm: {between: [s, m], stiffness: 5000}
  mv: {between: [m, v], stiffness: 1.0e4}
torques: {e: {on: p, mean: T_m, harmonics: [{order: 2, amplitude: a}]}}
design:
  J_p: {nominal: 0.2, bounds: [0.1, 0.4]}
  k: {nominal: 800, bounds: [400, 1600]}
speeds: {from: 800, to: 6000, points: 27}
protocol: {kind: steady}
objectives:
  F1: {std_of: ps.torque, over: speeds}
  F2: {sum_of: [J_p]}
)";

std::string ErrorOf(const std::string& yaml) {
  try {
    testing::ModelFromText(yaml);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

std::string Warnings(const std::string& yaml) {
  const auto model = testing::ModelFromText(yaml);
  std::string all;
  for (const auto& w : model->warnings()) all += w + "\n";
  return all;
}

TEST(HostileInputs, TheBaseModelLoadsWithoutAWord) {
  EXPECT_EQ(ErrorOf(kBase), "");
  EXPECT_EQ(Warnings(kBase), "");
}

// Linearized, a pendulum's swing on a massless carrier moves its mass along the carrier's own
// direction: the mass matrix is singular (the evaluation gave NaN, --modes a 1e11 Hz mode).
TEST(HostileInputs, APendulumOnAMasslessNodeIsRefusedAtItsOn) {
  const std::string message =
      ErrorOf(kBase + "pendulums: {cpa: {on: m, mass: 0.5, radius: 0.1, length: 0.02}}\n");
  EXPECT_THAT(message, HasSubstr("test.yaml:22:23: pendulums.cpa.on: a pendulum hangs on a node "
                                 "with inertia of its own; 'm' is massless"));
}

TEST(HostileInputs, AMasslessNodeNoSpringHoldsIsNamedAtItsLine) {
  std::string yaml = kBase;
  yaml.replace(yaml.find("  v: {shaft: engine}"), 0, "  loose: {inertia: 0}\n");
  EXPECT_THAT(ErrorOf(yaml), HasSubstr("test.yaml:8:3: nodes.loose: the massless node 'loose' is "
                                       "held by no spring"));
}

TEST(HostileInputs, AnObjectiveNamedTwiceInTheFrontIsRefusedAtTheSecond) {
  EXPECT_THAT(ErrorOf(kBase + "study: {pareto: {objectives: [F1, F1]}}\n"),
              HasSubstr("test.yaml:22:35: study.pareto.objectives: objective 'F1' is named twice"));
}

// Legal values no one means: warned with their key and place, not refused.
TEST(HostileInputs, ImplausibleValuesAreWarnedWithTheirKey) {
  std::string gap = kBase;
  gap.replace(gap.find("stiffness: k, damping: 2}"), 25,
              "stiffness: k, damping: 2, backlash: 1e14}");
  EXPECT_THAT(Warnings(gap), HasSubstr("test.yaml:10:61: couplings.ps.backlash: a backlash of "
                                       "1e+14 rad is more than half a turn"));
  std::string modal = kBase;
  modal.replace(modal.find("damping: 2}"), 11, "damping: 0}");
  modal += "damping: {modal: 1.5}\n";
  EXPECT_THAT(Warnings(modal),
              HasSubstr("test.yaml:22:18: damping.modal: a modal damping ratio of 1.5 overdamps"));
}

// An impossible design is not handed to a solver: its status says so, its objectives are NaN,
// as --set refuses the same value (the Python evaluate() returned OK and F1 = 6.3e17).
TEST(HostileInputs, AnImpossibleDesignIsInfeasibleNotSolved) {
  const auto model = testing::ModelFromText(kBase);
  const Evaluator ev(model, model->NominalParameters(), model->protocol(), model->speeds());
  std::vector<double> f(2);
  const double good[] = {0.2, 800}, negative[] = {-1.0, 800},
               nan[] = {std::numeric_limits<double>::quiet_NaN(), 800};
  EXPECT_EQ(ev.Evaluate(good, f.data()), EvalStatus::kOk);
  EXPECT_GT(f[0], 0.0);
  for (const double* design : {negative, nan}) {
    EXPECT_EQ(ev.Evaluate(design, f.data()), EvalStatus::kInfeasible);
    EXPECT_TRUE(std::isnan(f[0]) && std::isnan(f[1]));
  }
  EXPECT_THAT(model->DesignProblem(negative),
              HasSubstr("J_p = -1 is impossible: it is the inertia of node 'p', which must be "
                        "positive"));
  EXPECT_STREQ(ToString(EvalStatus::kInfeasible), "physically impossible design");
}

// --speed (Python: rpm=) picks the speed of the modes, which only pendulums make depend on it.
TEST(HostileInputs, AModesSpeedThatWouldNotActIsRefused) {
  const Analysis analysis = ResolveAnalysis(testing::ModelFromText(kBase), {}, {});
  EXPECT_DOUBLE_EQ(analysis.ModesSpeed(std::nullopt, "--speed"), 800.0);
  try {
    analysis.ModesSpeed(1000.0, "--speed");
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--speed: has no effect: the modes of this model do not "
                                    "change with the engine speed"));
  }
  const auto run = testing::RunCommand(std::string(TORSION_SIM) + " " + TORSION_MODELS_DIR +
                                       "/DMF.yaml --modes --speed 1000");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("--speed: has no effect"));
}

}  // namespace
}  // namespace torsion
