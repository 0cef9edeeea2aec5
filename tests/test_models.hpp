// Small models built in code for the solver tests, and access to the shipped models.
#pragma once

#include <string>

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

// The published optima of the paper's Tables 1–2.
struct PublishedDesign {
  const char* model;
  const char* scenario;
  std::vector<double> design;  // in the model's design order
  double f1;                   // published F̃1
};

inline const std::vector<PublishedDesign>& PublishedDesigns() {
  static const std::vector<PublishedDesign> designs = {
      {"psptsTMF", "low", {1.48, 0.11, 0.34, 2683, 18, 6216, 12, 2764, 12}, 110},
      {"psptTMF", "low", {1.67, 0.10, 0.08, 3132, 21, 7399, 74}, 117},
      {"pstsTMF", "low", {1.98, 0.10, 0.35, 3165, 27, 7502, 29}, 114},
      {"ptsTMF", "low", {1.50, 0.11, 0.14, 3033, 91, 4995, 9}, 95},
      {"DMF", "low", {2.34, 0.10, 3938, 30}, 118},
      {"psptsTMF", "high", {1.44, 0.11, 0.40, 2843, 25, 6332, 17, 3786, 18}, 94},
      {"psptTMF", "high", {1.43, 0.11, 0.07, 3201, 25, 7190, 71}, 98},
      {"pstsTMF", "high", {1.98, 0.10, 0.35, 3334, 37, 7349, 29}, 96},
      {"ptsTMF", "high", {1.30, 0.11, 0.08, 4309, 124, 5142, 14}, 86},
      {"DMF", "high", {1.88, 0.11, 3069, 33}, 99},
  };
  return designs;
}

}  // namespace torsion::testing
