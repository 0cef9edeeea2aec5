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
#include "torsion/order_response.hpp"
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
  EXPECT_TRUE(r.Of(Bifurcation::Kind::kFold).empty());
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
  const std::vector<Bifurcation> folds = r.Of(Bifurcation::Kind::kFold);
  ASSERT_EQ(folds.size(), 2u);
  const double upper = folds[0].at.speed_rpm, lower = folds[1].at.speed_rpm;
  EXPECT_GT(upper, lower);  // the branch goes up to the right, turns back, turns again
  // Stable outside the folds, unstable (max |μ| > 1) between them.
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const bool between =
        static_cast<int>(i) >= folds[0].after_point && static_cast<int>(i) < folds[1].after_point;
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

// Two inertias, the second on a gap to the engine shaft (c_a 3, order 2 of 12 N·m): between
// about 503 and 552 rpm a complex pair of multipliers lies outside the unit circle — the
// period-1 orbit is unstable and the motion quasi-periodic. The continuation locates both
// crossings as Neimark–Sacker points; the grid sweep, independently, finds no stable orbit of
// period ≤ 4P between them (aperiodic) and a stable period-1 orbit just outside.
TEST(FrequencyResponse, AComplexPairLeavesTheCircleAtNeimarkSackerPoints) {
  const Network net = NetworkOf(R"(format: 1
name: gap
nodes: {p: {inertia: 0.3}, s: {inertia: 0.1}, v: {shaft: engine}}
couplings:
  ca: {between: [p, s], stiffness: 3000, damping: 3}
  g: {between: [s, v], stiffness: 20000, damping: 0, backlash: 0.004}
torques: {e: {on: p, mean: 20, harmonics: [{order: 2, amplitude: 12}]}}
speeds: {from: 200, to: 900, points: 71}
protocol: {kind: steady}
objectives: {F1: {std_of: g.torque, over: speeds}}
)");
  const FrequencyResponse r = TraceFrequencyResponse(net, Range(200, 900));
  ASSERT_TRUE(r.complete) << r.ended;
  std::vector<double> ns;
  for (const auto& b : r.Of(Bifurcation::Kind::kNeimarkSacker))
    if (b.at.speed_rpm > 490 && b.at.speed_rpm < 560) ns.push_back(b.at.speed_rpm);
  ASSERT_EQ(ns.size(), 2u);
  std::cout << std::setprecision(10) << "[ gap ] Neimark–Sacker points at " << ns[0] << " and "
            << ns[1] << " rpm\n";
  EXPECT_NEAR(ns[0], 502.7, 1.0);
  EXPECT_NEAR(ns[1], 551.7, 1.0);
  double largest = 0.0;
  for (const auto& p : r.points) {
    if (p.speed_rpm <= ns[0] + 0.5 || p.speed_rpm >= ns[1] - 0.5) continue;
    EXPECT_FALSE(p.stable) << p.speed_rpm;
    ASSERT_FALSE(p.multipliers.empty());
    EXPECT_GT(std::abs(p.multipliers[0].imag()), 1e-3) << "a complex pair at " << p.speed_rpm;
    largest = std::max(largest, p.floquet_max);
  }
  EXPECT_GT(largest, 1.3);
  PeriodicOrbitSolver sweep;
  ASSERT_TRUE(sweep.Prepare(net));
  const std::vector<double> speeds = {490, 520, 530, 540, 570};
  std::vector<SignalStats> stats(speeds.size());
  sweep.ComputeGrid(speeds, stats.data());
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const bool inside = speeds[i] > ns[0] && speeds[i] < ns[1];
    EXPECT_EQ((*sweep.speed_statuses())[i].kind,
              inside ? OrbitStatus::Kind::kAperiodic : OrbitStatus::Kind::kPeriodic)
        << speeds[i];
  }
}

// A Coulomb coupling stuck all period (a family of orbits at each speed: any stuck twist within
// the friction's reach) until the torque it must hold reaches its 10 N·m; the branch goes on
// over the family's edge into slip, through to the range's end, and agrees with the grid
// sweep's fixed-speed orbits wherever a point of the branch falls on the grid.
TEST(FrequencyResponse, FollowsAStuckFrictionCouplingIntoSlip) {
  const Network net = NetworkOf(R"(format: 1
name: stuck
nodes: {p: {inertia: 0.3}, s: {inertia: 0.2}, v: {shaft: engine}}
couplings:
  ps: {between: [p, s], stiffness: 2000, damping: 1, friction: {law: coulomb, torque: 10}}
  g: {between: [s, v], stiffness: 10000, damping: 5}
torques: {e: {on: p, mean: 0, harmonics: [{order: 2, amplitude: 40}]}}
speeds: {from: 300, to: 1800, points: 31}
protocol: {kind: steady}
objectives: {F1: {std_of: g.torque, over: speeds}}
)");
  const FrequencyResponse r = TraceFrequencyResponse(net, Range(300, 1800));
  ASSERT_TRUE(r.complete) << r.ended;
  EXPECT_EQ(r.points.back().speed_rpm, 1800);
  int past_edge = 0;
  for (const auto& p : r.points) past_edge += p.speed_rpm > 1460;
  EXPECT_GT(past_edge, 3);
  PeriodicOrbitSolver sweep;
  ASSERT_TRUE(sweep.Prepare(net));
  SignalStats at_end;
  sweep.Compute(1800, &at_end);
  EXPECT_LT(Relative(r.points.back().stats[0].std, at_end.std), 1e-9);
}

// Networks that follow the speed — DMF_CPVA's centrifugal pendulums, DMF_engine's six cylinders
// with their oscillating masses (torque in ω²) — taken at each speed the branch visits: every
// 25th point against the fixed-speed orbit of the network at its speed.
TEST(FrequencyResponse, FollowsANetworkThatChangesWithTheSpeed) {
  for (const char* name : {"DMF_CPVA", "DMF_engine"}) {
    const auto model = testing::ShippedModel(name);
    const auto params = model->ScenarioParameters(model->spec().scenarios.front().name);
    const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
    ASSERT_TRUE(net.SpeedDependent()) << name;
    const FrequencyResponse r =
        TraceFrequencyResponse(net, Range(model->speeds().from_rpm, model->speeds().to_rpm));
    ASSERT_TRUE(r.complete) << name << ": " << r.ended;
    double worst = 0.0;
    for (std::size_t i = 0; i < r.points.size(); i += 25) {
      const Network at_speed = net.AtSpeed(r.points[i].speed_rpm);
      PeriodicOrbitSolver fixed;
      ASSERT_TRUE(fixed.Prepare(at_speed));
      SignalStats s;
      fixed.Compute(r.points[i].speed_rpm, &s);
      worst = std::max(worst, Relative(r.points[i].stats[0].std, s.std));
    }
    std::cout << "[ speed-dependent ] " << name << ": " << r.points.size()
              << " points, every 25th against the fixed-speed orbit: worst rel. " << worst << "\n";
    EXPECT_LT(worst, 1e-9) << name;
  }
}

// Each point's order parts, a superharmonic's too, are the orbit's order response at its speed
// (the grid sweep's, from its own orbit): the hardening spring forced at order 2, swinging into
// its stiff stage below the lower fold.
TEST(FrequencyResponse, EachPointHasTheOrbitsOrdersSuperharmonicsIncluded) {
  const Network net =
      NetworkOf(OneInertia("spring: {breaks: [0.01], stiffness: [20000, 80000]}", "steady"));
  ContinuationOptions options = Range(980, 990);
  options.orders = {2.0, 6.0};
  const FrequencyResponse r = TraceFrequencyResponse(net, options);
  ASSERT_TRUE(r.complete);
  double worst = 0.0;
  for (const std::size_t i : {std::size_t{0}, r.points.size() - 1}) {
    const ResponsePoint& p = r.points[i];
    const OrderResponse grid = ComputeOrderResponse(net, {p.speed_rpm}, options.orders);
    for (int q = 0; q < 2; ++q) {
      const std::complex<double> y = p.order_parts(0, q);
      const std::complex<double> expected =
          std::polar(grid.amplitude[0][q][0], grid.phase[0][q][0]) / std::complex<double>(0, 1);
      worst = std::max(worst, std::abs(y - expected) / std::abs(expected));
    }
  }
  std::cout << "[ continuation ] orders 2 and 6 of the hardening spring at the branch's ends "
               "against the grid sweep's orbits: worst rel. "
            << worst << "\n";
  EXPECT_LT(worst, 1e-9);
  options.orders = {3.0};
  EXPECT_THROW(TraceFrequencyResponse(net, options), std::invalid_argument);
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
