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

TEST(OrderResponse, AnOrderNoTorqueExcitesIsZeroAndLawsAreRefused) {
  const auto model = testing::ModelFromText(testing::OneDofYaml(1.0, 1e4, 5.0, 100.0, 50.0));
  const Network net = model->Assemble(model->NominalParameters().data(), {0});
  const OrderResponse r = ComputeOrderResponse(net, {1000.0}, {4.5});
  EXPECT_EQ(r.amplitude[0][0][0], 0.0);
  const auto arc = testing::ShippedModel("DMF_arc");
  EXPECT_THROW(
      ComputeOrderResponse(arc->Assemble(arc->NominalParameters().data(), {0}), {1000.0}, {3.0}),
      std::invalid_argument);
}

}  // namespace
}  // namespace torsion
