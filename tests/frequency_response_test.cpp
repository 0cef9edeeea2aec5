// The frequency response by continuation (frequency_response.hpp) against independent
// references: the closed-form steady state of a law that is linear in fact, at every point the
// branch passed; and, for a hardening two-stage spring whose resonance bends over, the
// speed-by-speed sweep of periodic_orbit.hpp (fixed-speed Newton from the previous speed's
// orbit), up and down, whose jumps must fall at the two folds the continuation found, from
// opposite sides, with the branch between the folds unstable.
#include "torsion/frequency_response.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "test_models.hpp"
#include "torsion/periodic_orbit.hpp"
#include "torsion/steady_state.hpp"

namespace torsion {
namespace {

using testing::ModelFromText;

ContinuationOptions Range(double from_rpm, double to_rpm) {
  ContinuationOptions options;
  options.from_rpm = from_rpm;
  options.to_rpm = to_rpm;
  return options;
}

double Relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

Network NetworkOf(const std::string& yaml) {
  const auto model = ModelFromText(yaml);
  return model->Assemble(model->NominalParameters().data(), {model->FindSignal("g.torque")});
}

// One inertia on a coupling (its keys beside `between` and `damping`) to the engine-speed shaft.
std::string OneInertia(const std::string& coupling, const std::string& protocol) {
  return "format: 1\nname: one\n"
         "nodes: {m: {inertia: 0.5}, v: {shaft: engine}}\n"
         "couplings: {g: {between: [m, v], damping: 2, " +
         coupling +
         "}}\n"
         "torques: {e: {on: m, mean: 0, harmonics: [{order: 2, amplitude: 20}]}}\n"
         "speeds: {from: 600, to: 2500, points: 39}\n"
         "protocol: {kind: " +
         protocol +
         "}\n"
         "objectives: {F1: {std_of: g.torque, over: speeds}}\n";
}

TEST(FrequencyResponse, LinearInFactIsTheClosedFormAtEveryPoint) {
  const std::string law = "spring: {breaks: [0.02], stiffness: [12732, 12732]}";
  const Network laws =
      NetworkOf(testing::DmfWithLawsYaml(law, "stiffness: 1e5", 300, 5, "{kind: steady}"));
  const Network linear = NetworkOf(
      testing::DmfWithLawsYaml("stiffness: 12732", "stiffness: 1e5", 300, 5, "{kind: steady}"));
  ASSERT_EQ(laws.Physics(), NetworkPhysics::kPiecewiseLinear);
  const FrequencyResponse r = TraceFrequencyResponse(laws, Range(600, 2000));
  ASSERT_TRUE(r.complete) << r.ended;
  EXPECT_TRUE(r.folds.empty());
  EXPECT_DOUBLE_EQ(r.points.front().speed_rpm, 600);
  EXPECT_NEAR(r.points.back().speed_rpm, 2000, 1e-9);
  SteadyStateSolver closed;
  ASSERT_TRUE(closed.Prepare(linear));
  double worst = 0.0;
  for (const auto& p : r.points) {
    SignalStats exact;
    closed.Compute(p.speed_rpm, &exact);
    worst = std::max(
        {worst, Relative(p.stats[0].std, exact.std), Relative(p.stats[0].mean, exact.mean)});
    EXPECT_TRUE(p.stable) << p.speed_rpm;
  }
  std::cout << "[ linear limit ] " << r.points.size()
            << " continuation points: worst rel. std/mean against the closed form " << worst
            << "\n";
  EXPECT_LT(worst, 1e-10);
}

// The largest step in std between neighbouring speeds of a sweep: the jump.
std::size_t Jump(const std::vector<SignalStats>& stats) {
  std::size_t at = 1;
  for (std::size_t i = 1; i < stats.size(); ++i)
    if (std::abs(std::log(stats[i].std / stats[i - 1].std)) >
        std::abs(std::log(stats[at].std / stats[at - 1].std)))
      at = i;
  return at;
}

TEST(FrequencyResponse, HardeningSpringFoldsWhereTheSweepsJump) {
  // One inertia on a spring four times stiffer beyond ±0.01 rad (models/hardening_spring.yaml).
  const auto model = testing::ShippedModel("hardening_spring");
  const Network net =
      model->Assemble(model->NominalParameters().data(), {model->FindSignal("g.torque")});
  const FrequencyResponse r = TraceFrequencyResponse(net, Range(600, 2500));
  ASSERT_TRUE(r.complete) << r.ended;
  ASSERT_EQ(r.folds.size(), 2u);
  const double upper = r.folds[0].speed_rpm, lower = r.folds[1].speed_rpm;
  EXPECT_GT(upper, lower);  // the branch goes up to the right, turns back, turns again
  // Stable outside the folds, unstable (max |μ| > 1) between them.
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const bool between = static_cast<int>(i) >= r.folds[0].after_point &&
                         static_cast<int>(i) < r.folds[1].after_point;
    EXPECT_EQ(r.points[i].stable, !between) << i << " at " << r.points[i].speed_rpm << " rpm";
    if (between) {
      EXPECT_GT(r.points[i].floquet_max, 1.0);
    }
  }
  // The grid sweep, 1 rpm apart, up and down.
  std::vector<double> up;
  for (double rpm = 600; rpm <= 2500; rpm += 1) up.push_back(rpm);
  std::vector<double> down(up.rbegin(), up.rend());
  PeriodicOrbitSolver sweep;
  ASSERT_TRUE(sweep.Prepare(net));
  std::vector<SignalStats> going_up(up.size()), going_down(down.size());
  sweep.ComputeGrid(up, going_up.data());
  sweep.ComputeGrid(down, going_down.data());
  const std::size_t j_up = Jump(going_up), j_down = Jump(going_down);
  std::cout << std::setprecision(10) << "[ hardening ] folds at " << upper << " and " << lower
            << " rpm (" << r.points.size() << " points); the up-sweep jumps between "
            << up[j_up - 1] << " and " << up[j_up] << " rpm (" << going_up[j_up - 1].std << " -> "
            << going_up[j_up].std << " N·m), the down-sweep between " << down[j_down - 1] << " and "
            << down[j_down] << " rpm (" << going_down[j_down - 1].std << " -> "
            << going_down[j_down].std << ")\n";
  EXPECT_LE(up[j_up - 1], upper);
  EXPECT_GE(up[j_up], upper);
  EXPECT_LT(going_up[j_up].std, going_up[j_up - 1].std) << "the up-sweep falls";
  EXPECT_GE(down[j_down - 1], lower);
  EXPECT_LE(down[j_down], lower);
  EXPECT_GT(going_down[j_down].std, going_down[j_down - 1].std) << "the down-sweep rises";
  // Away from the bistable range, the sweep and the branch are the same orbits.
  PeriodicOrbitSolver at_one_speed;
  ASSERT_TRUE(at_one_speed.Prepare(net));
  double worst = 0.0;
  for (const auto& p : r.points) {
    if (p.speed_rpm > lower - 20 && p.speed_rpm < upper + 20) continue;
    SignalStats s;
    at_one_speed.Compute(p.speed_rpm, &s);
    worst = std::max(worst, Relative(p.stats[0].std, s.std));
  }
  std::cout << "[ hardening ] outside the folds, worst rel. std against the fixed-speed orbit "
            << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

TEST(FrequencyResponse, RefusesWhatItCannotFollow) {
  const Network smooth =
      NetworkOf(OneInertia("stiffness: 20000, friction: {law: tanh, torque: 5, "
                           "speed: 0.01}",
                           "transient, duration: 1"));
  EXPECT_THROW(TraceFrequencyResponse(smooth, Range(600, 2500)), std::invalid_argument);
  const Network net =
      NetworkOf(OneInertia("spring: {breaks: [0.01], stiffness: [20000, 80000]}", "steady"));
  EXPECT_THROW(TraceFrequencyResponse(net, Range(600, 600)), std::invalid_argument);
}

}  // namespace
}  // namespace torsion
