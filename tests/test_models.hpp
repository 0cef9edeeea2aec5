// Small models built in code for the solver tests, and access to the shipped models.
#pragma once

#include <string>

#include "published_designs.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/model.hpp"
#include "torsion/model_io.hpp"

namespace torsion::testing {

inline std::shared_ptr<const Model> ShippedModel(const std::string& name) {
  return LoadModel(std::string(TORSION_MODELS_DIR) + "/" + name + ".yaml");
}

inline std::shared_ptr<const Model> ModelFromText(const std::string& yaml) {
  return Model::Compile(ParseModelSpec(yaml, "test.yaml"));
}

// The ModelError a model text raises ("test.yaml:line:col: key: …"), "" if it loads.
inline std::string ModelErrorOf(const std::string& yaml) {
  try {
    ModelFromText(yaml);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

// One inertia J on a spring–damper (k, c) to the shaft, driven by T_m + a·sin(3ωt).
inline std::string OneDofYaml(double j, double k, double c, double mean, double amplitude) {
  return "format: 1\nname: one\nparameters: {J: " + std::to_string(j) +
         ", k: " + std::to_string(k) + ", c: " + std::to_string(c) +
         ", T: " + std::to_string(mean) + ", a: " + std::to_string(amplitude) +
         "}\n"
         "nodes: {p: {inertia: J}, v: {shaft: engine}}\n"
         "couplings: {g: {between: [p, v], stiffness: k, damping: c}}\n"
         "torques: {e: {on: p, mean: T, harmonics: [{order: 3, amplitude: a}]}}\n"
         "speeds: {from: 600, to: 2000, points: 8}\n"
         "protocol: {kind: transient, duration: 2.0}\n"
         "objectives: {F: {std_of: g.torque, over: speeds}}\n";
}

// A hardening two-stage spring between a primary and a secondary wheel, a stiff transmission to
// the engine shaft, 940–1020 rpm: its resonance bends over, folds at 995.44 and 980.59 rpm.
inline const char* const kHardeningTwoStageYaml = R"(format: 1
name: hardening
nodes: {p: {inertia: 0.2}, s: {inertia: 0.1}, v: {shaft: engine}}
couplings:
  ps: {between: [p, s], damping: 2, spring: {breaks: [0.05], stiffness: [12732, 25464]}}
  g: {between: [s, v], stiffness: 1e5, damping: 0.1}
torques: {e: {on: p, mean: 300, harmonics: [{order: 3, amplitude: 500}]}}
speeds: {from: 940, to: 1020, points: 21}
protocol: {kind: steady}
objectives: {F1: {std_of: g.torque, over: speeds}}
)";

// DMF_arc under the steady protocol with its mean torque at 10 N·m in every scenario: the
// transmission's gap rattles (subharmonic and chaotic speeds).
inline std::shared_ptr<const Model> RattlingDmfArc() {
  ModelSpec spec = ShippedModel("DMF_arc")->spec();
  spec.protocol.kind = Protocol::Kind::kSteady;
  for (auto& scenario : spec.scenarios)
    for (auto& p : scenario.values)
      if (p.name == "T_m") p.value = 10;
  return Model::Compile(spec);
}

// The paper's DMF with a law on each coupling (`ps`, `g`: their keys beside `between` and
// `damping`), under T_m = `mean` and a 3rd order of 500 N·m, at 29 speeds 600–2000 rpm.
inline std::string DmfWithLawsYaml(const std::string& ps, const std::string& g, double mean,
                                   double ground_damping, const std::string& protocol) {
  return "format: 1\nname: dmf\n"
         "nodes: {p: {inertia: 1.8}, s: {inertia: 0.9}, v: {shaft: engine}}\n"
         "couplings:\n  ps: {between: [p, s], damping: 30, " +
         ps + "}\n  g: {between: [s, v], damping: " + std::to_string(ground_damping) + ", " + g +
         "}\n"
         "torques: {e: {on: p, mean: " +
         std::to_string(mean) +
         ", harmonics: [{order: 3, amplitude: 500}]}}\n"
         "speeds: {from: 600, to: 2000, points: 29}\n"
         "protocol: " +
         protocol +
         "\n"
         "objectives: {F1: {std_of: g.torque, over: speeds}}\n";
}

// The published optima of the paper's Tables 1–2 (models/published/designs.yaml).
inline const std::vector<PublishedDesign>& PublishedDesigns() {
  static const std::vector<PublishedDesign> designs = ReadPublishedDesigns(TORSION_MODELS_DIR);
  return designs;
}

}  // namespace torsion::testing
