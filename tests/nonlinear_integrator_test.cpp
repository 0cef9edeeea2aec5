// The integrator of networks with coupling laws against physics: a Coulomb stick–slip response
// known in closed form, the energy balance, laws that reduce to linear, tanh → Coulomb as
// ε → 0, LuGre's passivity and its linearization at stick, convergence with the tolerance.
#include "solvers/nonlinear/nonlinear_integrator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>

#include "solvers/nonlinear/hybrid_system.hpp"  // the regimes, internal
#include "test_models.hpp"

namespace torsion {
namespace {

using testing::ModelFromText;
using testing::ShippedModel;

constexpr double kPi = 3.14159265358979323846;

// One inertia J on a coupling to the shaft, driven by a mean torque F and a·sin(3ωt).
std::string OneDof(const std::string& coupling, double mean, double amplitude) {
  return "format: 1\nname: one\n"
         "nodes: {p: {inertia: 0.1}, v: {shaft: engine}}\n"
         "couplings: {g: {between: [p, v], " +
         coupling +
         "}}\n"
         "torques: {e: {on: p, mean: " +
         std::to_string(mean) + ", harmonics: [{order: 3, amplitude: " + std::to_string(amplitude) +
         "}]}}\n"
         "speeds: {from: 600, to: 2000, points: 3}\n"
         "protocol: {kind: transient, duration: 1.0}\n"
         "objectives: {F: {std_of: g.torque, over: speeds}}\n";
}

Network Assemble(const Model& model, const std::vector<std::string>& signals) {
  std::vector<int> indices;
  for (const auto& s : signals) indices.push_back(model.FindSignal(s));
  return model.Assemble(model.NominalParameters().data(), indices);
}

// J ẍ + k x = F − T·sgn(ẋ) from rest, F = 10 T: half-cycles about (F ∓ T)/k, each π/ω long and
// 2T/k smaller, until the spring holds at x = 10 T/k after five of them.
double CoulombStepResponse(double t, double j, double k, double f, double friction) {
  const double omega = std::sqrt(k / j);
  double x0 = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double center = (f - (i % 2 == 0 ? 1 : -1) * friction) / k;
    const double start = i * kPi / omega;
    if (t < start + kPi / omega) return center + (x0 - center) * std::cos(omega * (t - start));
    x0 = 2 * center - x0;
  }
  return x0;
}

TEST(NonlinearIntegrator, CoulombStickSlipMatchesTheClosedForm) {
  const auto model = ModelFromText(
      OneDof("stiffness: 1000, damping: 0, friction: {law: coulomb, torque: 1}", 10.0, 0.0));
  const Network net = Assemble(*model, {"p.angle", "g.torque"});
  const NonlinearHistory h = SimulateNonlinear(net, 1000, 0.3, 1e-3, 1e-12);
  ASSERT_TRUE(h.ok);
  double worst = 0.0;
  for (std::size_t i = 0; i < h.time_s.size(); ++i)
    worst = std::max(
        worst, std::abs(h.outputs[0][i] - CoulombStepResponse(h.time_s[i], 0.1, 1000, 10.0, 1.0)));
  EXPECT_LT(worst, 1e-9) << "rad, against amplitudes of 0.009 rad";
  EXPECT_EQ(h.events, 5) << "four reversals and the final stick";
  EXPECT_NEAR(h.outputs[0].back(), 0.01, 1e-11);
  EXPECT_NEAR(h.outputs[1].back(), 10.0, 1e-8) << "stuck: spring and friction carry F";
  // Energy: F·x = friction work 50 T²/k + spring energy 50 T²/k, and the balance.
  const EnergyAccount& e = h.energy.back();
  EXPECT_NEAR(e.input_work, 0.1, 1e-9 * 0.1);
  EXPECT_NEAR(e.friction_work, 0.05, 1e-9 * 0.05);
  EXPECT_NEAR(e.stored, 0.05, 1e-9 * 0.05);
  for (const auto& a : h.energy)
    EXPECT_NEAR(a.input_work, a.absorbed + a.stored, 1e-9 * std::max(a.input_work, 1e-3));
}

double WorstImbalance(const NonlinearHistory& h) {
  double worst = 0.0;
  for (const auto& e : h.energy)
    worst = std::max(worst, std::abs(e.input_work - e.absorbed - e.stored) /
                                std::max(std::abs(e.input_work), 1e-30));
  return worst;
}

// A DMF with a two-stage arc spring, Coulomb hysteresis between the wheels and a gap at the
// transmission input: every kind of event.
std::string NonlinearDmf(const std::string& friction = "{law: coulomb, torque: 20, static: 25}") {
  std::string text =
      "format: 1\nname: dmf_nl\n"
      "nodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, v: {shaft: engine}}\n"
      "couplings:\n"
      "  ps: {between: [p, s], spring: {breaks: [0.02], stiffness: [12732, 40000]},"
      " damping: 30, friction: " +
      friction +
      "}\n"
      "  g: {between: [s, v], stiffness: 1e5, damping: 0.1, backlash: 0.002}\n"
      "torques: {e: {on: p, mean: 300, harmonics: [{order: 3, amplitude: 500}]}}\n"
      "speeds: {from: 600, to: 2000, points: 3}\n"
      "protocol: {kind: transient, duration: 1.0}\n"
      "objectives: {F1: {std_of: g.torque, over: speeds}, "
      "F3: {std_of: ps.torque, over: speeds}}\n";
  return text;
}

TEST(NonlinearIntegrator, EnergyBalanceHoldsThroughStagesGapAndStickSlip) {
  const auto model = ModelFromText(NonlinearDmf());
  const Network net = Assemble(*model, {"ps.torque", "g.torque"});
  const NonlinearHistory h = SimulateNonlinear(net, 950, 0.5, 1e-3, 1e-12);
  ASSERT_TRUE(h.ok);
  EXPECT_GT(h.events, 50);
  const double imbalance = WorstImbalance(h);
  std::cout << "[ energy ] DMF with stages, gap and Coulomb at 950 rpm, " << h.events
            << " events: worst |W − D − E|/W = " << imbalance << "\n";
  EXPECT_LT(imbalance, 1e-9);
  for (const auto& e : h.energy) EXPECT_GE(e.friction_work, -1e-12) << "friction is passive";
}

// Stages with equal stiffness, no gap, zero friction: the linear DMF.
TEST(NonlinearIntegrator, LawsThatAreLinearGiveTheLinearResult) {
  const auto linear = ShippedModel("DMF");
  ModelSpec spec = linear->spec();
  CouplingSpec& ps = spec.couplings[0];
  ps.staged = true;
  ps.spring.breaks = {ValueSpec::Number(0.01), ValueSpec::Number(0.05)};
  ps.spring.stiffness = {ps.stiffness, ps.stiffness, ps.stiffness};
  ps.has_backlash = true;
  ps.friction.law = FindFrictionLaw("coulomb");
  ps.friction.values = {ValueSpec::Number(0.0), ValueSpec()};  // torque, static (absent)
  ps.friction.given = {true, false};
  spec.couplings[1].has_backlash = true;  // backlash: 0
  const auto nonlinear = Model::Compile(spec);
  ASSERT_EQ(nonlinear->physics(), NetworkPhysics::kPiecewiseLinear);
  const SpeedGrid grid{600, 2000, 5};
  SolverOptions integrator;
  integrator.method = TransientMethod::kIntegrator;
  integrator.integrator_tolerance = 1e-10;
  const Evaluator exact(linear, linear->ScenarioParameters("low"), linear->protocol(), grid);
  const Evaluator integrated(nonlinear, nonlinear->ScenarioParameters("low"), nonlinear->protocol(),
                             grid, integrator);
  const std::vector<double> design = linear->design_space().nominal;
  std::vector<double> a(exact.objective_count()), b(a.size());
  ASSERT_EQ(exact.Evaluate(design.data(), a.data()), EvalStatus::kOk);
  ASSERT_EQ(integrated.Evaluate(design.data(), b.data()), EvalStatus::kOk);
  for (std::size_t m = 0; m < a.size(); ++m) {
    std::cout << "[ linear limit ] " << exact.objective_names()[m] << ": exact " << a[m]
              << ", laws integrated " << b[m] << " (rel " << std::abs(b[m] / a[m] - 1) << ")\n";
    EXPECT_NEAR(b[m], a[m], 1e-8 * std::abs(a[m]));
  }
}

TEST(NonlinearIntegrator, TanhApproachesCoulombAsItsSpeedShrinks) {
  double previous = 1e9;
  for (double eps : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const auto model = ModelFromText(
        OneDof("stiffness: 1000, damping: 0, friction: {law: tanh, torque: 1, speed: " +
                   std::to_string(eps) + "}",
               10.0, 0.0));
    const NonlinearHistory h =
        SimulateNonlinear(Assemble(*model, {"p.angle"}), 1000, 0.2, 1e-3, 1e-9);
    ASSERT_TRUE(h.ok);
    double worst = 0.0;
    for (std::size_t i = 0; i < h.time_s.size(); ++i)
      worst = std::max(worst, std::abs(h.outputs[0][i] -
                                       CoulombStepResponse(h.time_s[i], 0.1, 1000, 10.0, 1.0)));
    std::cout << "[ tanh ] eps = " << eps << " rad/s: worst |x − x_coulomb| = " << worst
              << " rad\n";
    EXPECT_LT(worst, previous);
    previous = worst;
  }
  EXPECT_LT(previous, 2e-5) << "rad, against amplitudes of 0.009 rad";
}

std::string LuGre(double coulomb) {
  return "stiffness: 1000, damping: 0.5, friction: {law: lugre, sigma0: 1e5, sigma1: 50, "
         "sigma2: 0.2, coulomb: " +
         std::to_string(coulomb) + ", static: " + std::to_string(1.5 * coulomb) +
         ", stribeck_speed: 0.01}";
}

TEST(NonlinearIntegrator, LuGreIsPassiveAndConservesEnergy) {
  const auto model = ModelFromText(OneDof(LuGre(5.0), 10.0, 40.0));
  const NonlinearHistory h =
      SimulateNonlinear(Assemble(*model, {"g.torque"}), 900, 0.5, 1e-4, 1e-10);
  ASSERT_TRUE(h.ok);
  double least = 1e9;
  for (const auto& e : h.energy) least = std::min(least, e.friction_work);
  std::cout << "[ lugre ] least friction work along the trajectory " << least << " J, final "
            << h.energy.back().friction_work << " J, worst imbalance " << WorstImbalance(h) << "\n";
  EXPECT_GE(least, -1e-12);
  EXPECT_GT(h.energy.back().friction_work, 0.0);
  EXPECT_LT(WorstImbalance(h), 1e-8);
}

// Far below the Coulomb torque the bristles stay stuck: LuGre is then a spring σ0 and a damper
// σ1 + σ2 in parallel with the coupling's own.
TEST(NonlinearIntegrator, LuGreAtStickIsItsLinearization) {
  const auto lugre = ModelFromText(OneDof(LuGre(50.0), 0.0, 0.05));
  const auto linear = ModelFromText(OneDof("stiffness: 101000, damping: 50.7", 0.0, 0.05));
  const SpeedGrid grid{600, 2000, 3};
  SolverOptions options;
  options.integrator_tolerance = 1e-10;
  const Evaluator a(lugre, lugre->NominalParameters(), lugre->protocol(), grid, options);
  const Evaluator b(linear, linear->NominalParameters(), linear->protocol(), grid);
  double fa = 0, fb = 0;
  ASSERT_EQ(a.Evaluate(nullptr, &fa), EvalStatus::kOk);
  ASSERT_EQ(b.Evaluate(nullptr, &fb), EvalStatus::kOk);
  std::cout << "[ lugre ] stuck response " << fa << ", linearization " << fb << " (rel "
            << std::abs(fa / fb - 1) << ")\n";
  EXPECT_NEAR(fa, fb, 1e-3 * fb);
}

// The Jacobian the integrator uses, at rest: LuGre's bristle state z follows the twist (ż = ẋ),
// so the eigenvalues are those of the coupling with a spring σ0 and a damper σ1 + σ2 added,
// and one zero (z − x stays constant).
TEST(NonlinearIntegrator, LuGreStickLinearizationEigenvalues) {
  const auto model = ModelFromText(OneDof(LuGre(50.0), 0.0, 0.0));
  const Network net = Assemble(*model, {"g.torque"});
  internal::HybridSystem system(net);
  system.SetSpeed(1000);
  std::vector<double> y(system.size(), 0.0);
  system.StartRegime(0.0, y.data());
  Eigen::MatrixXd jac(system.size(), system.size());
  system.Jacobian(0.0, y.data(), jac);
  Eigen::VectorXcd found = jac.eigenvalues();
  // 0.1 λ² + (0.5 + 50 + 0.2) λ + (1000 + 1e5) = 0
  const double j = 0.1, c = 50.7, k = 101000;
  const std::complex<double> disc = std::sqrt(std::complex<double>(c * c - 4 * j * k));
  std::vector<std::complex<double>> expected = {0.0, (-c + disc) / (2 * j), (-c - disc) / (2 * j)};
  for (const auto& e : expected) {
    double nearest = 1e300;
    for (int i = 0; i < found.size(); ++i) nearest = std::min(nearest, std::abs(found(i) - e));
    EXPECT_LT(nearest, 1e-9 * std::max(1.0, std::abs(e))) << "eigenvalue " << e;
  }
}

TEST(NonlinearIntegrator, ResultsConvergeAsTheToleranceTightens) {
  const auto model = ModelFromText(NonlinearDmf());
  std::vector<double> f[3];
  const double tolerances[3] = {1e-8, 1e-10, 1e-11};
  for (int i = 0; i < 3; ++i) {
    SolverOptions options;
    options.method = TransientMethod::kIntegrator;
    options.integrator_tolerance = tolerances[i];
    const Evaluator e(model, model->NominalParameters(), model->protocol(), model->speeds(),
                      options);
    f[i].resize(e.objective_count());
    ASSERT_EQ(e.Evaluate(nullptr, f[i].data()), EvalStatus::kOk);
  }
  for (std::size_t m = 0; m < f[0].size(); ++m) {
    const double d8 = std::abs(f[0][m] / f[2][m] - 1), d10 = std::abs(f[1][m] / f[2][m] - 1);
    std::cout << "[ convergence ] objective " << m << ": 1e-8 " << f[0][m] << ", 1e-10 " << f[1][m]
              << ", 1e-11 " << f[2][m] << "; rel. to 1e-11: " << d8 << ", " << d10 << "\n";
    EXPECT_LT(d10, 1e-7);
    EXPECT_LT(d8, 1e-5);
  }
}

}  // namespace
}  // namespace torsion
