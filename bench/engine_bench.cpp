// The cost of the engine element on the six-cylinder crankshaft (models/crankshaft_6cyl.yaml):
//   build/bench/engine_bench
// BM_Assemble is the network of one design, the cylinders' gas and oscillating-mass harmonics
// included (two FFTs of the cycle); BM_Evaluate a whole steady-state evaluation over the
// model's 181 speeds. With the reciprocating mass set to 0 (_GasOnly) the network does not
// follow the speed and is prepared once per evaluation; with it, it is made at every speed
// (Network::AtSpeed, the ω² torque folded in) and the solver prepared there.
#include <benchmark/benchmark.h>

#include "torsion/evaluator.hpp"
#include "torsion/model_io.hpp"

namespace torsion {
namespace {

std::shared_ptr<const Model> Crankshaft(bool oscillating_masses) {
  ModelSpec spec = LoadModelSpec(std::string(TORSION_MODELS_DIR) + "/crankshaft_6cyl.yaml");
  if (!oscillating_masses) spec.engines[0].reciprocating_mass = ValueSpec::Number(0.0);
  return Model::Compile(spec);
}

void Assemble(benchmark::State& state, bool masses) {
  const auto model = Crankshaft(masses);
  const std::vector<double> params = model->NominalParameters();
  for (auto _ : state) benchmark::DoNotOptimize(model->Assemble(params.data(), {0}));
}

void Evaluate(benchmark::State& state, bool masses) {
  const auto model = Crankshaft(masses);
  const Evaluator evaluator(model, model->NominalParameters(), model->protocol(), model->speeds());
  const std::vector<int> signals = {model->FindSignal("s4.torque")};
  for (auto _ : state) benchmark::DoNotOptimize(evaluator.Sweep(nullptr, signals));
}

void BM_Assemble_GasOnly(benchmark::State& state) { Assemble(state, false); }
void BM_Assemble_WithMasses(benchmark::State& state) { Assemble(state, true); }
void BM_Evaluate_GasOnly(benchmark::State& state) { Evaluate(state, false); }
void BM_Evaluate_WithMasses(benchmark::State& state) { Evaluate(state, true); }

BENCHMARK(BM_Assemble_GasOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Assemble_WithMasses)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Evaluate_GasOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Evaluate_WithMasses)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace torsion

BENCHMARK_MAIN();
