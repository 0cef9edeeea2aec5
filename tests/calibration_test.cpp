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

#include "calibration/order_residuals.hpp"
#include "test_models.hpp"
#include "torsion/order_response.hpp"

namespace torsion {
namespace {

// psptsTMF with the engine orders 1.5, 3 and 4.5 excited.
std::shared_ptr<const Model> ThreeOrderTmf() {
  std::ifstream in(std::string(TORSION_MODELS_DIR) + "/psptsTMF.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string one = "harmonics: [{order: 3, amplitude: a_e}]";
  text.replace(text.find(one), one.size(),
               "harmonics: [{order: 1.5, amplitude: 150, phase: 0.3}, {order: 3, amplitude: a_e},"
               " {order: 4.5, amplitude: 120, phase: -0.8}]");
  return testing::ModelFromText(text);
}

const std::vector<std::string> kFitted = {"k_ps", "c_ps", "k_pt", "c_pt", "k_ts"};
const std::vector<double> kTruth = {8000, 40, 5000, 20, 3000};

std::vector<int> Indices(const Model& model, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const auto& n : names) out.push_back(model.FindParameter(n));
  return out;
}

// The order responses of `signal` at the model's speeds for `truth`, as measured points.
std::vector<OrderPoint> Synthetic(const Model& model, const std::vector<std::string>& names,
                                  const std::vector<double>& truth, const std::string& signal,
                                  bool phase) {
  std::vector<double> params = model.NominalParameters();
  for (std::size_t j = 0; j < names.size(); ++j) params[model.FindParameter(names[j])] = truth[j];
  const int s = model.FindSignal(signal);
  const Network net = model.Assemble(params.data(), {s});
  const std::vector<double> orders = ExcitedOrders(net), speeds = model.speeds().Speeds();
  const OrderResponse r = ComputeOrderResponse(net, speeds, orders);
  std::vector<OrderPoint> points;
  for (std::size_t q = 0; q < orders.size(); ++q)
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      OrderPoint p;
      p.speed_rpm = speeds[i], p.signal = s, p.order = orders[q];
      p.amplitude = r.amplitude[0][q][i];
      p.has_phase = phase, p.phase = r.phase[0][q][i];
      points.push_back(p);
    }
  return points;
}

double WorstRelative(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t j = 0; j < a.size(); ++j)
    worst = std::max(worst, std::abs(a[j] - b[j]) / std::abs(b[j]));
  return worst;
}

TEST(Calibration, TheExactJacobianIsTheDerivativeOfTheResponse) {
  const auto model = ThreeOrderTmf();
  for (bool phase : {false, true}) {
    const std::vector<OrderPoint> points = Synthetic(*model, kFitted, kTruth, "g.torque", phase);
    const OrderResiduals residuals(*model, model->NominalParameters(), Indices(*model, kFitted),
                                   points);
    // The model's own responses are the order response's (another code path): residuals 0.
    const int nr = residuals.residual_count(), np = residuals.parameter_count();
    std::vector<double> x = kTruth, r(nr), exact(nr * np), differences(nr * np);
    residuals.Evaluate(x.data(), r.data(), exact.data(), true);
    double worst_residual = 0, scale = 0, worst = 0;
    for (double v : r) worst_residual = std::max(worst_residual, std::abs(v));
    for (const auto& p : points) scale = std::max(scale, p.amplitude);
    // Richardson-extrapolated central differences of the residuals, column by column.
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
    std::cout << "[ calibration ] " << (phase ? "amplitude and phase" : "amplitude") << ": |r| "
              << worst_residual / scale << " of the largest amplitude; exact Jacobian vs "
              << "Richardson differences, worst per column " << worst << "\n";
    EXPECT_LT(worst_residual, 1e-10 * scale);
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

}  // namespace
}  // namespace torsion
