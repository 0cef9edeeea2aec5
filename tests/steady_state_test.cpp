// Periodic steady state against closed forms and the energy balance.
#include "torsion/steady_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "test_models.hpp"
#include "torsion/speed_grid.hpp"

namespace torsion {
namespace {

TEST(SteadyState, OneDofAmplitude) {
  const double j = 0.5, k = 2.0e4, c = 10.0, mean = 100, a = 50, rpm = 1200;
  const auto model = testing::ModelFromText(testing::OneDofYaml(j, k, c, mean, a));
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
  SteadyStateSolver solver;
  ASSERT_TRUE(solver.Prepare(net));
  SignalStats stats;
  solver.Compute(rpm, &stats);
  const double w = 3 * AngularSpeed(rpm);
  // T_g = (k + icΩ)X, X = a/(k − JΩ² + icΩ) in magnitude.
  const double amplitude = std::abs(std::complex<double>(k, c * w)) * a /
                           std::abs(std::complex<double>(k - j * w * w, c * w));
  EXPECT_NEAR(stats.std, amplitude / std::sqrt(2.0), 1e-10 * amplitude);
  EXPECT_NEAR(stats.mean, mean, 1e-9);  // all the mean torque goes to the shaft
}

TEST(SteadyState, EnginePowerEqualsPowerDissipatedInTheDampers) {
  const auto model = testing::ShippedModel("psptsTMF");
  const auto params = model->ScenarioParameters("high");
  const std::vector<int> speeds = {model->FindSignal("p.speed"), model->FindSignal("s.speed"),
                                   model->FindSignal("t.speed")};
  const Network net = model->Assemble(params.data(), speeds);
  SteadyStateSolver solver;
  ASSERT_TRUE(solver.Prepare(net));
  std::vector<SignalStats> stats(3);
  for (double rpm : {600.0, 1140.0, 1500.0, 2000.0}) {
    solver.Compute(rpm, stats.data());
    const std::complex<double> vp = solver.amplitude(0, 0), vs = solver.amplitude(1, 0),
                               vt = solver.amplitude(2, 0);
    const std::complex<double> force = net.harmonics[0].torque(0);
    const double power_in = 0.5 * (std::conj(force) * vp).real();
    auto damper = [&](const char* name, std::complex<double> dv) {
      return 0.5 * params[model->FindParameter(name)] * std::norm(dv);
    };
    const double power_out = damper("c_ps", vp - vs) + damper("c_pt", vp - vt) +
                             damper("c_ts", vt - vs) + damper("c_v", vs);
    EXPECT_GT(power_in, 0);
    EXPECT_NEAR(power_in / power_out, 1.0, 1e-10) << rpm << " rpm";
  }
}

// The many-speeds-at-once solve (pivoting per speed by selects, vectorized) against Eigen's LU
// speed by speed, on every signal of shipped models (up to 8 coordinates, free parts), on two
// orders with phases, and across a grid that is not a whole number of blocks.
TEST(SteadyState, GridEqualsSpeedBySpeed) {
  const std::vector<double> speeds = SpeedGrid{600, 2000, 37}.Speeds();
  auto check = [&](const std::shared_ptr<const Model>& model, const std::string& scenario) {
    SCOPED_TRACE(model->name() + " " + scenario);
    std::vector<int> signals(model->signal_names().size());
    for (std::size_t i = 0; i < signals.size(); ++i) signals[i] = static_cast<int>(i);
    const auto params = model->ScenarioParameters(scenario);
    const Network net = model->Assemble(params.data(), signals);
    SteadyStateSolver solver;
    ASSERT_TRUE(solver.Prepare(net));
    std::vector<SignalStats> grid(speeds.size() * signals.size()), one(signals.size());
    solver.ComputeGrid(speeds, grid.data());
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      solver.Compute(speeds[i], one.data());
      for (std::size_t o = 0; o < signals.size(); ++o) {
        const SignalStats& g = grid[i * signals.size() + o];
        EXPECT_NEAR(g.std, one[o].std, 1e-12 * one[o].std + 1e-300)
            << model->signal_names()[o] << " at " << speeds[i] << " rpm";
        EXPECT_EQ(g.mean, one[o].mean);
      }
    }
  };
  check(testing::ShippedModel("psptsTMF"), "high");
  check(testing::ShippedModel("DMF"), "low");
  check(testing::ShippedModel("truck_driveline_psptsTMF"), "sixth");
  check(testing::ModelFromText(
            "format: 1\nname: orders\n"
            "nodes: {p: {inertia: 1.5}, s: {inertia: 0.1}, t: {inertia: 0.2}, v: {shaft: engine}}\n"
            "couplings: {ps: {between: [p, s], stiffness: 3000, damping: 20},"
            " a: {between: [p, t], stiffness: 5000, damping: 0},"
            " g: {between: [s, v], stiffness: 1e5, damping: 0.1}}\n"
            "torques: {e: {on: p, mean: 300, harmonics: [{order: 1.5, amplitude: 200, phase: 0.7},"
            " {order: 3, amplitude: 500}]}}\n"
            "speeds: {from: 600, to: 2000, points: 5}\nprotocol: {kind: steady}\n"
            "objectives: {F: {std_of: g.torque, over: speeds}}\n"),
        "");
}

}  // namespace
}  // namespace torsion
