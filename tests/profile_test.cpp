// Torque profiles in time histories: a step against its closed form, a table with a jump
// against Duhamel's integral, and through a coupling law that is linear (backlash 0) the same
// history as without it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "solvers/linear/exact_history.hpp"
#include "test_models.hpp"
#include "torsion/quadrature.hpp"
#include "torsion/time_history.hpp"
#include "torsion/time_profile.hpp"

namespace torsion {
namespace {

TEST(TimeProfile, StepsRampsAndTablesWithJumps) {
  const TimeProfile step = TimeProfile::Step(0.5, 40);
  EXPECT_EQ(step.At(0.0), 0);
  EXPECT_EQ(step.At(0.4999), 0);
  EXPECT_EQ(step.At(0.5), 40);
  EXPECT_EQ(step.At(9), 40);
  const TimeProfile ramp = TimeProfile::Ramp(1, 3, 10);
  EXPECT_EQ(ramp.At(0.5), 0);
  EXPECT_DOUBLE_EQ(ramp.At(2), 5);
  EXPECT_EQ(ramp.At(4), 10);
  const TimeProfile table{{0.1, 0.2, 0.2, 0.4}, {1, 3, -1, 0}};
  EXPECT_EQ(table.At(0), 1);
  EXPECT_DOUBLE_EQ(table.At(0.15), 2);
  EXPECT_EQ(table.At(0.2), -1);
  EXPECT_DOUBLE_EQ(table.At(0.3), -0.5);
  EXPECT_EQ(table.Problem(), "");
  EXPECT_NE(TimeProfile({{0.2, 0.1}, {1, 2}}).Problem(), "");
  EXPECT_NE(TimeProfile({{0.2, 0.2, 0.2}, {1, 2, 3}}).Problem(), "");
  EXPECT_NE(TimeProfile({{-1}, {1}}).Problem(), "");
}

// One inertia on a spring–damper to the shaft, no engine torque, and `profile` on it.
std::string OneDof(const std::string& profile, const std::string& law = "") {
  return "format: 1\nname: one\nnodes: {p: {inertia: 0.2}, v: {shaft: engine}}\n"
         "couplings: {g: {between: [p, v], stiffness: 2e4, damping: 4" +
         law +
         "}}\n"
         "torques: {e: {on: p, profile: " +
         profile +
         "}}\n"
         "speeds: {from: 600, to: 2000, points: 3}\nprotocol: {kind: transient, duration: 1}\n"
         "objectives: {F: {std_of: g.torque, over: speeds}}\n";
}

constexpr double kJ = 0.2, kK = 2e4, kC = 4;

TimeHistory History(const std::string& yaml) {
  const auto model = testing::ModelFromText(yaml);
  const auto params = model->NominalParameters();
  return SimulateAnyNetwork(model->Assemble(params.data(), {model->FindSignal("p.angle")}), 1000,
                            0.6, 1e-3, 1e-11);
}

TEST(TimeProfile, AStepOnOneDofIsItsClosedForm) {
  const double at = 0.2, value = 50;
  const TimeHistory h = History(OneDof("{step: {at: 0.2, value: 50}}"));
  const double wn = std::sqrt(kK / kJ), zeta = kC / (2 * std::sqrt(kK * kJ));
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  double worst = 0;
  for (std::size_t i = 0; i < h.time_s.size(); ++i) {
    const double tau = h.time_s[i] - at;
    const double exact =
        tau < 0 ? 0.0
                : value / kK *
                      (1 - std::exp(-zeta * wn * tau) *
                               (std::cos(wd * tau) + zeta * wn / wd * std::sin(wd * tau)));
    worst = std::max(worst, std::abs(h.outputs[0][i] - exact));
  }
  std::cout << "[ profile ] step on 1-DOF: worst |θ − closed form| " << worst << " rad of "
            << value / kK << "\n";
  EXPECT_LT(worst, 1e-7 * value / kK);
}

// θ(t) = ∫₀ᵗ h(t − s)·p(s) ds, the quadrature split at the table's rows (p has a jump).
TEST(TimeProfile, ATableWithAJumpIsDuhamelsIntegral) {
  const TimeProfile p{{0.05, 0.15, 0.3, 0.3, 0.45}, {0, 60, 60, -25, 10}};
  const TimeHistory h =
      History(OneDof("{table: [[0.05, 0], [0.15, 60], [0.3, 60], [0.3, -25], [0.45, 10]]}"));
  const double wn = std::sqrt(kK / kJ), zeta = kC / (2 * std::sqrt(kK * kJ));
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < h.time_s.size(); i += 7) {
    const double t = h.time_s[i];
    std::vector<double> edges = {0.0};
    for (double r : p.time_s)
      if (r < t) edges.push_back(r);
    edges.push_back(t);
    double theta = 0;
    for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
      if (edges[e + 1] <= edges[e]) continue;
      const QuadratureRule rule = GaussLegendre(10, edges[e], edges[e + 1], 20);
      for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
        const double s = rule.nodes[q], tau = t - s;
        // (The later value at the jump: the rule's nodes are inside, never on, an edge.)
        theta += (edges[e + 1] - edges[e]) * rule.weights[q] * std::exp(-zeta * wn * tau) *
                 std::sin(wd * tau) / (kJ * wd) * p.At(s);
      }
    }
    peak = std::max(peak, std::abs(theta));
    worst = std::max(worst, std::abs(h.outputs[0][i] - theta));
  }
  std::cout << "[ profile ] table with a jump: worst |θ − Duhamel| " << worst << " rad of " << peak
            << "\n";
  EXPECT_LT(worst, 1e-7 * peak);
}

// The coupling-law integrator (CVODES) takes profiles too: backlash 0 is the linear coupling.
TEST(TimeProfile, ALinearCouplingLawGivesTheLinearHistory) {
  const std::string profile = "{ramp: {start: 0.1, end: 0.25, value: 80}}";
  const TimeHistory linear = History(OneDof(profile));
  const TimeHistory law = History(OneDof(profile, ", backlash: 0"));
  ASSERT_EQ(linear.time_s.size(), law.time_s.size());
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < law.time_s.size(); ++i) {
    worst = std::max(worst, std::abs(law.outputs[0][i] - linear.outputs[0][i]));
    peak = std::max(peak, std::abs(linear.outputs[0][i]));
  }
  std::cout << "[ profile ] ramp through backlash 0 against the linear coupling: worst "
            << worst / peak << " of the peak\n";
  EXPECT_GT(peak, 0.9 * 80 / kK);
  EXPECT_LT(worst, 1e-6 * peak);
}

// The closed form against Dormand–Prince at 1e-12: psptsTMF (harmonic, mean) with a profile
// of ramps and a jump on its primary wheel, and with pendulums (DMF_CPVA), every coupling torque.
TEST(TimeProfile, TheClosedFormIsTheIntegrators) {
  for (const char* name : {"psptsTMF", "DMF_CPVA"}) {
    ModelSpec spec = LoadModelSpec(std::string(TORSION_MODELS_DIR) + "/" + name + ".yaml");
    spec.torques[0].profile = TimeProfile{{0.1, 0.2, 0.2, 0.35}, {0, 200, -100, 50}};
    const auto model = Model::Compile(spec);
    const auto params = model->ScenarioParameters("low");
    std::vector<int> signals;
    for (const auto& c : model->spec().couplings)
      signals.push_back(model->FindSignal(c.name + ".torque"));
    const Network net = model->Assemble(params.data(), signals);
    const auto exact = ExactTimeHistory(net, 1100, 0.6, 1e-3);
    ASSERT_TRUE(exact.has_value());
    const TimeHistory stepped = SimulateTimeHistory(net, 1100, 0.6, 1e-3, 1e-12);
    ASSERT_EQ(exact->time_s.size(), stepped.time_s.size());
    double worst = 0, peak = 0;
    for (std::size_t o = 0; o < signals.size(); ++o)
      for (std::size_t i = 0; i < stepped.time_s.size(); ++i) {
        worst = std::max(worst, std::abs(exact->outputs[o][i] - stepped.outputs[o][i]));
        peak = std::max(peak, std::abs(stepped.outputs[o][i]));
      }
    std::cout << "[ profile ] " << name << ": closed-form history against Dormand–Prince 1e-12, "
              << "worst " << worst << " N·m of a " << peak << " N·m peak\n";
    EXPECT_LT(worst, 1e-7 * peak) << name;
  }
  // Where modal sums cannot be trusted: coupling laws, a free driveline (a double zero).
  for (const char* name : {"DMF_arc", "truck_driveline"}) {
    const auto model = testing::ShippedModel(name);
    const auto params = model->NominalParameters();
    EXPECT_FALSE(ExactTimeHistory(model->Assemble(params.data(), {}), 1000, 0.1, 1e-3)) << name;
  }
}

TEST(TimeProfile, ItActsInTimeHistoriesOnlyAndSaysSo) {
  const auto model = testing::ModelFromText(OneDof("{step: {at: 0.2, value: 50}}"));
  ASSERT_EQ(model->warnings().size(), 1u);
  EXPECT_NE(model->warnings()[0].find("acts in time histories and run-ups"), std::string::npos);
}

}  // namespace
}  // namespace torsion
