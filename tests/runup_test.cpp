// Run-ups: the ramp against the convolution integral of a 1-DOF passage through resonance,
// order tracking on a signal of known amplitude, a slow ramp against the steady state, and the
// engine torque that accelerates a free driveline.
#include "torsion/runup.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <sstream>

#include "test_models.hpp"
#include "torsion/campbell.hpp"
#include "torsion/order_analysis.hpp"
#include "torsion/order_response.hpp"
#include "torsion/quadrature.hpp"
#include "torsion/steady_state.hpp"

namespace torsion {
namespace {

using namespace std::complex_literals;
constexpr double kPi = 3.14159265358979323846;

double Relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// J θ̈ + c θ̇ + k θ = a·sin(φ_e(t)) − J·α through the ramp 1500 → 4500 rpm in 5 s: order 1 passes
// the natural frequency (50.3 Hz, ζ ≈ 0.8%) at about 3020 rpm. The reference is Duhamel's
// integral θ(t) = θ_s + θ_free(t) + ∫₀ᵗ h(t − s)·a·sin(φ_e(s)) ds, by composite Gauss–Legendre.
TEST(RunUp, OneDofPassageThroughResonanceIsDuhamelsIntegral) {
  const double j = 0.1, k = 1e4, c = 0.5, a = 10.0;
  const std::string yaml =
      "format: 1\nname: one\nnodes: {p: {inertia: 0.1}, v: {shaft: engine}}\n"
      "couplings: {g: {between: [p, v], stiffness: 1e4, damping: 0.5}}\n"
      "torques: {e: {on: p, harmonics: [{order: 1, amplitude: 10}]}}\n"
      "speeds: {from: 600, to: 2000, points: 3}\nprotocol: {kind: steady}\n"
      "objectives: {F: {std_of: g.torque, over: speeds}}\n";
  const auto model = testing::ModelFromText(yaml);
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {model->FindSignal("p.angle")});
  const RunUpSpec spec{1500, 4500, 5.0, 64};
  const RunUpHistory history = SimulateRunUp(net, model->FrameInertia(params.data()), spec, 1e-11);

  const double wn = std::sqrt(k / j), zeta = c / (2 * std::sqrt(k * j));
  const double wd = wn * std::sqrt(1 - zeta * zeta), alpha = spec.Acceleration();
  const double w0 = AngularSpeed(spec.from_rpm);
  const std::complex<double> x = -1i * a / (k - j * w0 * w0 + 1i * c * w0);
  const double theta0 = x.real(), rate0 = (1i * w0 * x).real();  // periodic state at the start
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < history.time_s.size(); i += 97) {
    const double t = history.time_s[i];
    const double decay = std::exp(-zeta * wn * t);
    double theta = -j * alpha / k + decay * (theta0 * std::cos(wd * t) +
                                             (rate0 + zeta * wn * theta0) / wd * std::sin(wd * t));
    if (t > 0) {
      const QuadratureRule rule = GaussLegendre(8, 0.0, t, 40 + static_cast<int>(400 * t));
      double integral = 0;
      for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
        const double s = rule.nodes[q], tau = t - s;
        integral += rule.weights[q] * std::exp(-zeta * wn * tau) * std::sin(wd * tau) / (j * wd) *
                    a * std::sin(spec.EngineAngleAt(s));
      }
      theta += integral * t;  // the rule's weights are those of U(0, t): they sum to 1
    }
    peak = std::max(peak, std::abs(history.outputs[0][i]));
    worst = std::max(worst, std::abs(history.outputs[0][i] - theta));
  }
  std::cout << "[ run-up ] 1-DOF passage through resonance: worst |θ − Duhamel| " << worst
            << " rad, peak " << peak << " rad\n";
  EXPECT_LT(worst, 1e-7 * peak);
}

// A signal a·sin(3φ_e + φ) + a fixed 47 Hz tone: the order cut at 3 is a (the tone leaks in
// only through the window's sidelobes).
TEST(RunUp, OrderTrackingRecoversAKnownAmplitude) {
  RunUpSpec spec{800, 2400, 6.0, 64};
  RunUpHistory history;
  history.outputs.resize(2);
  const double total = spec.EngineAngleAt(spec.duration_s);
  for (long s = 0; 2 * kPi * s / 64 <= total; ++s) {
    const double t = spec.TimeAtEngineAngle(2 * kPi * s / 64), phi = spec.EngineAngleAt(t);
    history.time_s.push_back(t);
    history.speed_rpm.push_back(spec.SpeedAt(t));
    history.engine_angle_rad.push_back(phi);
    history.outputs[0].push_back(5.0 + 12.0 * std::sin(3 * phi + 0.4));
    history.outputs[1].push_back(history.outputs[0].back() + 3.0 * std::sin(2 * kPi * 47 * t));
  }
  const OrderCuts pure = TrackOrders(history, 0, {3.0, 6.0}, 64);
  const OrderCuts toned = TrackOrders(history, 1, {3.0}, 64);
  ASSERT_GT(pure.speed_rpm.size(), 50u);
  double worst_pure = 0, worst_toned = 0, other = 0;
  for (std::size_t i = 0; i < pure.speed_rpm.size(); ++i) {
    worst_pure = std::max(worst_pure, Relative(pure.amplitude[0][i], 12.0));
    other = std::max(other, pure.amplitude[1][i]);
    // (Where order 3 passes 47 Hz, near 940 rpm, the two cannot be told apart.)
    if (std::abs(3 * pure.speed_rpm[i] / 60 - 47) > 10)
      worst_toned = std::max(worst_toned, Relative(toned.amplitude[0][i], 12.0));
  }
  std::cout << "[ run-up ] order tracking: pure order rel. error " << worst_pure
            << ", with a 47 Hz tone " << worst_toned << ", order 6 of it " << other << "\n";
  EXPECT_LT(worst_pure, 1e-12);
  EXPECT_LT(other, 1e-10);
  EXPECT_LT(worst_toned, 0.02);

  // The spectrogram puts the tone at 47 Hz.
  const Spectrogram s = ComputeSpectrogram(history, 1, 200, 401, 64);
  const std::size_t middle = s.speed_rpm.size() / 2;
  std::size_t tone = 0;
  for (std::size_t f = 0; f < s.frequency_hz.size(); ++f)
    if (std::abs(s.frequency_hz[f] - 47) < std::abs(s.frequency_hz[tone] - 47)) tone = f;
  EXPECT_NEAR(s.amplitude[middle][tone], 3.0, 0.3);
}

// A slow ramp (60 s) is a string of steady states, away from resonances: where order 3 lies
// more than 10% from every natural frequency (the Campbell diagram's, at that speed).
TEST(RunUp, ASlowRampApproachesTheSteadySweep) {
  for (const char* name : {"DMF", "DMF_CPVA"}) {
    const auto model = testing::ShippedModel(name);
    const auto params = model->ScenarioParameters("low");
    const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
    const RunUpSpec spec{600, 2000, 60.0, 64};
    const RunUpHistory history = SimulateRunUp(net, model->FrameInertia(params.data()), spec);
    const OrderCuts cuts = TrackOrders(history, 0, {3.0}, 64);
    const Campbell campbell = ComputeCampbell(net, cuts.speed_rpm, {3.0});
    double worst = 0, at = 0, near = 0;
    SteadyStateSolver solver;
    for (std::size_t i = 0; i < cuts.speed_rpm.size(); ++i) {
      const Network at_speed = net.AtSpeed(cuts.speed_rpm[i]);
      ASSERT_TRUE(solver.Prepare(at_speed));
      SignalStats stats;
      solver.Compute(cuts.speed_rpm[i], &stats);
      const double d = Relative(cuts.amplitude[0][i], std::abs(solver.amplitude(0, 0)));
      bool resonant = false;
      for (const auto& f : campbell.frequencies_hz)
        resonant = resonant || std::abs(3 * cuts.speed_rpm[i] / 60 - f[i]) < 0.1 * f[i];
      if (resonant) {
        near = std::max(near, d);
      } else if (d > worst) {
        worst = d, at = cuts.speed_rpm[i];
      }
    }
    std::cout << "[ run-up ] " << name << ", 600 → 2000 rpm in 60 s: order 3 of g.torque against "
              << "the steady state, worst rel. " << worst << " (at " << at
              << " rpm) away from resonances, " << near << " near them\n";
    EXPECT_LT(worst, 0.02) << name;  // the pendulum (ζ ≈ 0.2%) remembers its veering longest
  }
}

// A four-cylinder engine by its cylinders, with oscillating masses whose torque grows as ω²
// (0.6 kg a cylinder): a slow ramp (60 s, 1000 → 4500 rpm) against the steady state at every
// speed of its order cuts, orders 2 and 4, within 1% of each order's steady peak (the run-up's
// own warning's measure; 2.4% at 20 s). Without the ω² torque the ramp's order 2 at 4400 rpm
// would be the gas torque's alone.
TEST(RunUp, AnEnginesOscillatingMassesDriveTheRampAsTheSteadyState) {
  std::ostringstream rows;
  for (int deg = 0; deg <= 720; deg += 5) {
    const double from_peak = std::remainder((deg - 8) * kPi / 180, 4 * kPi);
    rows << (deg ? ", " : "") << "[" << deg << ", "
         << 1 + 60 * std::exp(-std::pow(from_peak / 0.45, 2)) << "]";
  }
  const std::string engine =
      "format: 1\nname: four\nnodes: {c: {inertia: 0.25}, v: {shaft: engine}}\n"
      "couplings: {g: {between: [c, v], stiffness: 3e4, damping: 15}}\n"
      "engines: {e: {throws: [c], firing_order: [1, 3, 4, 2], bore: 0.079, stroke: 0.081, "
      "conrod: 0.13, reciprocating_mass: MASS, pressure: {table: [" +
      rows.str() + "]}}}\nspeeds: {from: 1000, to: 4500, points: 36}\n";
  auto with_mass = [&](const std::string& mass) {
    std::string text = engine;
    text.replace(text.find("MASS"), 4, mass);
    return testing::ModelFromText(text);
  };
  const auto model = with_mass("0.6");
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
  const RunUpSpec spec{1000, 4500, 60.0, 64};
  const RunUpHistory history = SimulateRunUp(net, model->FrameInertia(params.data()), spec);
  const OrderCuts cuts = TrackOrders(history, 0, {2.0, 4.0}, 64);
  SteadyStateSolver solver;
  auto harmonic = [&](double order) {
    for (std::size_t h = 0; h < net.harmonics.size(); ++h)
      if (net.harmonics[h].order == order) return static_cast<int>(h);
    return -1;
  };
  for (int q = 0; q < 2; ++q) {
    const int h = harmonic(cuts.orders[q]);
    ASSERT_GE(h, 0);
    std::vector<double> steady;
    for (double rpm : cuts.speed_rpm) {
      const Network at_speed = net.AtSpeed(rpm);  // the solver keeps it
      ASSERT_TRUE(solver.Prepare(at_speed));
      SignalStats stats;
      solver.Compute(rpm, &stats);
      steady.push_back(std::abs(solver.amplitude(0, h)));
    }
    const double peak = *std::max_element(steady.begin(), steady.end());
    double worst = 0.0;
    for (std::size_t i = 0; i < steady.size(); ++i)
      worst = std::max(worst, std::abs(cuts.amplitude[q][i] - steady[i]) / peak);
    std::cout << "[ run-up ] four cylinders with oscillating masses, 1000 → 4500 rpm in 60 s: "
              << "order " << cuts.orders[q] << " of g.torque against the steady state, worst "
              << worst << " of its peak " << peak << " N·m; at " << cuts.speed_rpm.back() << " rpm "
              << cuts.amplitude[q].back() << " against " << steady.back() << "\n";
    EXPECT_LT(worst, 0.01) << "order " << cuts.orders[q];
  }
  // The ω² torque matters at the top: the same engine without the masses is another answer.
  const auto light = with_mass("0");
  const Network light_net = light->Assemble(params.data(), {light->FindSignal("g.torque")});
  const Network light_top = light_net.AtSpeed(cuts.speed_rpm.back());
  ASSERT_TRUE(solver.Prepare(light_top));
  SignalStats stats;
  solver.Compute(cuts.speed_rpm.back(), &stats);
  EXPECT_GT(Relative(cuts.amplitude[0].back(), std::abs(solver.amplitude(0, harmonic(2.0)))), 0.1);
}

// A driveline without a shaft follows the ramp only if its engine torque grows by J·α, J the
// inertia referred to the engine: J1 + J2 + J3 + (J_w + J_veh)/(i_g·i_fd)².
TEST(RunUp, AFreeDrivelineIsAcceleratedByItsEngine) {
  const auto model = testing::ShippedModel("truck_driveline");
  const auto params = model->ScenarioParameters("first");
  auto p = [&](const char* name) { return params[model->FindParameter(name)]; };
  const double ratio = p("i_g") * p("i_fd");
  const double referred = p("J1") + p("J2") + p("J3") + (p("J_w") + p("J_veh")) / (ratio * ratio);
  const Network net = model->Assemble(params.data(), {model->FindSignal("dmf.torque")});
  const RunUpHistory history =
      SimulateRunUp(net, model->FrameInertia(params.data()), RunUpSpec{800, 1200, 2.0, 32});
  ASSERT_EQ(history.engine_torque_per_acceleration.size(), 1u);
  EXPECT_LT(Relative(history.engine_torque_per_acceleration[0], referred), 1e-10);
}

TEST(RunUp, BadRampsAndNetworksAreRefused) {
  EXPECT_NE(RunUpSpec({600, 600, 10, 64}).Problem(), "");
  EXPECT_NE(RunUpSpec({600, 2000, 0, 64}).Problem(), "");
  EXPECT_NE(RunUpSpec({-5, 2000, 10, 64}).Problem(), "");
  EXPECT_EQ(RunUpSpec({2000, 600, 10, 64}).Problem(), "");  // a run-down
  // Coupling laws with centrifugal pendulums (a stiffness that follows the speed): not yet.
  const auto model = testing::ShippedModel("DMF_arc");
  const auto params = model->NominalParameters();
  Network net = model->Assemble(params.data(), {});
  net.K_speed = 1e-6 * Eigen::MatrixXd::Identity(net.dofs(), net.dofs());
  EXPECT_THROW(SimulateRunUp(net, model->FrameInertia(params.data()), RunUpSpec{}),
               std::invalid_argument);
}

// A two-stage spring with equal stages is a law that is linear in fact: its run-up (CVODES with
// event location, from the motion settled at the start speed) is the linear run-up's (Dormand–
// Prince from the periodic steady state) to the integrators' tolerances.
TEST(RunUp, ALawThatIsLinearRampsAsTheLinearNetwork) {
  auto dmf = [](const std::string& spring) {
    return testing::ModelFromText(
        "format: 1\nname: dmf\nnodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, v: {shaft: "
        "engine}}\ncouplings: {ps: {between: [p, s], damping: 30, " +
        spring +
        "}, g: {between: [s, v], stiffness: 1e5, damping: 40}}\ntorques: {e: {on: p, mean: 300, "
        "harmonics: [{order: 3, amplitude: 500}]}}\nspeeds: {from: 600, to: 2000, points: 8}\n");
  };
  const auto laws = dmf("spring: {breaks: [0.5], stiffness: [12732, 12732]}");
  const auto linear = dmf("stiffness: 12732");
  const RunUpSpec spec{600, 2000, 4.0, 64};
  const auto params = laws->NominalParameters();
  const Network net = laws->Assemble(params.data(), {laws->FindSignal("g.torque")});
  ASSERT_FALSE(net.IsLinear());
  const RunUpHistory a = SimulateRunUp(net, laws->FrameInertia(params.data()), spec, 1e-10);
  const RunUpHistory b =
      SimulateRunUp(linear->Assemble(params.data(), {linear->FindSignal("g.torque")}),
                    linear->FrameInertia(params.data()), spec, 1e-10);
  ASSERT_EQ(a.time_s.size(), b.time_s.size());
  double worst = 0.0, size = 0.0;
  for (std::size_t k = 0; k < a.time_s.size(); ++k) {
    worst = std::max(worst, std::abs(a.outputs[0][k] - b.outputs[0][k]));
    size = std::max(size, std::abs(b.outputs[0][k]));
  }
  std::cout << "[ run-up ] a one-slope law against the linear network, 600 → 2000 rpm in 4 s: "
            << "worst g.torque difference " << worst / size << " of its largest; settled after "
            << a.settle_periods << " periods to " << a.settle_change << "\n";
  EXPECT_LE(a.settle_change, 1e-8);
  EXPECT_LT(worst, 1e-6 * size);
}

// DMF_arc (two stages, Coulomb friction, backlash) ramped slowly: its order cuts against the
// steady state's orbits at the same speeds.
TEST(RunUp, ASlowRampOfCouplingLawsApproachesTheirSteadyOrbits) {
  const auto model = testing::ShippedModel("DMF_arc");
  const auto params = model->ScenarioParameters("low");
  const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
  const RunUpSpec spec{1000, 2000, 30.0, 64};
  const RunUpHistory history = SimulateRunUp(net, model->FrameInertia(params.data()), spec);
  const OrderCuts cuts = TrackOrders(history, 0, {3.0}, 64);
  const OrderResponse steady = ComputeOrderResponse(net, cuts.speed_rpm, {3.0});
  double peak = 0.0, worst = 0.0, at = 0.0;
  for (double a : steady.amplitude[0][0]) peak = std::max(peak, a);
  for (std::size_t i = 0; i < cuts.speed_rpm.size(); ++i) {
    if (steady.orbits[i].kind != OrbitStatus::Kind::kPeriodic) continue;
    const double d = std::abs(cuts.amplitude[0][i] - steady.amplitude[0][0][i]) / peak;
    if (d > worst) worst = d, at = cuts.speed_rpm[i];
  }
  std::cout << "[ run-up ] DMF_arc low, 1000 → 2000 rpm in 30 s: order 3 of g.torque against "
            << "the steady orbits, worst " << worst << " of their peak " << peak << " N·m (at "
            << at << " rpm)\n";
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace torsion
