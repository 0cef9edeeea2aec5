// Centrifugal pendulum absorbers against their closed forms (effective inertia, tuned
// cancellation, the 2×2 eigenproblem), the integrator, and the full nonlinear pendulum
// kinematics, whose agreement with the linearization fades as the swing grows.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>

#include "test_models.hpp"
#include "torsion/campbell.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/modes.hpp"

namespace torsion {
namespace {

using testing::ModelFromText;
using namespace std::complex_literals;

constexpr double kR = 0.1;  // pivot radius [m] of the test pendulums

std::string Number(double v) {
  std::ostringstream out;
  out << std::setprecision(17) << v;
  return out.str();
}

// A carrier c (inertia j) on a spring–damper (k, d) to the shaft, driven at engine order q,
// with `pendulum` (a `pendulums:` entry, or "") on it.
std::string CarrierYaml(double j, double k, double d, double q, const std::string& pendulum,
                        const std::string& protocol = "{kind: steady}") {
  return "format: 1\nname: carrier\n"
         "nodes: {c: {inertia: " +
         Number(j) +
         "}, v: {shaft: engine}}\n"
         "couplings: {g: {between: [c, v], stiffness: " +
         Number(k) + ", damping: " + Number(d) + "}}\n" +
         (pendulum.empty() ? "" : "pendulums: {" + pendulum + "}\n") +
         "torques: {e: {on: c, mean: 100, harmonics: [{order: " + Number(q) +
         ", amplitude: 50}]}}\n"
         "speeds: {from: 600, to: 3000, points: 9}\n"
         "protocol: " +
         protocol +
         "\n"
         "objectives: {F: {std_of: g.torque, over: speeds}}\n";
}

std::string Pendulum(double mass, double length, double damping = 0.0) {
  return "cp: {on: c, mass: " + Number(mass) + ", radius: " + Number(kR) +
         ", length: " + Number(length) + ", damping: " + Number(damping) + "}";
}

// result[signal][speed] of the model's nominal design.
std::vector<std::vector<SignalStats>> Sweep(const std::shared_ptr<const Model>& model,
                                            const std::vector<std::string>& signals,
                                            SolverOptions options = {}) {
  const Evaluator evaluator(model, model->NominalParameters(), model->protocol(), model->speeds(),
                            options);
  std::vector<int> indices;
  for (const auto& s : signals) indices.push_back(model->FindSignal(s));
  return evaluator.Sweep(model->design_space().nominal.data(), indices);
}

double Relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// For excitation order q a pendulum tuned to n = √(R/r) acts on its carrier as the inertia
// m(R + r)²/(1 − (q/n)²): below its order it adds inertia, above it takes some away.
TEST(Pendulum, ActsAsTheEffectiveInertiaOfItsOrder) {
  const double j = 0.5, k = 2e4, d = 2, m = 1.0, n = 2.1, r = kR / (n * n);
  for (double q : {1.5, 3.0}) {
    const double j_eff = m * (kR + r) * (kR + r) / (1 - (q / n) * (q / n));
    const auto with = ModelFromText(CarrierYaml(j, k, d, q, Pendulum(m, r)));
    const auto equivalent = ModelFromText(CarrierYaml(j + j_eff, k, d, q, ""));
    const auto a = Sweep(with, {"c.angle", "g.torque"});
    const auto b = Sweep(equivalent, {"c.angle", "g.torque"});
    double worst = 0;
    for (int s = 0; s < 2; ++s)
      for (std::size_t i = 0; i < a[s].size(); ++i)
        worst = std::max(worst, Relative(a[s][i].std, b[s][i].std));
    std::cout << "[ pendulum ] order " << q << ", tuned " << n << ": J_eff = " << j_eff
              << " kg·m²; worst rel. difference over 9 speeds " << worst << "\n";
    EXPECT_LT(worst, 1e-10) << "order " << q;
  }
}

// Tuned exactly to the excitation's order and undamped, the pendulum holds its carrier still
// at every speed (an antiresonance that follows the speed).
TEST(Pendulum, TunedAndUndampedItCancelsItsOrderAtItsNode) {
  const double q = 2.0;
  const auto tuned = ModelFromText(CarrierYaml(0.5, 2e4, 2, q, Pendulum(1.0, kR / (q * q))));
  const auto bare = ModelFromText(CarrierYaml(0.5, 2e4, 2, q, ""));
  const auto with = Sweep(tuned, {"c.angle", "cp.angle"});
  const auto without = Sweep(bare, {"c.angle"});
  double worst = 0;
  for (std::size_t i = 0; i < with[0].size(); ++i) {
    worst = std::max(worst, with[0][i].std / without[0][i].std);
    EXPECT_GT(with[1][i].std, 0) << "the pendulum swings";
  }
  std::cout << "[ pendulum ] tuned to order 2: carrier std / without pendulum at most " << worst
            << "\n";
  EXPECT_LT(worst, 1e-10);
}

// Behind a gear (θ_c = 2·θ_b) the carrier turns at half the engine speed: a pendulum tuned to
// its own order n cancels the engine order n/2.
TEST(Pendulum, BehindAGearItIsTunedToItsOwnSpeed) {
  const double n = 4.0, ratio = 2.0;
  const std::string yaml =
      "format: 1\nname: geared\n"
      "nodes: {a: {inertia: 0.4}, b: {inertia: 0.1}, c: {inertia: 0.3}, v: {shaft: engine}}\n"
      "couplings: {va: {between: [v, a], stiffness: 3e4, damping: 3}, "
      "bc: {between: [b, c], stiffness: 8e3, damping: 1}}\n"
      "gears: {i: {between: [a, b], ratio: " +
      Number(ratio) +
      "}}\n"
      "pendulums: {cp: {on: c, mass: 0.5, radius: 0.1, length: " +
      Number(kR / (n * n)) +
      "}}\n"
      "torques: {e: {on: a, mean: 0, harmonics: [{order: " +
      Number(n / ratio) +
      ", amplitude: 50}]}}\n"
      "speeds: {from: 600, to: 3000, points: 9}\n"
      "protocol: {kind: steady}\n"
      "objectives: {F: {std_of: bc.torque, over: speeds}}\n";
  const auto model = ModelFromText(yaml);
  const auto stats = Sweep(model, {"c.angle", "a.angle"});
  for (std::size_t i = 0; i < stats[0].size(); ++i)
    EXPECT_LT(stats[0][i].std, 1e-10 * stats[1][i].std) << "speed " << i;
}

// The exact transient solver, prepared at every speed, against Dormand–Prince.
TEST(Pendulum, ExactTransientIsTheIntegrators) {
  const auto model = ModelFromText(CarrierYaml(0.5, 2e4, 2, 2.0, Pendulum(1.0, kR / 4.4, 5e-4),
                                               "{kind: transient, duration: 1.0}"));
  const std::vector<std::string> signals = {"c.angle", "g.torque", "cp.angle"};
  SolverOptions integrator;
  integrator.method = TransientMethod::kIntegrator;
  integrator.integrator_tolerance = 1e-11;
  const auto exact = Sweep(model, signals);
  const auto stepped = Sweep(model, signals, integrator);
  double worst = 0;
  for (std::size_t s = 0; s < signals.size(); ++s)
    for (std::size_t i = 0; i < exact[s].size(); ++i) {
      worst = std::max(worst, Relative(exact[s][i].std, stepped[s][i].std));
      ASSERT_GT(exact[s][i].std, 0);
    }
  std::cout << "[ pendulum ] exact transient vs integrator (1e-11): worst rel. std difference "
            << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

// The two natural frequencies of carrier + pendulum at every speed: det(K(ω) − λM) = 0 with
// M = [J + m(R+r)², mr(R+r); mr(R+r), mr²], K(ω) = diag(k, mRrω²).
TEST(Pendulum, CampbellLinesAreTheSpeedDependentEigenvalues) {
  const double j = 0.5, k = 2e4, m = 1.0, r = kR / 4.0;
  const auto model = ModelFromText(CarrierYaml(j, k, 0, 2.0, Pendulum(m, r)));
  const Network net = model->Assemble(model->NominalParameters().data(), {});
  ASSERT_TRUE(net.SpeedDependent());
  const std::vector<double> speeds = {500, 1000, 2000, 4000, 8000};
  const Campbell campbell = ComputeCampbell(net, speeds, {2.0});
  ASSERT_TRUE(campbell.speed_dependent);
  ASSERT_EQ(campbell.frequencies_hz.size(), 2u);
  const double m11 = j + m * (kR + r) * (kR + r), m12 = m * r * (kR + r), m22 = m * r * r;
  for (std::size_t s = 0; s < speeds.size(); ++s) {
    const double w = AngularSpeed(speeds[s]), kp = m * kR * r * w * w;
    // (m11 m22 − m12²) λ² − (k m22 + kp m11) λ + k kp = 0
    const double a = m11 * m22 - m12 * m12, b = -(k * m22 + kp * m11), c = k * kp;
    const double root = std::sqrt(b * b - 4 * a * c);
    const double low = (-b - root) / (2 * a), high = (-b + root) / (2 * a);
    const double to_hz = 1 / (2 * 3.14159265358979323846);
    EXPECT_LT(Relative(campbell.frequencies_hz[0][s], std::sqrt(low) * to_hz), 1e-9);
    EXPECT_LT(Relative(campbell.frequencies_hz[1][s], std::sqrt(high) * to_hz), 1e-9);
  }
  // The tuned pendulum's own line: above the carrier's resonance it follows order 2.
  const double last = AngularSpeed(speeds.back()) * 2.0 / (2 * 3.14159265358979323846);
  EXPECT_LT(Relative(campbell.frequencies_hz[1].back(), last), 0.1);
}

// The energy shares include the pendulum's centrifugal strain: the Rayleigh quotient of every
// mode of the shipped DMF_CPVA is its ω², at speeds where the modes differ.
TEST(Pendulum, ModalEnergiesGiveTheEigenvaluesAtEverySpeed) {
  const auto model = testing::ShippedModel("DMF_CPVA");
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {});
  double worst = 0;
  for (double rpm : {600.0, 1100.0, 2000.0}) {
    for (const auto& mode : ComputeModes(net.AtSpeed(rpm))) {
      const ModeEnergy e = ModalEnergy(*model, params.data(), mode.shape, rpm);
      const double omega = 2 * 3.14159265358979323846 * mode.frequency_hz;
      worst = std::max(worst, Relative(e.stiffness_sum / e.inertia_sum, omega * omega));
    }
  }
  std::cout << "[ pendulum ] DMF_CPVA: Rayleigh quotient against ω² at 3 speeds, worst rel. "
            << worst << "\n";
  EXPECT_LT(worst, 1e-10);
  EXPECT_THROW(ComputeModes(net), std::invalid_argument);  // which speed?
}

// The full kinematics of a pendulum on a carrier turning at ω + θ̇ (no linearization): with
// ψ̇ = ω + θ̇, the Lagrangian ½Jψ̇² + ½m|d/dt(R e^{iψ} + r e^{i(ψ+φ)})|² gives
//   [J + m(R² + r² + 2Rr cos φ)]θ̈ + m(r² + Rr cos φ)φ̈ = T − kθ − dθ̇ + mRr sin φ (2ψ̇φ̇ + φ̇²)
//   m(r² + Rr cos φ)θ̈ + mr²φ̈ = −d_p φ̇ − mRr ψ̇² sin φ.
struct FullPendulum {
  double j, k, d, m, r, dp, omega, order, amplitude;
  void operator()(const std::vector<double>& y, std::vector<double>& dy, double t) const {
    const double phi = y[1], theta_dot = y[2], phi_dot = y[3], psi_dot = omega + theta_dot;
    const double cos_phi = std::cos(phi), sin_phi = std::sin(phi);
    const double m11 = j + m * (kR * kR + r * r + 2 * kR * r * cos_phi);
    const double m12 = m * (r * r + kR * r * cos_phi), m22 = m * r * r;
    const double f1 = amplitude * std::sin(order * omega * t) - k * y[0] - d * theta_dot +
                      m * kR * r * sin_phi * (2 * psi_dot * phi_dot + phi_dot * phi_dot);
    const double f2 = -dp * phi_dot - m * kR * r * psi_dot * psi_dot * sin_phi;
    const double det = m11 * m22 - m12 * m12;
    dy = {theta_dot, phi_dot, (m22 * f1 - m12 * f2) / det, (m11 * f2 - m12 * f1) / det};
  }
};

TEST(Pendulum, FullKinematicsAgreeWithTheLinearizationAtSmallSwings) {
  // ζ ≈ 5% on both: the start-up left by the nonlinear terms dies out within the run.
  const double j = 0.05, k = 2000, d = 1, m = 0.1, n = 2.0, r = kR / (n * n), rpm = 955;
  const double omega = AngularSpeed(rpm), q = 1.5, w = q * omega;
  const double dp = 0.05 * 2 * m * r * r * n * omega;
  // The linear steady state by hand: (K − w²M + iwC) X = (−i, 0) per unit amplitude.
  Eigen::Matrix2cd a;
  const double m11 = j + m * (kR + r) * (kR + r), m12 = m * r * (kR + r), m22 = m * r * r;
  a << k - w * w * m11 + std::complex<double>(0, w * d), -w * w * m12, -w * w * m12,
      m * kR * r * omega * omega - w * w * m22 + std::complex<double>(0, w * dp);
  const Eigen::Vector2cd unit = a.partialPivLu().solve(Eigen::Vector2cd(-1i, 0));

  // The library's linearization agrees with the hand-made one.
  std::string yaml = CarrierYaml(j, k, d, q,
                                 "cp: {on: c, mass: " + Number(m) + ", radius: " + Number(kR) +
                                     ", length: " + Number(r) + ", damping: " + Number(dp) + "}");
  yaml.replace(yaml.find("amplitude: 50"), 13, "amplitude: 1");
  yaml.replace(yaml.find("from: 600, to: 3000, points: 9"), 30, "from: 955, to: 956, points: 2");
  const auto stats = Sweep(ModelFromText(yaml), {"cp.angle"});
  EXPECT_LT(Relative(stats[0][0].std, std::abs(unit(1)) / std::sqrt(2.0)), 1e-10);

  std::cout << "[ pendulum ] swing amplitude [rad]   linear   full kinematics   rel. difference\n";
  std::vector<double> differences;
  for (double swing : {0.003, 0.03, 0.1, 0.3, 0.6}) {
    const double amplitude = swing / std::abs(unit(1));
    const FullPendulum system{j, k, d, m, r, dp, omega, q, amplitude};
    // From the linear steady state at t = 0 (x = Re X, ẋ = Re iwX), for 60 periods; the std
    // of φ over the last 20.
    const Eigen::Vector2cd x = amplitude * unit;
    std::vector<double> y = {x(0).real(), x(1).real(), (1i * w * x(0)).real(),
                             (1i * w * x(1)).real()};
    const double period = 2 * 3.14159265358979323846 / w, step = period / 200;
    double sum = 0, sum_sq = 0;
    int samples = 0;
    namespace odeint = boost::numeric::odeint;
    odeint::integrate_const(
        odeint::make_dense_output(1e-12, 1e-12, odeint::runge_kutta_dopri5<std::vector<double>>()),
        system, y, 0.0, 60 * period, step, [&](const std::vector<double>& s, double t) {
          if (t < 40 * period - 1e-12 || samples >= 4000) return;
          sum += s[1], sum_sq += s[1] * s[1], ++samples;
        });
    const double mean = sum / samples, full = std::sqrt(sum_sq / samples - mean * mean);
    const double linear = swing / std::sqrt(2.0);
    differences.push_back(Relative(full, linear));
    std::cout << "[ pendulum ] " << std::setw(12) << swing << "   " << std::setw(10) << linear
              << "   " << std::setw(12) << full << "   " << differences.back() << "\n";
  }
  EXPECT_LT(differences[0], 1e-3);
  EXPECT_LT(differences[1], 1e-2);
  EXPECT_GT(differences.back(), 1e-2) << "at a 0.6 rad swing the linearization should be off";
  for (std::size_t i = 1; i < differences.size(); ++i)
    EXPECT_GT(differences[i], differences[i - 1]);
}

}  // namespace
}  // namespace torsion
