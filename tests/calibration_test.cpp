// Calibration against synthetic measurements of known designs: noise-free data give the true
// values back; with Gaussian noise of known sigma, the 95% intervals hold the truth in 95% of
// the fits (the covariance is right, not just present); gross outliers bias plain least squares
// and not the Huber loss; a pair the data see only as a sum is reported with its direction.
#include "torsion/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <tuple>

#include "calibration/order_residuals.hpp"
#include "calibration_cases.hpp"
#include "test_models.hpp"
#include "torsion/order_response.hpp"
#include "torsion/parallel.hpp"

namespace torsion {
namespace {

using testing::Indices;
using testing::kFitted;
using testing::kTruth;
using testing::Synthetic;
using testing::ThreeOrderTmf;

double WorstRelative(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t j = 0; j < a.size(); ++j)
    worst = std::max(worst, std::abs(a[j] - b[j]) / std::abs(b[j]));
  return worst;
}

// The residuals at the truth (0: the model's responses are the order response's, another code
// path) and the worst column of the exact Jacobian against Richardson-extrapolated central
// differences of the residuals, relative to the column's largest entry.
std::pair<double, double> JacobianCheck(const Model& model, const std::vector<std::string>& names,
                                        const std::vector<double>& truth, const std::string& signal,
                                        bool phase) {
  const std::vector<OrderPoint> points = Synthetic(model, names, truth, signal, phase);
  const OrderResiduals residuals(model, model.NominalParameters(), Indices(model, names), points);
  const int nr = residuals.residual_count(), np = residuals.parameter_count();
  std::vector<double> x = truth, r(nr), exact(nr * np);
  residuals.Evaluate(x.data(), r.data(), exact.data(), true);
  double worst_residual = 0, scale = 0, worst = 0;
  for (double v : r) worst_residual = std::max(worst_residual, std::abs(v));
  for (const auto& p : points) scale = std::max(scale, p.amplitude);
  for (int j = 0; j < np; ++j) {
    std::vector<double> up(nr), down(nr), up2(nr), down2(nr);
    const double h = 1e-3 * x[j];
    auto at = [&](double dx, std::vector<double>& out) {
      std::vector<double> xs = x;
      xs[j] += dx;
      residuals.Evaluate(xs.data(), out.data(), nullptr, true);
    };
    at(h, up), at(-h, down), at(2 * h, up2), at(-2 * h, down2);
    double column = 0, error = 0;
    for (int i = 0; i < nr; ++i) {
      const double d = (8 * (up[i] - down[i]) - (up2[i] - down2[i])) / (12 * h);
      column = std::max(column, std::abs(d));
      error = std::max(error, std::abs(exact[i * np + j] - d));
    }
    worst = std::max(worst, error / column);
  }
  return {worst_residual / scale, worst};
}

TEST(Calibration, TheExactJacobianIsTheDerivativeOfTheResponse) {
  const auto tmf = ThreeOrderTmf();
  // DMF_CPVA: centrifugal pendulums, every matrix a function of the speed.
  const auto cpva = testing::ShippedModel("DMF_CPVA");
  for (bool phase : {false, true})
    for (const auto& [model, names, truth, signal] :
         {std::tuple{tmf, kFitted, kTruth, "g.torque"},
          std::tuple{cpva, std::vector<std::string>{"J_p", "k_ps", "c_ps"},
                     std::vector<double>{1.5, 9000, 50}, "ps.torque"}}) {
      const auto [residual, worst] = JacobianCheck(*model, names, truth, signal, phase);
      std::cout << "[ calibration ] " << model->name() << ", "
                << (phase ? "amplitude and phase" : "amplitude") << ": |r| " << residual
                << " of the largest amplitude; exact Jacobian vs Richardson differences, worst "
                   "per column "
                << worst << "\n";
      EXPECT_LT(residual, 1e-10);
      EXPECT_LT(worst, 1e-7);
    }
}

TEST(Calibration, NoiseFreeOrderDataGiveTheTrueValuesBack) {
  const auto model = ThreeOrderTmf();
  const std::vector<OrderPoint> points = Synthetic(*model, kFitted, kTruth, "g.torque", false);
  ASSERT_EQ(points.size(), 423u);
  for (bool exact : {true, false}) {
    FitOptions options;
    options.exact_jacobian = exact;
    options.threads = 2;
    const FitResult r = FitOrderResponses(*model, model->NominalParameters(),
                                          Indices(*model, kFitted), points, options);
    const FitStart& first = r.starts[0];
    std::cout << "[ calibration ] psptsTMF, 5 parameters, 423 residuals, "
              << (exact ? "exact Jacobian" : "central differences") << ": from the nominal "
              << "design " << first.iterations << " iterations, worst relative error "
              << WorstRelative(first.to, kTruth) << "; best of " << r.starts.size()
              << " starts (start " << r.best_start << ") " << WorstRelative(r.estimates, kTruth)
              << ", cost " << r.cost << "\n";
    EXPECT_LT(WorstRelative(first.to, kTruth), 1e-8);
    EXPECT_LT(WorstRelative(r.estimates, kTruth), 1e-8);
    EXPECT_EQ(r.unidentified, "");
  }
}

// Noise of standard deviation 2% of each true amplitude, the sigma given with the data.
std::vector<OrderPoint> Noisy(std::vector<OrderPoint> points, unsigned seed, double outliers = 0) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (OrderPoint& p : points) {
    p.has_sigma = true;
    p.sigma = 0.02 * p.amplitude;
    p.amplitude += p.sigma * noise(random);
    if (uniform(random) < outliers) p.amplitude *= 1.5;  // a gross error: 25 sigma
  }
  return points;
}

TEST(Calibration, TheIntervalsHoldTheTruthInNinetyFivePercentOfNoisyFits) {
  const auto model = ThreeOrderTmf();
  const std::vector<OrderPoint> clean = Synthetic(*model, kFitted, kTruth, "g.torque", false);
  const int seeds = 400;
  std::vector<std::vector<int>> inside(seeds, std::vector<int>(kFitted.size()));
  std::vector<int> converged(seeds);
  ParallelRanges(seeds, 2, [&](int begin, int end) {
    for (int seed = begin; seed < end; ++seed) {
      FitOptions options;
      options.starts = 1;
      const FitResult r = FitOrderResponses(*model, model->NominalParameters(),
                                            Indices(*model, kFitted), Noisy(clean, seed), options);
      converged[seed] = r.converged && r.unidentified.empty();
      for (std::size_t j = 0; j < kFitted.size() && converged[seed]; ++j)
        inside[seed][j] = r.intervals[j][0] <= kTruth[j] && kTruth[j] <= r.intervals[j][1];
    }
  });
  std::cout << "[ calibration ] coverage of the 95% intervals over " << seeds
            << " noise seeds (sigma 2% of each amplitude):";
  for (std::size_t j = 0; j < kFitted.size(); ++j) {
    int count = 0;
    for (int seed = 0; seed < seeds; ++seed) count += inside[seed][j];
    const double coverage = 100.0 * count / seeds;
    std::cout << " " << kFitted[j] << " " << coverage << "%";
    EXPECT_GE(coverage, 92.0) << kFitted[j];
    EXPECT_LE(coverage, 98.0) << kFitted[j];
  }
  std::cout << "\n";
  EXPECT_EQ(std::count(converged.begin(), converged.end(), 1), seeds);
}

TEST(Calibration, TheHuberLossKeepsGrossOutliersFromBiasingTheEstimates) {
  const auto model = ThreeOrderTmf();
  const std::vector<OrderPoint> points =
      Noisy(Synthetic(*model, kFitted, kTruth, "g.torque", false), 7, 0.05);
  double worst[2] = {0, 0};
  for (int robust : {0, 1}) {
    FitOptions options;
    options.threads = 2;
    if (robust) options.loss = FitOptions::Loss::kHuber, options.loss_scale = 2.0;
    const FitResult r = FitOrderResponses(*model, model->NominalParameters(),
                                          Indices(*model, kFitted), points, options);
    ASSERT_EQ(r.unidentified, "");
    std::cout << "[ calibration ] 5% outliers at +50%, " << (robust ? "Huber (2 sigma)" : "plain")
              << ": (estimate - truth) / standard error:";
    for (std::size_t j = 0; j < kFitted.size(); ++j) {
      const double z = (r.estimates[j] - kTruth[j]) / r.standard_errors[j];
      worst[robust] = std::max(worst[robust], std::abs(z));
      std::cout << " " << kFitted[j] << " " << z;
    }
    std::cout << "\n";
  }
  EXPECT_LT(worst[1], 3.0);
  EXPECT_GT(worst[0], 3.0);  // plain least squares is pulled off by the outliers
}

TEST(Calibration, APairTheDataSeeOnlyAsASumIsReportedWithItsDirection) {
  // Two springs side by side from p to the shaft: every response sees k_a + k_b only.
  const auto model = testing::ModelFromText(
      "format: 1\nname: pair\nnodes: {p: {inertia: 0.5}, v: {shaft: engine}}\n"
      "couplings: {a: {between: [p, v], stiffness: k_a, damping: 5},"
      " b: {between: [p, v], stiffness: k_b}}\n"
      "torques: {e: {on: p, mean: 100, harmonics: [{order: 3, amplitude: 200}]}}\n"
      "design: {k_a: {nominal: 4000, bounds: [1000, 20000]},"
      " k_b: {nominal: 4000, bounds: [1000, 20000]}}\n"
      "speeds: {from: 600, to: 3000, points: 25}\n");
  const std::vector<std::string> names = {"k_a", "k_b"};
  const std::vector<OrderPoint> points = Synthetic(*model, names, {3000, 7000}, "p.angle", false);
  FitOptions options;
  options.starts = 2;
  const FitResult r = FitOrderResponses(*model, model->NominalParameters(), Indices(*model, names),
                                        points, options);
  std::cout << "[ calibration ] k_a + k_b: " << r.unidentified << "\n";
  ASSERT_NE(r.unidentified, "");
  EXPECT_TRUE(r.standard_errors.empty());
  EXPECT_NEAR(r.estimates[0] + r.estimates[1], 10000, 1e-6);
  // The direction, as absolute changes, is along k_a - k_b: the sum stays.
  const double da = r.direction[0] * r.estimates[0], db = r.direction[1] * r.estimates[1];
  EXPECT_LT(std::abs(da + db), 1e-6 * std::abs(da));
}

// DMF_arc under the high scenario's 3000 N·m (the mean twist past the break x_1, the friction
// sticking and slipping): its order-3 responses are the Fourier coefficients of its periodic
// orbits, the Jacobian central differences of them.
TEST(Calibration, NoiseFreeOrderDataOfCouplingLawsGiveTheTrueValuesBack) {
  const auto model = testing::ShippedModel("DMF_arc");
  const std::vector<std::string> names = {"x_1", "T_f", "c_ps"};
  const std::vector<double> truth = {0.10, 45.0, 40.0};
  std::vector<double> speeds;
  for (double rpm = 600; rpm <= 2000; rpm += 50) speeds.push_back(rpm);
  const std::vector<double> base = model->ScenarioParameters("high");
  std::vector<OrderPoint> points =
      Synthetic(*model, names, truth, "ps.torque", false, base, speeds);
  const std::vector<OrderPoint> g =
      Synthetic(*model, names, truth, "g.torque", false, base, speeds);
  points.insert(points.end(), g.begin(), g.end());
  FitOptions options;
  options.starts = 1;
  const FitResult r = FitOrderResponses(*model, base, Indices(*model, names), points, options);
  const FitStart& first = r.starts[0];
  std::cout << "[ calibration ] DMF_arc (high), x_1, T_f, c_ps from " << points.size()
            << " order-3 amplitudes of its orbits, central differences: from the model's values "
            << first.iterations << " iterations, worst relative error "
            << WorstRelative(r.estimates, truth) << ", cost " << r.cost << "\n";
  EXPECT_TRUE(first.converged);
  EXPECT_LT(WorstRelative(r.estimates, truth), 1e-6);
  EXPECT_EQ(r.unidentified, "");
}

TEST(Calibration, ANoisyTimeHistoryGivesTheArcSpringsBreakAndTheFrictionTorque) {
  // DMF_arc under the high scenario's 3000 N·m: from rest, the twist passes the break x_1 and the
  // friction T_f holds and slips; ps.torque sampled every 1 ms for 0.4 s at 1000 rpm.
  const auto model = testing::ShippedModel("DMF_arc");
  const std::vector<std::string> names = {"x_1", "T_f"};
  const std::vector<double> truth = {0.10, 45.0};
  std::vector<double> base = model->ScenarioParameters("high"), true_params = base;
  for (std::size_t j = 0; j < names.size(); ++j)
    true_params[model->FindParameter(names[j])] = truth[j];
  TimeData data;
  data.signals = {model->FindSignal("ps.torque")};
  data.step_s = 1e-3;
  for (int i = 0; i <= 400; ++i) data.time_s.push_back(i * data.step_s);
  data.values = TimeHistoryAt(*model, true_params, data, 1000.0);
  double mean = 0, square = 0;
  for (double v : data.values[0]) mean += v, square += v * v;
  mean /= data.values[0].size();
  const double sigma = 0.01 * std::sqrt(square / data.values[0].size() - mean * mean);
  std::mt19937_64 random(11);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double& v : data.values[0]) v += noise(random);
  FitOptions options;
  options.starts = 2;
  options.threads = 2;
  const FitResult r = FitTimeHistory(*model, base, Indices(*model, names), data, 1000.0, options);
  std::cout << "[ calibration ] DMF_arc time history, 401 samples, noise sigma " << sigma
            << " N·m (1% of the signal's std): ";
  for (std::size_t j = 0; j < names.size(); ++j)
    std::cout << names[j] << " " << r.estimates[j] << " ± " << r.standard_errors[j] << " (true "
              << truth[j] << ", 95% [" << r.intervals[j][0] << ", " << r.intervals[j][1] << "]) ";
  std::cout << "residual scale " << r.residual_scale << ", " << r.starts[r.best_start].iterations
            << " iterations (" << r.starts[r.best_start].termination << ")\n";
  ASSERT_EQ(r.unidentified, "");
  for (std::size_t j = 0; j < names.size(); ++j) {
    EXPECT_LE(r.intervals[j][0], truth[j]) << names[j];
    EXPECT_GE(r.intervals[j][1], truth[j]) << names[j];
  }
  EXPECT_NEAR(r.residual_scale, sigma, 0.15 * sigma);  // the noise's size, estimated
}

}  // namespace
}  // namespace torsion
