// The nonlinear couplings' solvers, one run, ratios: the event-driven exact solver against the
// event-locating integrator at a tolerance where the integrator agrees with it to ~1e-9
// (1e-10), on a two-stage DMF and a DMF with a rattling backlash (15 speeds, the 9.3 s
// window); the closed-form finish against walking to the window's end; the two-stage DMF and
// models/DMF_arc.yaml per evaluation at 141 speeds, and DMF_arc and psptsTMF_arc under the
// steady protocol (the periodic orbit) against their transients; a LuGre DMF by the integrator,
// as a transient and as periodic orbits. Read with
//   nonlinear_bench --benchmark_filter=TwoStage
#include <benchmark/benchmark.h>

#include <string>

#include "torsion/evaluator.hpp"
#include "torsion/event_driven.hpp"
#include "torsion/model_io.hpp"

namespace {

using namespace torsion;

// The paper's DMF with a law on each coupling; `points` speeds from 600 to 2000 rpm.
std::string Dmf(const std::string& ps, const std::string& g, double mean, int points) {
  return "format: 1\nname: dmf\n"
         "nodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, v: {shaft: engine}}\n"
         "couplings:\n  ps: {between: [p, s], damping: 30, " +
         ps +
         "}\n"
         "  g: {between: [s, v], damping: 0.1, " +
         g +
         "}\n"
         "torques: {e: {on: p, mean: " +
         std::to_string(mean) +
         ", harmonics: [{order: 3, amplitude: 500}]}}\n"
         "speeds: {from: 600, to: 2000, points: " +
         std::to_string(points) +
         "}\n"
         "protocol: {kind: transient, duration: 9.3}\n"
         "objectives: {F1: {std_of: g.torque, over: speeds}, F3: {std_of: ps.torque, over: "
         "speeds}}\n";
}
const std::string kTwoStage = "spring: {breaks: [0.02], stiffness: [12732, 40000]}";
const std::string kLuGre =
    "stiffness: 12732, friction: {law: lugre, sigma0: 1e5, sigma1: 300, sigma2: 0.4, "
    "coulomb: 20, static: 30, stribeck_speed: 0.1}";

// `steady`: the periodic orbit at every speed instead of the model's transient protocol.
void Evaluate(benchmark::State& state, const std::shared_ptr<const Model>& model,
              TransientMethod method, bool steady = false) {
  SolverOptions options;
  options.method = method;
  options.integrator_tolerance = 1e-10;
  Protocol protocol = model->protocol();
  if (steady) protocol.kind = Protocol::Kind::kSteady;
  const Evaluator evaluator(
      model,
      model->ScenarioParameters(model->ScenarioNames().empty() ? "" : model->ScenarioNames()[0]),
      protocol, model->speeds(), options);
  std::vector<double> objectives(evaluator.objective_count());
  const std::vector<double> design = evaluator.design_space().nominal;
  auto workspace = evaluator.MakeWorkspace();
  for (auto _ : state) {
    evaluator.Evaluate(design.data(), objectives.data(), *workspace);
    benchmark::DoNotOptimize(objectives.data());
  }
  state.counters["F1"] = objectives[0];
}

std::shared_ptr<const Model> FromText(const std::string& yaml) {
  return Model::Compile(ParseModelSpec(yaml, "bench.yaml"));
}

void BM_EventDriven_TwoStage15(benchmark::State& s) {
  Evaluate(s, FromText(Dmf(kTwoStage, "stiffness: 1e5", 300, 15)), TransientMethod::kExact);
}
void BM_Integrator_TwoStage15(benchmark::State& s) {
  Evaluate(s, FromText(Dmf(kTwoStage, "stiffness: 1e5", 300, 15)), TransientMethod::kIntegrator);
}
void BM_EventDriven_Backlash15(benchmark::State& s) {
  Evaluate(s, FromText(Dmf("stiffness: 12732", "stiffness: 1e5, backlash: 0.01", 100, 15)),
           TransientMethod::kExact);
}
void BM_Integrator_Backlash15(benchmark::State& s) {
  Evaluate(s, FromText(Dmf("stiffness: 12732", "stiffness: 1e5, backlash: 0.01", 100, 15)),
           TransientMethod::kIntegrator);
}
void BM_EventDriven_TwoStage141(benchmark::State& s) {
  Evaluate(s, FromText(Dmf(kTwoStage, "stiffness: 1e5", 300, 141)), TransientMethod::kExact);
}
void BM_EventDriven_DMFArc141(benchmark::State& s) {
  Evaluate(s, LoadModel(std::string(TORSION_MODELS_DIR) + "/DMF_arc.yaml"),
           TransientMethod::kExact);
}
// The same designs' periodic orbits (periodic_orbit.hpp) against their 9.3 s transients.
void BM_Steady_DMFArc141(benchmark::State& s) {
  Evaluate(s, LoadModel(std::string(TORSION_MODELS_DIR) + "/DMF_arc.yaml"), TransientMethod::kExact,
           true);
}
void BM_EventDriven_PsptsTmfArc141(benchmark::State& s) {
  Evaluate(s, LoadModel(std::string(TORSION_MODELS_DIR) + "/psptsTMF_arc.yaml"),
           TransientMethod::kExact);
}
void BM_Steady_PsptsTmfArc141(benchmark::State& s) {
  Evaluate(s, LoadModel(std::string(TORSION_MODELS_DIR) + "/psptsTMF_arc.yaml"),
           TransientMethod::kExact, true);
}
// The closed-form finish against walking every step to the window's end, on the solver itself
// (the backlash DMF, 15 speeds): what the finish saves once the rattling has settled.
void Backlash15Solver(benchmark::State& state, bool finish) {
  const auto model = FromText(Dmf("stiffness: 12732", "stiffness: 1e5, backlash: 0.01", 100, 15));
  const Network net =
      model->Assemble(model->NominalParameters().data(),
                      {model->FindSignal("g.torque"), model->FindSignal("ps.torque")});
  EventDrivenSolver solver(0.0, model->protocol().duration_s, finish);
  solver.Prepare(net);
  std::vector<SignalStats> stats(2 * 15);
  for (auto _ : state) {
    solver.ComputeGrid(model->speeds().Speeds(), stats.data());
    benchmark::DoNotOptimize(stats.data());
  }
}
void BM_EventDriven_Backlash15Finished(benchmark::State& s) { Backlash15Solver(s, true); }
void BM_EventDriven_Backlash15Walked(benchmark::State& s) { Backlash15Solver(s, false); }

void BM_Integrator_LuGre15(benchmark::State& s) {
  Evaluate(s, FromText(Dmf(kLuGre, "stiffness: 1e5", 300, 15)), TransientMethod::kIntegrator);
}
// Its periodic orbits, shot on the integrated period map (CVODES sensitivities), against it.
void BM_Steady_LuGre15(benchmark::State& s) {
  Evaluate(s, FromText(Dmf(kLuGre, "stiffness: 1e5", 300, 15)), TransientMethod::kIntegrator, true);
}

}  // namespace

BENCHMARK(BM_EventDriven_TwoStage15)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Integrator_TwoStage15)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_EventDriven_Backlash15)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Integrator_Backlash15)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_EventDriven_TwoStage141)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_EventDriven_DMFArc141)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Steady_DMFArc141)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EventDriven_PsptsTmfArc141)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Steady_PsptsTmfArc141)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EventDriven_Backlash15Finished)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EventDriven_Backlash15Walked)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Integrator_LuGre15)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Steady_LuGre15)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
