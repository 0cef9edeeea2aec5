// Natural modes against closed forms.
#include "torsion/modes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_models.hpp"

namespace torsion {
namespace {

constexpr double kTwoPi = 2 * 3.14159265358979323846;

TEST(Modes, OneDofFrequencyAndDampingRatio) {
  const double j = 0.5, k = 2.0e4, c = 10.0;
  const auto model = testing::ModelFromText(testing::OneDofYaml(j, k, c, 100, 50));
  const auto params = model->NominalParameters();
  const auto modes = ComputeModes(model->Assemble(params.data(), {}));
  ASSERT_EQ(modes.size(), 1u);
  const double omega_n = std::sqrt(k / j), zeta = c / (2 * std::sqrt(k * j));
  EXPECT_NEAR(modes[0].frequency_hz, omega_n / kTwoPi, 1e-10);
  EXPECT_NEAR(modes[0].damping_ratio, zeta, 1e-12);
  EXPECT_NEAR(modes[0].damped_frequency_hz, omega_n * std::sqrt(1 - zeta * zeta) / kTwoPi, 1e-10);
}

TEST(Modes, TwoInertiaFrequency) {
  // J1 –k– J2, held to the shaft by a very soft spring ε: ω² → k(J1+J2)/(J1J2) as ε → 0.
  const double j1 = 1.8, j2 = 0.9, k = 12732, eps = 1e-6;
  const auto model = testing::ModelFromText(
      "format: 1\nname: two\n"
      "nodes: {a: {inertia: 1.8}, b: {inertia: 0.9}, v: {shaft: engine}}\n"
      "couplings: {ab: {between: [a, b], stiffness: 12732, damping: 0},"
      " g: {between: [b, v], stiffness: 1e-6, damping: 0}}\n"
      "torques: {e: {on: a, mean: 0}}\n"
      "speeds: {from: 600, to: 2000, points: 2}\nprotocol: {kind: steady}\n"
      "objectives: {F: {std_of: g.torque, over: speeds}}\n");
  const auto params = model->NominalParameters();
  const auto modes = ComputeModes(model->Assemble(params.data(), {}));
  ASSERT_EQ(modes.size(), 2u);
  const double expected = std::sqrt(k * (j1 + j2) / (j1 * j2)) / kTwoPi;
  EXPECT_NEAR(modes[1].frequency_hz / expected, 1.0, 1e-9);
  EXPECT_NEAR(modes[0].frequency_hz, std::sqrt(eps / (j1 + j2)) / kTwoPi, 1e-6);
  // Shape: the wheels swing against each other with amplitudes in ratio J2/J1.
  EXPECT_NEAR(modes[1].shape(0) / modes[1].shape(1), -j2 / j1, 1e-6);
}

}  // namespace
}  // namespace torsion
