// Exact derivatives of the transient objective (Evaluator::EvaluateTermsJacobian, from the
// eigenpairs' perturbation) against central differences of the objective itself: the ten
// published designs, 30 random ones, an overdamped and a nearly defective design.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solvers/linear/state_modes.hpp"
#include "test_models.hpp"
#include "torsion/transient.hpp"

namespace torsion {
namespace {

// ∂F/∂x_j by Richardson-extrapolated central differences (error O(h⁴)) at steps of 1e-3 … 1e-5
// of the parameter's range, keeping the estimate closest to the one at the next wider step
// (as Ridders' method does): the wide steps lose near resonances and critical damping, the
// narrow ones to rounding.
std::vector<double> ReferenceGradient(const Evaluator& evaluator, const std::vector<double>& x,
                                      int m) {
  const int d = evaluator.dimension();
  const auto& space = evaluator.design_space();
  std::vector<double> f(evaluator.objective_count()), g(d);
  const auto objective = [&](std::vector<double> at, int j, double step) {
    at[j] += step;
    EXPECT_EQ(evaluator.Evaluate(at.data(), f.data()), EvalStatus::kOk);
    return f[m];
  };
  for (int j = 0; j < d; ++j) {
    double previous = NAN, best_gap = INFINITY;
    for (double relative : {1e-3, 3e-4, 1e-4, 3e-5, 1e-5}) {
      const double h = relative * (space.upper[j] - space.lower[j]);
      const double wide = (objective(x, j, h) - objective(x, j, -h)) / (2 * h);
      const double narrow = (objective(x, j, h / 2) - objective(x, j, -h / 2)) / h;
      const double estimate = (4 * narrow - wide) / 3;
      const double gap = std::abs(estimate - previous);
      if (gap < best_gap) best_gap = gap, g[j] = estimate;
      previous = estimate;
    }
  }
  return g;
}

struct GradientCheck {
  double error = 0;  // max_j |Δg_j|·range_j / max_j |g_j|·range_j
  double worst_term = 0;
  bool exact = false;
};

GradientCheck Check(const Evaluator& evaluator, const std::vector<double>& x, int m = 0) {
  const int d = evaluator.dimension(), terms = evaluator.TermCount(m);
  const auto& space = evaluator.design_space();
  auto ws = evaluator.MakeWorkspace();
  std::vector<double> t(terms), jacobian(static_cast<std::size_t>(terms) * d);
  GradientCheck check;
  EXPECT_EQ(
      evaluator.EvaluateTermsJacobian(x.data(), m, t.data(), jacobian.data(), *ws, &check.exact),
      EvalStatus::kOk);
  // The terms are those EvaluateTerms gives.
  std::vector<double> plain(terms);
  EXPECT_EQ(evaluator.EvaluateTerms(x.data(), m, plain.data(), *ws), EvalStatus::kOk);
  for (int i = 0; i < terms; ++i)
    check.worst_term = std::max(check.worst_term, std::abs(t[i] - plain[i]) / std::abs(plain[i]));
  const std::vector<double> reference = ReferenceGradient(evaluator, x, m);
  double scale = 0;
  for (int j = 0; j < d; ++j)
    scale = std::max(scale, std::abs(reference[j]) * (space.upper[j] - space.lower[j]));
  for (int j = 0; j < d; ++j) {
    double g = 0;
    for (int i = 0; i < terms; ++i) g += jacobian[static_cast<std::size_t>(i) * d + j];
    check.error = std::max(check.error,
                           std::abs(g - reference[j]) * (space.upper[j] - space.lower[j]) / scale);
  }
  return check;
}

Evaluator MakeEvaluator(const std::shared_ptr<const Model>& model, const std::string& scenario) {
  return Evaluator(model, model->ScenarioParameters(scenario), model->protocol(), model->speeds());
}

TEST(Gradient, ExactOnTheTenPublishedDesigns) {
  for (const auto& published : testing::PublishedDesigns()) {
    const auto model = testing::ShippedModel(published.model);
    const Evaluator evaluator = MakeEvaluator(model, published.scenario);
    const GradientCheck check = Check(evaluator, published.design);
    EXPECT_TRUE(check.exact) << published.model << " " << published.scenario;
    EXPECT_LT(check.error, 1e-6) << published.model << " " << published.scenario;
    EXPECT_LT(check.worst_term, 1e-12) << published.model << " " << published.scenario;
    std::cout << published.model << " " << published.scenario << ": gradient error " << check.error
              << ", terms " << check.worst_term << "\n";
  }
}

TEST(Gradient, ExactOnThirtyRandomDesigns) {
  std::mt19937 random(20261217);
  int case_index = 0;
  for (const char* name : {"psptsTMF", "psptTMF", "pstsTMF", "ptsTMF", "DMF"})
    for (const char* scenario : {"low", "high"}) {
      const auto model = testing::ShippedModel(name);
      const Evaluator evaluator = MakeEvaluator(model, scenario);
      const auto& space = evaluator.design_space();
      for (int k = 0; k < 3; ++k, ++case_index) {
        std::vector<double> x(evaluator.dimension());
        for (int j = 0; j < evaluator.dimension(); ++j)
          x[j] = std::uniform_real_distribution<double>(space.lower[j], space.upper[j])(random);
        const GradientCheck check = Check(evaluator, x);
        EXPECT_TRUE(check.exact) << name << " " << scenario << " " << k;
        EXPECT_LT(check.error, 1e-6) << name << " " << scenario << " " << k;
        std::cout << name << " " << scenario << " #" << k << ": gradient error " << check.error
                  << "\n";
      }
    }
  EXPECT_EQ(case_index, 30);
}

// A wheel on the transmission spring with an absorber whose damping is a design parameter.
std::shared_ptr<const Model> AbsorberModel() {
  return testing::ModelFromText(R"(format: 1
name: absorber
parameters: {T_m: 300, a_e: 500}
nodes: {p: {inertia: J_p}, a: {inertia: J_a}, v: {shaft: engine}}
couplings:
  g: {between: [p, v], stiffness: 1.0e5, damping: 0.1}
  pa: {between: [p, a], stiffness: k_a, damping: c_a}
torques: {engine: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: a_e}]}}
design:
  J_p: {nominal: 1.0, bounds: [0.5, 2.0]}
  J_a: {nominal: 0.05, bounds: [0.01, 0.1]}
  k_a: {nominal: 2000, bounds: [1000, 4000]}
  c_a: {nominal: 3000, bounds: [0, 5000]}
speeds: {from: 600, to: 2000, points: 71}
protocol: {kind: transient, duration: 2.0}
objectives: {F1: {std_of: g.torque, over: speeds, divide_by: T_m}}
)");
}

// The eigenvalues and the eigenvector condition of a design of the absorber model.
StateModes ModesOf(const Model& model, const Evaluator& evaluator, const std::vector<double>& x) {
  const std::vector<double> params = evaluator.ParametersOf(x.data());
  const Network net = model.Assemble(params.data(), {});
  StateModes modes;
  EXPECT_TRUE(DecomposeState(net, net.StateMatrix(), modes));
  return modes;
}

TEST(Gradient, ExactOnAnOverdampedDesign) {
  const auto model = AbsorberModel();
  const Evaluator evaluator = MakeEvaluator(model, "");
  const std::vector<double> x = {1.0, 0.05, 2000, 3000};  // c_a ≫ 2√(k_a·J_a) = 20
  const StateModes modes = ModesOf(*model, evaluator, x);
  int real_modes = 0;
  for (int k = 0; k < modes.lambda.size(); ++k) real_modes += modes.lambda(k).imag() == 0.0;
  EXPECT_EQ(real_modes, 2);
  const GradientCheck check = Check(evaluator, x);
  EXPECT_TRUE(check.exact);
  EXPECT_LT(check.error, 1e-6);
  std::cout << "overdamped: gradient error " << check.error << "\n";
}

TEST(Gradient, ExactOnANearlyDefectiveDesign) {
  // The absorber's pair meets on the real axis at critical damping: scan c_a for the worst
  // eigenvector condition the modal form still takes.
  const auto model = AbsorberModel();
  const Evaluator evaluator = MakeEvaluator(model, "");
  std::vector<double> x = {1.0, 0.05, 2000, 0};
  double best_c = 0, best_rcond = 1;
  for (double c = 15; c <= 25; c += 1e-3) {
    x[3] = c;
    const double rcond = ModesOf(*model, evaluator, x).rcond;
    if (rcond > ExactTransientSolver::kMinEigenvectorRcond && rcond < best_rcond)
      best_rcond = rcond, best_c = c;
  }
  x[3] = best_c;
  EXPECT_LT(best_rcond, 1e-4);
  const GradientCheck check = Check(evaluator, x);
  EXPECT_TRUE(check.exact);
  EXPECT_LT(check.error, 1e-6);
  std::cout << "nearly defective (c_a = " << best_c << ", rcond " << best_rcond
            << "): gradient error " << check.error << "\n";
}

}  // namespace
}  // namespace torsion
