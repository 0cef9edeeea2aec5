// Natural modes against closed forms.
#include "torsion/modes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>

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

// A grounded crankshaft chain whose flywheel is held to the shaft by a soft, heavily damped
// coupling: an overdamped rigid-like mode (0.328 Hz) sits below a lightly damped one
// (216.58 Hz) of similar shape. Pairing damped eigenvalues by shape alone gave the overdamped
// mode its neighbour's pair.
std::string CrankshaftChainYaml() {
  const double inertia[] = {0.017, 0.009, 0.0467, 0.0327, 0.0467, 0.0467, 0.0327, 0.0487, 2.075};
  const double stiffness[] = {1.106e6, 1.631e6, 1.253e6, 1.253e6,
                              1.678e6, 1.253e6, 1.253e6, 1.976e6};
  std::string nodes, couplings;
  for (int i = 0; i < 9; ++i)
    nodes += "  n" + std::to_string(i) + ": {inertia: " + std::to_string(inertia[i]) + "}\n";
  for (int i = 0; i < 8; ++i)
    couplings += "  c" + std::to_string(i) + ": {between: [n" + std::to_string(i) + ", n" +
                 std::to_string(i + 1) + "], stiffness: " + std::to_string(stiffness[i]) +
                 ", damping: 0}\n";
  return "format: 1\nname: crankshaft\nnodes:\n" + nodes + "  v: {shaft: engine}\ncouplings:\n" +
         couplings + "  g: {between: [n8, v], stiffness: 10, damping: 20}\n" +
         "torques: {e: {on: n0, mean: 0}}\nspeeds: {from: 600, to: 2000, points: 2}\n"
         "protocol: {kind: steady}\nobjectives: {F: {std_of: g.torque, over: speeds}}\n";
}

TEST(Modes, OverdampedModeKeepsItsOwnEigenvalues) {
  const auto model = testing::ModelFromText(CrankshaftChainYaml());
  const auto params = model->NominalParameters();
  const auto modes = ComputeModes(model->Assemble(params.data(), {}));
  ASSERT_EQ(modes.size(), 9u);
  // Mode 1: λ = −0.53 and −7.96 /s (overdamped), ω_n = √(λ1·λ2) ≈ 2.06 rad/s.
  EXPECT_TRUE(modes[0].overdamped);
  EXPECT_EQ(modes[0].damped_frequency_hz, 0.0);
  EXPECT_NEAR(modes[0].frequency_hz, 0.328, 5e-4);
  // Mode 2: λ = −0.46 ± 1360.8i /s.
  EXPECT_FALSE(modes[1].overdamped);
  EXPECT_NEAR(modes[1].damped_frequency_hz, 216.58, 0.01);
  EXPECT_NEAR(modes[1].damping_ratio, 0.46 / 1360.8, 2e-5);
  // Every other mode is lightly damped, its damped frequency next to its undamped one.
  for (std::size_t k = 1; k < modes.size(); ++k) {
    EXPECT_FALSE(modes[k].overdamped) << "mode " << k + 1;
    EXPECT_NEAR(modes[k].damped_frequency_hz / modes[k].frequency_hz, 1.0, 1e-3)
        << "mode " << k + 1;
  }
}

}  // namespace
}  // namespace torsion

// A chain of ten inertias on springs to ground at one end: undamped, then with Rayleigh damping
// C = αM + βK, whose modes keep their undamped shapes with ζ_k = α/(2ω_k) + β·ω_k/2 and
// f_d = f_n·√(1 − ζ²). The damped modes must carry those to ≤ 1e-12 relative.
namespace torsion::precision {

Network Chain(double alpha, double beta) {
  const int n = 10;
  Network net;
  net.M = Eigen::MatrixXd::Zero(n, n);
  net.K = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    net.M(i, i) = 0.05 + 0.1 * i;
    const double k = 2e4 * (1 + 0.3 * i);  // spring i: node i to node i − 1 (or ground)
    net.K(i, i) += k;
    if (i > 0) {
      net.K(i - 1, i - 1) += k;
      net.K(i, i - 1) -= k;
      net.K(i - 1, i) -= k;
    }
  }
  net.C = alpha * net.M + beta * net.K;
  return net;
}

TEST(ModesPrecision, DampedModesOfAChainAreExactToRounding) {
  double worst_frequency = 0, worst_ratio = 0;
  for (const auto& [alpha, beta] : {std::pair{0.0, 0.0}, {2.0, 1e-5}, {0.0, 2e-4}}) {
    const auto modes = ComputeModes(Chain(alpha, beta));
    ASSERT_EQ(modes.size(), 10u);
    for (const Mode& mode : modes) {
      const double omega = 2 * 3.14159265358979323846 * mode.frequency_hz;
      const double zeta = alpha / (2 * omega) + beta * omega / 2;
      ASSERT_FALSE(mode.overdamped);
      worst_frequency = std::max(
          worst_frequency,
          std::abs(mode.damped_frequency_hz / (mode.frequency_hz * std::sqrt(1 - zeta * zeta)) -
                   1));
      // relative where ζ > 0, absolute where it is 0
      worst_ratio =
          std::max(worst_ratio, std::abs(mode.damping_ratio - zeta) / (zeta > 0 ? zeta : 1.0));
    }
  }
  std::cout << "[ precision ] chain of 10: damped frequency " << worst_frequency
            << " relative, damping ratio " << worst_ratio << "\n";
  EXPECT_LE(worst_frequency, 1e-12);
  EXPECT_LE(worst_ratio, 1e-12);
}

}  // namespace torsion::precision
