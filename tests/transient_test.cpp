// Exact transient statistics: against an analytic time response, against the periodic steady
// state over a late window, and against the Van Loan method at the edges of the design space
// (no damping, large damping, critical damping, repeated eigenvalues).
#include "torsion/transient.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

#include "solvers/linear/van_loan.hpp"
#include "test_models.hpp"
#include "torsion/steady_state.hpp"

namespace torsion {
namespace {

using Complex = std::complex<double>;

TEST(WindowIntegral, MatchesClosedFormAndSmallArgumentLimit) {
  const Complex s(-0.3, 2.0);
  const Complex expected = (std::exp(s * 5.0) - std::exp(s * 1.0)) / s;
  EXPECT_NEAR(std::abs(WindowIntegral(s, 1.0, 4.0) - expected), 0.0, 1e-13);
  EXPECT_NEAR(std::abs(WindowIntegral(Complex(0, 0), 2.0, 3.0) - 3.0), 0.0, 1e-15);
  const Complex tiny(1e-9, -2e-9);  // (e^{sD} − 1)/s → D(1 + sD/2)
  EXPECT_NEAR(std::abs(WindowIntegral(tiny, 0.0, 3.0) - 3.0 * (1.0 + tiny * 1.5)), 0.0, 1e-15);
}

// Independent check: the analytic response of J x'' + c x' + k x = T + a sin Ωt from rest,
// sampled finely and integrated by Simpson's rule.
double OneDofTransientStd(double j, double k, double c, double mean, double a, double rpm,
                          double duration) {
  const double w = 3 * AngularSpeed(rpm);
  const double wn = std::sqrt(k / j), zeta = c / (2 * std::sqrt(k * j));
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const Complex x_h = Complex(0, -a) / Complex(k - j * w * w, c * w);  // Re(X e^{iΩt})
  const double amp_a = -(mean / k + x_h.real());
  const double amp_b = (zeta * wn * amp_a - (Complex(0, w) * x_h).real()) / wd;
  auto torque = [&](double t) {
    const Complex e = std::exp(Complex(0, w * t));
    const double decay = std::exp(-zeta * wn * t);
    const double x =
        mean / k + (x_h * e).real() + decay * (amp_a * std::cos(wd * t) + amp_b * std::sin(wd * t));
    const double v = (Complex(0, w) * x_h * e).real() +
                     decay * ((-zeta * wn * amp_a + wd * amp_b) * std::cos(wd * t) +
                              (-zeta * wn * amp_b - wd * amp_a) * std::sin(wd * t));
    return k * x + c * v;
  };
  const int n = 2000000;
  const double h = duration / n;
  double s1 = 0, s2 = 0;
  for (int i = 0; i <= n; ++i) {
    const double weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    const double y = torque(i * h) - mean;
    s1 += weight * y;
    s2 += weight * y * y;
  }
  const double m1 = s1 * h / 3 / duration, m2 = s2 * h / 3 / duration;
  return std::sqrt(m2 - m1 * m1);
}

TEST(ExactTransient, OneDofMatchesAnalyticResponse) {
  const double j = 0.5, k = 2.0e4, c = 10.0, mean = 100, a = 50;
  const auto model = testing::ModelFromText(testing::OneDofYaml(j, k, c, mean, a));
  const auto params = model->NominalParameters();
  const Network net = model->Assemble(params.data(), {model->FindSignal("g.torque")});
  ExactTransientSolver solver(0.0, 2.0);
  ASSERT_TRUE(solver.Prepare(net));
  EXPECT_FALSE(solver.used_fallback());
  for (double rpm : {600.0, 1000.0, 1350.0}) {
    SignalStats stats;
    solver.Compute(rpm, &stats);
    const double expected = OneDofTransientStd(j, k, c, mean, a, rpm, 2.0);
    EXPECT_NEAR(stats.std / expected, 1.0, 1e-9) << rpm;
  }
}

TEST(ExactTransient, LateWindowEqualsPeriodicSteadyState) {
  // Over [200, 210] s the start-up transient has decayed; 10 s holds a whole number of
  // periods of the 3rd order at every speed of the 10-rpm grid, so the two must agree.
  const auto model = testing::ShippedModel("psptsTMF");
  const auto params = model->ScenarioParameters("high");
  std::vector<int> signals;
  for (const char* s : {"g.torque", "ps.torque", "pt.torque", "ts.torque"})
    signals.push_back(model->FindSignal(s));
  const Network net = model->Assemble(params.data(), signals);
  ExactTransientSolver late(200.0, 10.0);
  SteadyStateSolver steady;
  ASSERT_TRUE(late.Prepare(net));
  ASSERT_TRUE(steady.Prepare(net));
  std::vector<SignalStats> a(4), b(4);
  for (double rpm = 600; rpm <= 2000; rpm += 70) {
    late.Compute(rpm, a.data());
    steady.Compute(rpm, b.data());
    for (int o = 0; o < 4; ++o) {
      EXPECT_NEAR(a[o].std / b[o].std, 1.0, 1e-8) << rpm << " " << o;
      EXPECT_NEAR(a[o].mean, b[o].mean, 1e-6 * (1 + std::abs(b[o].mean)));
    }
  }
}

// Exact (modal, with its fallback) and Van Loan on one design at a few speeds.
void ExpectExactMatchesVanLoan(const std::shared_ptr<const Model>& model,
                               std::vector<double> params, double tolerance,
                               bool* used_fallback = nullptr) {
  std::vector<int> signals;
  for (const auto& c : model->spec().couplings)
    signals.push_back(model->FindSignal(c.name + ".torque"));
  const Network net = model->Assemble(params.data(), signals);
  ExactTransientSolver exact(0.0, 9.3);
  VanLoanSolver van_loan(0.0, 9.3);
  ASSERT_TRUE(exact.Prepare(net));
  ASSERT_TRUE(van_loan.Prepare(net));
  if (used_fallback) *used_fallback = exact.used_fallback();
  std::vector<SignalStats> a(signals.size()), b(signals.size());
  for (double rpm : {600.0, 810.0, 1140.0, 1600.0, 2000.0}) {
    exact.Compute(rpm, a.data());
    van_loan.Compute(rpm, b.data());
    for (std::size_t o = 0; o < signals.size(); ++o) {
      EXPECT_NEAR(a[o].std / b[o].std, 1.0, tolerance) << rpm << " rpm, " << net.outputs[o].name;
      EXPECT_NEAR(a[o].mean / b[o].mean, 1.0, tolerance) << rpm << " rpm, " << net.outputs[o].name;
    }
  }
}

std::vector<double> WithDesign(const std::shared_ptr<const Model>& model,
                               const std::string& scenario,
                               const std::vector<std::pair<const char*, double>>& sets) {
  auto params = model->ScenarioParameters(scenario);
  const auto& published = testing::PublishedDesigns()[0].design;  // psptsTMF, Table 1
  if (model->name() == "psptsTMF") std::copy(published.begin(), published.end(), params.begin());
  for (const auto& [name, value] : sets) params[model->FindParameter(name)] = value;
  return params;
}

TEST(ExactTransient, AgreesWithVanLoanOnPublishedDesign) {
  const auto model = testing::ShippedModel("psptsTMF");
  ExpectExactMatchesVanLoan(model, WithDesign(model, "low", {}), 1e-8);
}

TEST(ExactTransient, ZeroDampingOnTheAbsorberCouplings) {
  const auto model = testing::ShippedModel("psptsTMF");
  ExpectExactMatchesVanLoan(
      model, WithDesign(model, "low", {{"c_ps", 0}, {"c_pt", 0}, {"c_ts", 0}}), 1e-8);
}

TEST(ExactTransient, LargestDamping) {
  const auto model = testing::ShippedModel("psptsTMF");
  ExpectExactMatchesVanLoan(
      model,
      WithDesign(model, "high", {{"c_ps", 150}, {"c_pt", 150}, {"c_ts", 150}, {"J_t", 0.05}}),
      1e-8);
}

TEST(ExactTransient, CriticalDampingFallsBackAndStaysAccurate) {
  const double j = 0.5, k = 2.0e4;
  const double critical = 2 * std::sqrt(k * j);
  for (double factor : {1.0, 1.0 - 1e-9, 1.0 + 1e-9}) {
    const auto model =
        testing::ModelFromText(testing::OneDofYaml(j, k, critical * factor, 100, 50));
    bool fallback = false;
    ExpectExactMatchesVanLoan(model, model->NominalParameters(), 1e-7, &fallback);
    EXPECT_TRUE(fallback) << "eigenvectors nearly parallel at factor " << factor;
  }
}

TEST(ExactTransient, RepeatedEigenvaluesOfTwoIdenticalAbsorbers) {
  // Two identical tertiary wheels on the primary: a repeated eigenvalue pair.
  const auto model = testing::ModelFromText(
      "format: 1\nname: twin\nparameters: {T_m: 300, a_e: 500}\n"
      "nodes: {p: {inertia: 1.5}, s: {inertia: 0.1}, t1: {inertia: 0.2}, t2: {inertia: 0.2},"
      " v: {shaft: engine}}\n"
      "couplings: {ps: {between: [p, s], stiffness: 3000, damping: 20},"
      " a1: {between: [p, t1], stiffness: 5000, damping: 5},"
      " a2: {between: [p, t2], stiffness: 5000, damping: 5},"
      " g: {between: [s, v], stiffness: 1e5, damping: 0.1}}\n"
      "torques: {e: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: a_e}]}}\n"
      "speeds: {from: 600, to: 2000, points: 5}\nprotocol: {kind: transient, duration: 9.3}\n"
      "objectives: {F: {std_of: g.torque, over: speeds}}\n");
  ExpectExactMatchesVanLoan(model, model->NominalParameters(), 1e-7);
}

}  // namespace
}  // namespace torsion

namespace torsion {
namespace {

TEST(ExactTransient, VectorizedGridEqualsSpeedBySpeed) {
  const auto model = testing::ShippedModel("psptsTMF");
  std::vector<int> signals;
  for (const char* s : {"g.torque", "ps.torque", "pt.torque", "ts.torque", "t.speed"})
    signals.push_back(model->FindSignal(s));
  const std::vector<double> speeds = SpeedGrid{600, 2000, 29}.Speeds();
  for (double t0 : {0.0, 3.0}) {
    for (const auto& d : testing::PublishedDesigns()) {
      if (std::string(d.model) != "psptsTMF") continue;
      auto params = model->ScenarioParameters(d.scenario);
      std::copy(d.design.begin(), d.design.end(), params.begin());
      const Network net = model->Assemble(params.data(), signals);
      ExactTransientSolver solver(t0, 9.3);
      ASSERT_TRUE(solver.Prepare(net));
      ASSERT_FALSE(solver.used_fallback());  // the vectorized path, not Van Loan's
      std::vector<SignalStats> grid(speeds.size() * signals.size()), one(signals.size());
      solver.ComputeGrid(speeds, grid.data());
      for (std::size_t i = 0; i < speeds.size(); ++i) {
        solver.Compute(speeds[i], one.data());
        for (std::size_t o = 0; o < signals.size(); ++o) {
          EXPECT_NEAR(grid[i * signals.size() + o].std / one[o].std, 1.0, 1e-12);
          EXPECT_NEAR(grid[i * signals.size() + o].mean, one[o].mean,
                      1e-9 * (1 + std::abs(one[o].mean)));
        }
      }
    }
  }
}

// The vectorized grid against the single-speed sums on what the shipped models do not have:
// two orders with phases, overdamped (real) modes, an undamped network with speeds a hair above
// its resonances, a window that starts late, and a grid that is not a whole number of blocks.
TEST(ExactTransient, VectorizedGridEqualsSpeedBySpeedOnEveryKindOfMode) {
  const auto model = testing::ModelFromText(
      "format: 1\nname: orders\nparameters: {c_a: 5, c_ps: 20}\n"
      "nodes: {p: {inertia: 1.5}, s: {inertia: 0.1}, t: {inertia: 0.2}, v: {shaft: engine}}\n"
      "couplings: {ps: {between: [p, s], stiffness: 3000, damping: c_ps},"
      " a: {between: [p, t], stiffness: 5000, damping: c_a},"
      " g: {between: [s, v], stiffness: 1e5, damping: 0.1}}\n"
      "torques: {e: {on: p, mean: 300, harmonics: [{order: 1.5, amplitude: 200, phase: 0.7},"
      " {order: 3, amplitude: 500}]}}\n"
      "speeds: {from: 600, to: 2000, points: 5}\nprotocol: {kind: transient, duration: 9.3}\n"
      "objectives: {F: {std_of: g.torque, over: speeds}}\n");
  std::vector<int> signals;
  for (const char* s : {"g.torque", "ps.torque", "a.torque", "t.speed"})
    signals.push_back(model->FindSignal(s));
  const int c_a = model->FindParameter("c_a"), c_ps = model->FindParameter("c_ps");
  struct Case {
    const char* name;
    double c_a, c_ps;
  };
  for (const Case& c : {Case{"light damping", 5, 20}, Case{"overdamped absorber", 3000, 20},
                        Case{"undamped ps and a", 0, 0}}) {
    SCOPED_TRACE(c.name);
    auto params = model->NominalParameters();
    params[c_a] = c.c_a, params[c_ps] = c.c_ps;
    const Network net = model->Assemble(params.data(), signals);
    const Eigen::VectorXcd lambda =
        Eigen::EigenSolver<Eigen::MatrixXd>(net.StateMatrix()).eigenvalues();
    std::vector<double> speeds = SpeedGrid{600, 2000, 37}.Speeds();
    bool real_mode = false;
    for (int k = 0; k < lambda.size(); ++k) {
      real_mode |= lambda(k).imag() == 0.0;
      // Order 3 a hair (1e-5) above this mode's damped frequency, if it lies in the range.
      const double rpm =
          (1 + 1e-5) * lambda(k).imag() / 3.0 * 60.0 / (2.0 * 3.14159265358979323846);
      if (rpm > 600 && rpm < 2000) speeds.push_back(rpm);
    }
    std::sort(speeds.begin(), speeds.end());
    if (std::string(c.name) == "overdamped absorber") EXPECT_TRUE(real_mode);
    ExactTransientSolver solver(0.5, 9.3);
    ASSERT_TRUE(solver.Prepare(net));
    ASSERT_FALSE(solver.used_fallback());
    std::vector<SignalStats> grid(speeds.size() * signals.size()), one(signals.size());
    solver.ComputeGrid(speeds, grid.data());
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      solver.Compute(speeds[i], one.data());
      for (std::size_t o = 0; o < signals.size(); ++o) {
        EXPECT_NEAR(grid[i * signals.size() + o].std / one[o].std, 1.0, 1e-12)
            << speeds[i] << " rpm, signal " << o;
        EXPECT_NEAR(grid[i * signals.size() + o].mean, one[o].mean,
                    1e-9 * (1 + std::abs(one[o].mean)));
      }
    }
  }
}

}  // namespace
}  // namespace torsion
