// Speed of one evaluation (F1..F5 at 141 speeds, the shipped transient protocol) by each
// method, and batch throughput over threads. Read with
//   torsion_bench --benchmark_filter=psptsTMF --benchmark_format=json
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <random>
#include <sstream>
#include <string>

#include "published_designs.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/model_io.hpp"
#include "torsion/modes.hpp"
#include "torsion/problem.hpp"
#include "torsion/transient.hpp"

namespace {

using namespace torsion;

Evaluator MakeEvaluator(const std::string& model_name, TransientMethod method,
                        double tolerance = 1e-8, bool steady = false) {
  const auto model = LoadModel(std::string(TORSION_MODELS_DIR) + "/" + model_name + ".yaml");
  SolverOptions options;
  options.method = method;
  options.integrator_tolerance = tolerance;
  Protocol protocol = model->protocol();
  if (steady) protocol.kind = Protocol::Kind::kSteady;
  return Evaluator(model, model->ScenarioParameters("low"), protocol, model->speeds(), options);
}

// The published optimum of Table 1 for psptsTMF (a realistic, lightly damped design).
const std::vector<double>& PsptsDesign() {
  static const std::vector<double> design =
      testing::FindPublished(testing::ReadPublishedDesigns(TORSION_MODELS_DIR), "psptsTMF", "low")
          ->design;
  return design;
}

void Evaluate(benchmark::State& state, const std::string& model_name, TransientMethod method,
              double tolerance, bool steady = false) {
  const Evaluator evaluator = MakeEvaluator(model_name, method, tolerance, steady);
  std::vector<double> design = evaluator.design_space().nominal;
  if (model_name == "psptsTMF") design = PsptsDesign();
  std::vector<double> objectives(evaluator.objective_count());
  auto workspace = evaluator.MakeWorkspace();
  for (auto _ : state) {
    evaluator.Evaluate(design.data(), objectives.data(), *workspace);
    benchmark::DoNotOptimize(objectives.data());
  }
  state.counters["F1"] = objectives[0];
}

void BM_Exact_psptsTMF(benchmark::State& state) {
  Evaluate(state, "psptsTMF", TransientMethod::kExact, 1e-8);
}
void BM_Exact_DMF(benchmark::State& state) {
  Evaluate(state, "DMF", TransientMethod::kExact, 1e-8);
}
// The periodic steady state (protocol {kind: steady}) of the same designs.
void BM_Steady_psptsTMF(benchmark::State& state) {
  Evaluate(state, "psptsTMF", TransientMethod::kAuto, 1e-8, /*steady=*/true);
}
void BM_Steady_DMF(benchmark::State& state) {
  Evaluate(state, "DMF", TransientMethod::kAuto, 1e-8, /*steady=*/true);
}
// A centrifugal pendulum makes K depend on the speed: one decomposition per speed (141).
void BM_Exact_DMF_CPVA(benchmark::State& state) {
  Evaluate(state, "DMF_CPVA", TransientMethod::kExact, 1e-8);
}
void BM_Steady_DMF_CPVA(benchmark::State& state) {
  Evaluate(state, "DMF_CPVA", TransientMethod::kAuto, 1e-8, /*steady=*/true);
}
void BM_VanLoan_psptsTMF(benchmark::State& state) {
  Evaluate(state, "psptsTMF", TransientMethod::kVanLoan, 1e-8);
}
void BM_Integrator1e8_psptsTMF(benchmark::State& state) {
  Evaluate(state, "psptsTMF", TransientMethod::kIntegrator, 1e-8);
}

// The parts of one exact evaluation of the published psptsTMF design (BM_Exact_psptsTMF is
// their sum plus the objectives): assembling the network, the eigen step alone, Prepare()
// (the eigen step, the left eigenvectors and the modal products) and the speed loop.
struct PsptsParts {
  std::shared_ptr<const Model> model =
      LoadModel(std::string(TORSION_MODELS_DIR) + "/psptsTMF.yaml");
  std::vector<double> params = model->ScenarioParameters("low");
  std::vector<int> signals;
  std::vector<double> speeds = model->speeds().Speeds();
  PsptsParts() {
    std::copy(PsptsDesign().begin(), PsptsDesign().end(), params.begin());
    for (const auto& objective : model->objectives())
      if (objective.signal >= 0) signals.push_back(objective.signal);
  }
  Network Assemble() const { return model->Assemble(params.data(), signals); }
};

void BM_Part_Assemble_psptsTMF(benchmark::State& state) {
  const PsptsParts parts;
  for (auto _ : state) benchmark::DoNotOptimize(parts.Assemble());
}
void BM_Part_EigenStep_psptsTMF(benchmark::State& state) {
  const Network net = PsptsParts().Assemble();
  for (auto _ : state) {
    Eigen::EigenSolver<Eigen::MatrixXd> solver(net.StateMatrix());
    benchmark::DoNotOptimize(solver.eigenvectors());
  }
}
// The floor of a specialised eigen step: eigenvalues only, fixed size.
void BM_Part_EigenvaluesOnly_psptsTMF(benchmark::State& state) {
  const Eigen::Matrix<double, 6, 6> a = PsptsParts().Assemble().StateMatrix();
  for (auto _ : state) {
    Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> solver(a, /*computeEigenvectors=*/false);
    benchmark::DoNotOptimize(solver.eigenvalues());
  }
}
void BM_Part_Prepare_psptsTMF(benchmark::State& state) {
  const Network net = PsptsParts().Assemble();
  ExactTransientSolver solver(0.0, 9.3);
  for (auto _ : state) benchmark::DoNotOptimize(solver.Prepare(net));
}
void BM_Part_SpeedLoop_psptsTMF(benchmark::State& state) {
  const PsptsParts parts;
  const Network net = parts.Assemble();
  ExactTransientSolver solver(0.0, 9.3);
  solver.Prepare(net);
  std::vector<SignalStats> stats(parts.speeds.size() * parts.signals.size());
  for (auto _ : state) {
    solver.ComputeGrid(parts.speeds, stats.data());
    benchmark::DoNotOptimize(stats.data());
  }
}

// The Jacobian of F1's 141 terms in the 9 design parameters (what each refinement step needs):
// exact (Evaluator::EvaluateTermsJacobian), and central differences of the terms for comparison.
void Jacobian(benchmark::State& state, bool exact) {
  const Evaluator evaluator = MakeEvaluator("psptsTMF", TransientMethod::kExact);
  const int terms = evaluator.TermCount(0), d = evaluator.dimension();
  std::vector<double> t(terms), jacobian(static_cast<std::size_t>(terms) * d);
  auto workspace = evaluator.MakeWorkspace();
  for (auto _ : state) {
    if (exact) {
      evaluator.EvaluateTermsJacobian(PsptsDesign().data(), 0, t.data(), jacobian.data(),
                                      *workspace);
    } else {
      CentralDifferenceJacobian(
          d, terms, PsptsDesign().data(),
          [&](const double* x, double* f) {
            return evaluator.EvaluateTerms(x, 0, f, *workspace) == EvalStatus::kOk;
          },
          jacobian.data());
    }
    benchmark::DoNotOptimize(jacobian.data());
  }
}
void BM_Jacobian_Exact_psptsTMF(benchmark::State& state) { Jacobian(state, true); }
void BM_Jacobian_CentralDifferences_psptsTMF(benchmark::State& state) { Jacobian(state, false); }

// Random designs within the bounds, evaluated as one batch over state.range(0) threads.
void BM_Batch_psptsTMF(benchmark::State& state) {
  const Evaluator evaluator = MakeEvaluator("psptsTMF", TransientMethod::kExact);
  const int count = 1000, d = evaluator.dimension();
  std::mt19937_64 rng(1);
  std::vector<double> designs(count * d);
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < d; ++j)
      designs[i * d + j] = std::uniform_real_distribution<double>(
          evaluator.design_space().lower[j], evaluator.design_space().upper[j])(rng);
  std::vector<double> objectives;
  for (auto _ : state) {
    evaluator.EvaluateBatch(designs, objectives, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(objectives.data());
  }
  state.SetItemsProcessed(state.iterations() * count);
}

// A chain of n equal inertias, lightly damped, the last held to the shaft.
Network Chain(int n) {
  Network net;
  net.M = 0.05 * Eigen::MatrixXd::Identity(n, n);
  net.K = Eigen::MatrixXd::Zero(n, n);
  const double k = 1.2e6;  // N·m/rad
  for (int i = 0; i + 1 < n; ++i) {
    net.K(i, i) += k, net.K(i + 1, i + 1) += k;
    net.K(i, i + 1) = net.K(i + 1, i) = -k;
  }
  net.K(n - 1, n - 1) += k;
  net.C = 1e-5 * net.K;
  net.mean_torque = Eigen::VectorXd::Zero(n);
  return net;
}

// --modes on a chain of state.range(0) inertias, against the state-space eigen-decomposition it
// starts from: the pairing of damped eigenvalues with modes must cost less than that.
void BM_Modes_Chain(benchmark::State& state) {
  const Network net = Chain(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ComputeModes(net));
}
void BM_StateEigen_Chain(benchmark::State& state) {
  const Network net = Chain(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Eigen::EigenSolver<Eigen::MatrixXd> solver(net.StateMatrix());
    benchmark::DoNotOptimize(solver.eigenvectors());
  }
}

// A model file of a chain of n inertias (engine torque on the first, the last held to the
// shaft), to see how one evaluation grows with the model (the O(n³) eigen step).
std::string ChainYaml(int n) {
  std::ostringstream yaml;
  yaml << "format: 1\nname: chain\nnodes:\n";
  for (int i = 0; i < n; ++i) yaml << "  n" << i << ": {inertia: 0.05}\n";
  yaml << "  v: {shaft: engine}\ncouplings:\n";
  for (int i = 0; i + 1 < n; ++i)
    yaml << "  c" << i << ": {between: [n" << i << ", n" << i + 1
         << "], stiffness: 1.2e6, damping: 12}\n";
  yaml << "  g: {between: [n" << n - 1 << ", v], stiffness: 1.2e6, damping: 12}\n"
       << "torques: {e: {on: n0, mean: 300, harmonics: [{order: 3, amplitude: 500}]}}\n"
       << "speeds: {from: 600, to: 2000, points: 141}\nprotocol: {kind: transient, duration: 9.3}\n"
       << "objectives: {F: {std_of: g.torque, over: speeds}}\n";
  return yaml.str();
}

// One evaluation (std of the ground torque at 141 speeds, exact) of a chain of range(0) inertias.
void BM_Exact_Chain(benchmark::State& state) {
  const auto model =
      Model::Compile(ParseModelSpec(ChainYaml(static_cast<int>(state.range(0))), "chain"));
  const Evaluator evaluator(model, model->NominalParameters(), model->protocol(), model->speeds());
  const std::vector<double> design;  // no design parameters
  std::vector<double> objectives(1);
  auto workspace = evaluator.MakeWorkspace();
  for (auto _ : state) {
    evaluator.Evaluate(design.data(), objectives.data(), *workspace);
    benchmark::DoNotOptimize(objectives.data());
  }
}

}  // namespace

BENCHMARK(BM_Exact_Chain)
    ->Arg(3)
    ->Arg(10)
    ->Arg(30)
    ->Arg(100)
    ->Arg(300)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Exact_Chain)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Modes_Chain)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StateEigen_Chain)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Exact_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Exact_DMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Steady_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Steady_DMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Exact_DMF_CPVA)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Steady_DMF_CPVA)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Part_Assemble_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Part_EigenStep_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Part_EigenvaluesOnly_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Part_Prepare_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Part_SpeedLoop_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Jacobian_Exact_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Jacobian_CentralDifferences_psptsTMF)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VanLoan_psptsTMF)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Integrator1e8_psptsTMF)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Batch_psptsTMF)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
