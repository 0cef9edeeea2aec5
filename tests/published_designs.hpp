// The published optima of the paper's Tables 1–2, read from models/published/designs.yaml (the
// one place they are typed), each design ordered as its model's design space.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "torsion/model_io.hpp"

namespace torsion::testing {

struct PublishedDesign {
  std::string model;
  std::string scenario;
  std::vector<double> design;  // in the model's design order
  double f1;                   // published F̃1
};

// `models_dir`/published/designs.yaml; throws std::runtime_error if a design does not give
// exactly its model's design parameters.
inline std::vector<PublishedDesign> ReadPublishedDesigns(const std::string& models_dir) {
  const YAML::Node list = YAML::LoadFile(models_dir + "/published/designs.yaml");
  std::vector<PublishedDesign> designs;
  for (const auto& entry : list) {
    PublishedDesign d{entry["model"].as<std::string>(),
                      entry["scenario"].as<std::string>(),
                      {},
                      entry["f1"].as<double>()};
    const auto model = LoadModel(models_dir + "/" + d.model + ".yaml");
    const YAML::Node values = entry["design"];
    for (const auto& name : model->design_space().names) {
      if (!values[name]) throw std::runtime_error(d.model + ": no value for " + name);
      d.design.push_back(values[name].as<double>());
    }
    if (values.size() != d.design.size())
      throw std::runtime_error(d.model + ": a value for a parameter that is not in the design");
    designs.push_back(d);
  }
  return designs;
}

// The entry of `model` in `scenario`, or nullptr.
inline const PublishedDesign* FindPublished(const std::vector<PublishedDesign>& designs,
                                            const std::string& model, const std::string& scenario) {
  for (const auto& d : designs)
    if (d.model == model && d.scenario == scenario) return &d;
  return nullptr;
}

}  // namespace torsion::testing
