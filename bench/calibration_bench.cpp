// The calibration of psptsTMF (5 coupling parameters from the g.torque amplitudes of orders
// 1.5, 3 and 4.5 at 141 speeds: 423 residuals, noise-free, from the nominal design), with the
// exact Jacobian and with central differences of the residuals:
//   build/bench/calibration_bench
// BM_Jacobian is what one Levenberg–Marquardt iteration costs above Ceres' own work (the
// residuals and their Jacobian); BM_Fit one whole fit from one start, with its iterations.
#include <benchmark/benchmark.h>

#include "calibration/order_residuals.hpp"
#include "calibration_cases.hpp"
#include "torsion/calibration.hpp"

namespace {

using namespace torsion;

struct Case {
  std::shared_ptr<const Model> model = testing::ThreeOrderTmf();
  std::vector<OrderPoint> points =
      testing::Synthetic(*model, testing::kFitted, testing::kTruth, "g.torque", false);
  std::vector<int> fitted = testing::Indices(*model, testing::kFitted);
};

const Case& TheCase() {
  static const Case c;
  return c;
}

void BM_Jacobian(benchmark::State& state) {
  const Case& c = TheCase();
  const OrderResiduals residuals(*c.model, c.model->NominalParameters(), c.fitted, c.points);
  std::vector<double> x = {10000, 30, 4000, 30, 4000};
  std::vector<double> r(residuals.residual_count()), j(r.size() * x.size());
  for (auto _ : state) {
    residuals.Evaluate(x.data(), r.data(), j.data(), state.range(0) == 1);
    benchmark::DoNotOptimize(j.data());
  }
  state.SetLabel(state.range(0) == 1 ? "exact" : "central differences");
}
BENCHMARK(BM_Jacobian)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_Fit(benchmark::State& state) {
  const Case& c = TheCase();
  FitOptions options;
  options.starts = 1;
  options.exact_jacobian = state.range(0) == 1;
  int iterations = 0;
  for (auto _ : state) {
    const FitResult r =
        FitOrderResponses(*c.model, c.model->NominalParameters(), c.fitted, c.points, options);
    iterations = r.starts[0].iterations;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["ceres_iterations"] = iterations;
  state.SetLabel(state.range(0) == 1 ? "exact" : "central differences");
}
BENCHMARK(BM_Fit)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
