// A speed's verdict — periodic, subharmonic or aperiodic — against what is there: past a fold
// the sweep lands on the other stable orbit (not `aperiodic` with the statistics of a transient
// that has not settled), and says it jumped; an integrated period map at a tolerance tighter
// than it can keep still converges; a chaotic rattle stays aperiodic, its statistics from a
// window whose halves agree.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "solvers/nonlinear/nonlinear_integrator.hpp"
#include "test_models.hpp"
#include "torsion/event_driven.hpp"
#include "torsion/periodic_orbit.hpp"

namespace torsion {
namespace {

using testing::ModelFromText;

constexpr double kPi = 3.14159265358979323846;

double Relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

// The hardening two-stage spring of test_models.hpp: upper fold at 995.44 rpm.
const char* const kHardening = testing::kHardeningTwoStageYaml;

struct Sweep {
  std::vector<double> speeds;
  std::vector<SignalStats> stats;  // [speed][output]
  std::vector<OrbitStatus> orbits;
};

Sweep SweepOf(const Network& net, std::vector<double> speeds, double tolerance = 1e-8) {
  PeriodicOrbitSolver shooting(tolerance);
  EXPECT_TRUE(shooting.Prepare(net));
  Sweep s;
  s.speeds = std::move(speeds);
  s.stats.resize(s.speeds.size() * net.outputs.size());
  shooting.ComputeGrid(s.speeds, s.stats.data());
  s.orbits = *shooting.speed_statuses();
  return s;
}

// 0.56 rpm past the upper fold the upper orbit is gone; the motion leaves the place where it
// was slowly, then settles on the lower orbit (max |μ| 0.93). That orbit, not the transient.
TEST(OrbitVerdicts, PastAFoldTheSweepLandsOnTheOtherOrbitAndSaysItJumped) {
  const auto model = ModelFromText(kHardening);
  const Network net =
      model->Assemble(model->NominalParameters().data(), {model->FindSignal("g.torque")});
  const Sweep up = SweepOf(net, model->speeds().Speeds());
  int jumps = 0;
  for (std::size_t i = 0; i < up.speeds.size(); ++i) {
    EXPECT_EQ(up.orbits[i].kind, OrbitStatus::Kind::kPeriodic) << up.speeds[i] << " rpm";
    EXPECT_NEAR(up.stats[i].mean, 300.0, 1e-8) << up.speeds[i] << " rpm";
    jumps += up.orbits[i].jump;
    EXPECT_EQ(up.orbits[i].jump, up.speeds[i] == 996) << up.speeds[i] << " rpm";
  }
  EXPECT_EQ(jumps, 1);
  const int at = 14;  // 996 rpm
  ASSERT_EQ(up.speeds[at], 996);
  // The second method: the event-driven march from rest, 40 s (the lower orbit's transient,
  // max |μ| 0.93 a period, is then gone), its statistics over 100 periods.
  const double period = 2 * kPi / (3 * AngularSpeed(996));
  EventDrivenSolver march(std::ceil(40.0 / period) * period, 100 * period);
  ASSERT_TRUE(march.Prepare(net));
  SignalStats marched;
  march.Compute(996, &marched);
  std::cout << "[ past the fold ] 996 rpm: std " << std::setprecision(10) << up.stats[at].std
            << " N·m after settling " << up.orbits[at].settle_periods
            << " periods; the march from rest " << marched.std << "\n";
  EXPECT_LT(Relative(up.stats[at].std, marched.std), 1e-6);
  EXPECT_NEAR(up.stats[at].std, 779.34, 0.005);
  EXPECT_LT(up.orbits[at].floquet_max, 1.0);
}

// The hardening spring's grid swept down, from 1020 rpm: the lower branch down to its lower
// fold (980.64 rpm), where it jumps up onto the upper branch — the up-sweep's orbits there.
TEST(OrbitVerdicts, ADownSweepFollowsTheLowerBranchToItsFold) {
  const auto model = ModelFromText(kHardening);
  const Network net =
      model->Assemble(model->NominalParameters().data(), {model->FindSignal("g.torque")});
  std::vector<double> speeds = model->speeds().Speeds();
  const Sweep up = SweepOf(net, speeds);
  const std::vector<double> reversed(speeds.rbegin(), speeds.rend());
  const Sweep down = SweepOf(net, reversed);
  for (std::size_t k = 0; k < reversed.size(); ++k) {
    const std::size_t i = speeds.size() - 1 - k;
    const double rpm = reversed[k];
    EXPECT_EQ(down.orbits[k].kind, OrbitStatus::Kind::kPeriodic) << rpm;
    EXPECT_EQ(down.orbits[k].jump, rpm == 980) << rpm;
    if (rpm >= 996 || rpm <= 980) {  // one stable orbit (above the upper fold), or the jump
      EXPECT_LT(Relative(down.stats[k].std, up.stats[i].std), 1e-9) << rpm;
    } else {
      EXPECT_LT(down.stats[k].std, 0.2 * up.stats[i].std) << "the lower branch at " << rpm;
    }
  }
}

// tanh and LuGre friction side by side, shot at an integrator tolerance of 1e-12: the period
// map's noise is above Newton's nominal step tolerance, which it then stops at. Against CVODES
// marching from rest for 60 s (max |μ| 0.995 a period: the transient below 1e-11) and the
// statistics over 50 periods after it.
TEST(OrbitVerdicts, AnIntegratedMapAtATightToleranceStillConverges) {
  const auto model = ModelFromText(R"(format: 1
name: smooth
nodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, t: {inertia: 0.3}, v: {shaft: engine}}
couplings:
  ps: {between: [p, s], stiffness: 4000, damping: 30}
  pt: {between: [p, t], stiffness: 2000, damping: 10, friction: {law: tanh, torque: 5, speed: 0.01}}
  ts: {between: [t, s], stiffness: 2000, damping: 10, friction: {law: lugre, sigma0: 1e5, sigma1: 300, sigma2: 0.4, coulomb: 20, static: 30, stribeck_speed: 0.1}}
  g: {between: [s, v], stiffness: 1e5, damping: 0.1}
torques: {e: {on: p, mean: 300, harmonics: [{order: 3, amplitude: 500, phase: 0.1}]}}
speeds: {from: 1650, to: 2000, points: 2}
protocol: {kind: steady}
objectives: {F1: {std_of: g.torque, over: speeds}}
)");
  const std::vector<std::string> couplings = {"ps", "pt", "ts", "g"};
  std::vector<int> signals;
  for (const auto& c : couplings) signals.push_back(model->FindSignal(c + ".torque"));
  const Network net = model->Assemble(model->NominalParameters().data(), signals);
  const int outputs = static_cast<int>(signals.size());
  for (double rpm : {1650.0, 2000.0}) {
    const Sweep shot = SweepOf(net, {rpm}, 1e-12);
    ASSERT_EQ(shot.orbits[0].kind, OrbitStatus::Kind::kPeriodic) << rpm;
    EXPECT_LT(shot.orbits[0].floquet_max, 1.0);
    const double period = 2 * kPi / (3 * AngularSpeed(rpm));
    NonlinearIntegratorSolver march(std::ceil(60.0 / period) * period, 50 * period, 1e-12);
    ASSERT_TRUE(march.Prepare(net));
    std::vector<SignalStats> marched(outputs);
    march.Compute(rpm, marched.data());
    for (int o = 0; o < outputs; ++o) {
      const double rel = Relative(shot.stats[o].std, marched[o].std);
      std::cout << "[ tight tolerance ] " << rpm << " rpm " << couplings[o] << ".torque: std "
                << std::setprecision(12) << shot.stats[o].std << ", marched " << marched[o].std
                << " (rel. " << std::setprecision(3) << rel << ")\n";
      EXPECT_LT(rel, 1e-8) << couplings[o] << " at " << rpm;
    }
  }
}

// DMF_arc at 10 N·m: its transmission gap rattles chaotically at 890 rpm. Still aperiodic, its
// statistics over a window whose halves agree to the stated tolerance, the mean transmitted
// equal to the mean load to it; the settling march stopped by the stationarity of its blocks.
TEST(OrbitVerdicts, AChaoticRattleStaysAperiodicWithASettledWindow) {
  const auto model = testing::RattlingDmfArc();
  const std::vector<double> params = model->ScenarioParameters("low");
  const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
  const Sweep s = SweepOf(net, {880, 890});
  const OrbitStatus& o = s.orbits[1];
  std::cout << "[ chaotic rattle ] 890 rpm: " << o.Name() << ", settled " << o.settle_periods
            << " periods, window " << o.window_periods << " periods, halves agree to "
            << o.window_tolerance << "; mean " << s.stats[1].mean << " N·m\n";
  ASSERT_EQ(o.kind, OrbitStatus::Kind::kAperiodic);
  EXPECT_GE(o.window_periods, PeriodicOrbitSolver::kAperiodicPeriods);
  EXPECT_LE(o.window_tolerance, PeriodicOrbitSolver::kWindowTolerance);
  EXPECT_NEAR(s.stats[1].mean, 10.0, 10.0 * 3 * PeriodicOrbitSolver::kWindowTolerance);
  // Stopped because the motion no longer drifts, not because the budget ran out (957 periods in
  // Release, 1653 under the sanitizers' rounding: chaos takes another path).
  EXPECT_LT(o.settle_periods, PeriodicOrbitSolver::kMaxSettlePeriods);
}

}  // namespace
}  // namespace torsion
