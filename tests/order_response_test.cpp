// Order responses against the closed form of one mass on a spring and damper to the shaft,
// J·θ'' + c·θ' + k·θ = Σ a_q·sin(q·φ_e + φ_q): θ_q = a_q/(k − Jω² + icω) per order (ω = qΩ), so
// amplitude a_q/|k − Jω² + icω| and phase φ_q − arg(k − Jω² + icω); the spring's torque
// k·θ + c·θ' has (k + icω)·θ_q.
#include "torsion/order_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>

#include "test_models.hpp"
#include "torsion/time_history.hpp"

namespace torsion {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(OrderResponse, OneMassIsItsClosedFormInAmplitudeAndPhase) {
  const double j = 0.4, k = 9.0e4, c = 12.0;
  const auto model = testing::ModelFromText(
      "format: 1\nname: one\nnodes: {p: {inertia: 0.4}, v: {shaft: engine}}\n"
      "couplings: {g: {between: [p, v], stiffness: 9.0e4, damping: 12}}\n"
      "torques: {e: {on: p, mean: 100, harmonics: [{order: 3, amplitude: 500, phase: 0.4},"
      " {order: 1.5, amplitude: 200, phase: -1.0}]}}\n"
      "speeds: {from: 600, to: 3000, points: 9}\n");
  const Network net =
      model->Assemble(model->NominalParameters().data(),
                      {model->FindSignal("p.angle"), model->FindSignal("g.torque")});
  const std::vector<double> orders = {1.5, 3.0}, speeds = model->speeds().Speeds();
  const OrderResponse r = ComputeOrderResponse(net, speeds, orders);
  const double amplitude[] = {200, 500}, phase[] = {-1.0, 0.4};
  double worst = 0.0;
  for (std::size_t q = 0; q < orders.size(); ++q)
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      const double w = orders[q] * speeds[i] * 2 * kPi / 60;
      const std::complex<double> dynamic(k - j * w * w, c * w);
      const std::complex<double> theta = amplitude[q] / dynamic * std::polar(1.0, phase[q]);
      const std::complex<double> torque = std::complex<double>(k, c * w) * theta;
      for (const auto& [o, expected] : {std::pair{0, theta}, std::pair{1, torque}}) {
        worst = std::max(worst,
                         std::abs(r.amplitude[o][q][i] - std::abs(expected)) / std::abs(expected));
        const double dphase = std::remainder(r.phase[o][q][i] - std::arg(expected), 2 * kPi);
        worst = std::max(worst, std::abs(dphase));
      }
    }
  std::cout << "[ order response ] one mass, 2 orders, 9 speeds, angle and torque: worst rel. "
               "amplitude or phase [rad] "
            << worst << "\n";
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(ExcitedOrders(net), orders);
}

TEST(OrderResponse, AnOrderNoTorqueExcitesIsZero) {
  const auto model = testing::ModelFromText(testing::OneDofYaml(1.0, 1e4, 5.0, 100.0, 50.0));
  const Network net = model->Assemble(model->NominalParameters().data(), {0});
  const OrderResponse r = ComputeOrderResponse(net, {1000.0}, {4.5});
  EXPECT_EQ(r.amplitude[0][0][0], 0.0);
  EXPECT_TRUE(r.orbits.empty());
}

// Two torques of one order on two nodes (the throws of an engine) add as phasors: the response
// is the sum of each one's alone.
TEST(OrderResponse, TorquesOfOneOrderOnTwoNodesAdd) {
  auto text = [](const std::string& torques) {
    return "format: 1\nname: two\nnodes: {a: {inertia: 0.3}, b: {inertia: 0.5}, v: {shaft: "
           "engine}}\ncouplings: {ab: {between: [a, b], stiffness: 4e4, damping: 3}, bv: "
           "{between: [b, v], stiffness: 9e4, damping: 5}}\ntorques: {" +
           torques + "}\nspeeds: {from: 600, to: 3000, points: 13}\n";
  };
  const std::string on_a = "ta: {on: a, harmonics: [{order: 3, amplitude: 200, phase: 0.3}]}";
  const std::string on_b = "tb: {on: b, harmonics: [{order: 3, amplitude: 120, phase: -1.1}]}";
  auto response = [&](const std::string& torques) {
    const auto model = testing::ModelFromText(text(torques));
    const Network net =
        model->Assemble(model->NominalParameters().data(), {model->FindSignal("ab.torque")});
    return ComputeOrderResponse(net, model->speeds().Speeds(), {3.0});
  };
  const OrderResponse both = response(on_a + ", " + on_b), a = response(on_a), b = response(on_b);
  double worst = 0.0;
  for (std::size_t i = 0; i < both.speeds_rpm.size(); ++i) {
    auto phasor = [&](const OrderResponse& r) {
      return std::polar(r.amplitude[0][0][i], r.phase[0][0][i]);
    };
    worst =
        std::max(worst, std::abs(phasor(both) - phasor(a) - phasor(b)) / std::abs(phasor(both)));
  }
  EXPECT_LT(worst, 1e-12);
}

// A two-stage spring whose stages have one slope is a linear spring: the orbits' Fourier
// coefficients (the exact march through the stage's events) are the harmonic response.
TEST(OrderResponse, ALawWithOneSlopeGivesTheHarmonicResponse) {
  auto model_with = [](const std::string& spring) {
    return testing::ModelFromText(
        "format: 1\nname: dmf\nnodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, v: {shaft: "
        "engine}}\ncouplings: {ps: {between: [p, s], damping: 30, " +
        spring +
        "}, g: {between: [s, v], stiffness: 1e5, damping: 20}}\ntorques: {e: {on: p, mean: 300, "
        "harmonics: [{order: 3, amplitude: 500, phase: 0.2}, {order: 1.5, amplitude: 150}]}}\n"
        "speeds: {from: 600, to: 2000, points: 15}\n");
  };
  const auto staged = model_with("spring: {breaks: [0.026], stiffness: [12732, 12732]}");
  const auto linear = model_with("stiffness: 12732");
  auto response = [](const Model& m) {
    const Network net = m.Assemble(m.NominalParameters().data(),
                                   {m.FindSignal("ps.torque"), m.FindSignal("s.angle")});
    return ComputeOrderResponse(net, m.speeds().Speeds(), {1.5, 3.0});
  };
  const OrderResponse orbit = response(*staged), harmonic = response(*linear);
  ASSERT_EQ(orbit.orbits.size(), orbit.speeds_rpm.size());
  double worst = 0.0;
  for (std::size_t o = 0; o < 2; ++o)
    for (std::size_t q = 0; q < 2; ++q)
      for (std::size_t i = 0; i < orbit.speeds_rpm.size(); ++i) {
        EXPECT_EQ(orbit.orbits[i].kind, OrbitStatus::Kind::kPeriodic);
        const std::complex<double> a = std::polar(orbit.amplitude[o][q][i], orbit.phase[o][q][i]),
                                   b = std::polar(harmonic.amplitude[o][q][i],
                                                  harmonic.phase[o][q][i]);
        worst = std::max(worst, std::abs(a - b) / std::abs(b));
      }
  std::cout << "[ order response ] one-slope stages vs harmonic response, 15 speeds, 2 orders: "
               "worst rel. "
            << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

// The orbit's coefficient of `order` against the discrete Fourier sum of an independent time
// history (CVODES with event location, from rest, settled), over its last whole periods of the
// forcing's `base` order: per output, the worst relative difference over the speeds.
std::vector<double> WorstAgainstTimeHistory(const Network& net, const std::vector<double>& speeds,
                                            double settle_s, double tolerance, double order = 3.0,
                                            double base = 3.0) {
  const OrderResponse r = ComputeOrderResponse(net, speeds, {order}, tolerance);
  std::vector<double> worst(net.outputs.size(), 0.0);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    EXPECT_EQ(r.orbits[i].kind, OrbitStatus::Kind::kPeriodic) << speeds[i];
    const double omega = order * speeds[i] * 2 * kPi / 60;
    const double period = 2 * kPi / (base * speeds[i] * 2 * kPi / 60);
    const int per_period = 2000, periods = 4;
    const double step = period / per_period;
    const double end = (std::ceil(settle_s / period) + periods) * period;
    const TimeHistory h = SimulateAnyNetwork(net, speeds[i], end, step, 1e-11);
    const std::size_t last = h.time_s.size() - 1, first = last - periods * per_period;
    for (std::size_t o = 0; o < net.outputs.size(); ++o) {
      std::complex<double> sum = 0.0;  // the trapezoidal rule of a periodic function: a plain sum
      for (std::size_t k = first; k < last; ++k)
        sum += h.outputs[o][k] * std::polar(1.0, -omega * h.time_s[k]);
      const std::complex<double> y = sum * (2.0 / (periods * per_period));
      const std::complex<double> orbit =
          std::polar(r.amplitude[o][0][i], r.phase[o][0][i]) / std::complex<double>(0.0, 1.0);
      worst[o] = std::max(worst[o], std::abs(orbit - y) / std::abs(y));
    }
  }
  return worst;
}

TEST(OrderResponse, AnOrbitOfStagesFrictionAndBacklashIsItsTimeHistorysFourierSum) {
  const auto model = testing::ModelFromText(
      "format: 1\nname: dmf_arc\nnodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, v: {shaft: "
      "engine}}\ncouplings: {ps: {between: [p, s], damping: 60, spring: {breaks: [0.03], "
      "stiffness: [12732, 38000]}, friction: {law: coulomb, torque: 30}}, g: {between: [s, v], "
      "stiffness: 1e5, damping: 40, backlash: 0.003}}\ntorques: {e: {on: p, mean: 300, "
      "harmonics: [{order: 3, amplitude: 500}]}}\nspeeds: {from: 600, to: 2000, points: 8}\n");
  const Network net =
      model->Assemble(model->NominalParameters().data(),
                      {model->FindSignal("ps.torque"), model->FindSignal("g.torque"),
                       model->FindSignal("s.angle")});
  const std::vector<double> worst = WorstAgainstTimeHistory(net, {1100.0}, 4.0, 1e-8);
  std::cout << "[ order response ] stages, Coulomb friction, backlash: exact orbit vs. time "
               "history's Fourier sum, worst rel. g.torque "
            << worst[1] << ", s.angle " << worst[2] << ", ps.torque " << worst[0] << "\n";
  EXPECT_LT(worst[1], 1e-6);
  EXPECT_LT(worst[2], 1e-6);
  // ps.torque holds the friction torque, which jumps where the coupling sticks: a sum of samples
  // is off by about jump × step there (a quarter of the step cut it 2.5 to 7 times), the orbit
  // is not.
  EXPECT_LT(worst[0], 1e-3);
}

TEST(OrderResponse, ASuperharmonicOfAnOrbitIsItsTimeHistorysFourierSum) {
  // The hardening spring forced at order 2, just below its lower fold (one stable orbit, swinging
  // into the stiff stage): order 6 is no torque's, but the orbit has it.
  const auto model = testing::ShippedModel("hardening_spring");
  const Network net =
      model->Assemble(model->NominalParameters().data(),
                      {model->FindSignal("g.torque"), model->FindSignal("m.angle")});
  EXPECT_EQ(WhyNoOrderResponse(net, {6.0}), "");
  EXPECT_EQ(WhyNoOrderResponse(net, {3.0}),
            "order 3 is not a whole multiple of the forcing's base order 2: a periodic orbit has "
            "no part at it");
  const OrderResponse r = ComputeOrderResponse(net, {980.0}, {2.0, 6.0});
  EXPECT_GT(r.amplitude[0][1][0], 1e-3 * r.amplitude[0][0][0]);  // not a rounding residue
  const std::vector<double> worst = WorstAgainstTimeHistory(net, {980.0}, 14.0, 1e-11, 6.0, 2.0);
  std::cout << "[ order response ] hardening spring at 980 rpm, order 6 (forced at 2): |6|/|2| "
            << r.amplitude[0][1][0] / r.amplitude[0][0][0] << ", exact orbit vs. time "
            << "history's Fourier sum, worst rel. g.torque " << worst[0] << ", m.angle " << worst[1]
            << "\n";
  // (Settled for 14 s: ζ = 0.01 at 32 Hz decays by e^−28. The torque's slope jumps at the break:
  // a sum of samples is off by about that jump × step², the orbit is not.)
  EXPECT_LT(worst[1], 1e-7);
  EXPECT_LT(worst[0], 1e-5);
}

TEST(OrderResponse, AnOrbitOfSmoothFrictionIsItsTimeHistorysFourierSum) {
  const auto model = testing::ModelFromText(
      "format: 1\nname: tanh\nnodes: {p: {inertia: 0.5}, v: {shaft: engine}}\ncouplings: {g: "
      "{between: [p, v], stiffness: 2e4, damping: 8, friction: {law: tanh, torque: 20, speed: "
      "0.05}}}\ntorques: {e: {on: p, mean: 100, harmonics: [{order: 3, amplitude: 300}]}}\n"
      "speeds: {from: 600, to: 2000, points: 8}\n");
  const Network net =
      model->Assemble(model->NominalParameters().data(),
                      {model->FindSignal("g.torque"), model->FindSignal("p.angle")});
  const std::vector<double> worst = WorstAgainstTimeHistory(net, {900.0}, 3.0, 1e-10);
  std::cout << "[ order response ] tanh friction: integrated orbit vs. time history's Fourier "
               "sum, worst rel. g.torque "
            << worst[0] << ", p.angle " << worst[1] << "\n";
  EXPECT_LT(std::max(worst[0], worst[1]), 1e-6);
}

}  // namespace
}  // namespace torsion
