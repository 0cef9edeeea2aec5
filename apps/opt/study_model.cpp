#include "study_model.hpp"

#include <algorithm>

#include "app_support.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/model_io.hpp"

namespace torsion::opt {

nlohmann::ordered_json ModelOverrides::ToJson() const {
  if (empty()) return nullptr;
  nlohmann::ordered_json json;
  if (!protocol.empty()) json["protocol"] = protocol;
  if (!sets.empty()) json["set"] = sets;
  if (!speeds.empty()) json["speeds"] = speeds;
  return json;
}

std::shared_ptr<const Model> LoadStudyModel(const std::string& path,
                                            const ModelOverrides& overrides) {
  if (overrides.empty()) return LoadModel(path);
  ModelSpec spec = LoadModelSpec(path);
  const auto original = Model::Compile(spec);  // the parameters' names and domains
  if (!overrides.protocol.empty()) {
    const Protocol::Kind kind = *Parse<Protocol::Kind>(overrides.protocol);
    // A steady model's protocol has no window; asked for a transient, it starts at 0.
    if (kind == Protocol::Kind::kTransient && spec.protocol.kind == Protocol::Kind::kSteady)
      spec.protocol.start_s = 0;
    spec.protocol.kind = kind;
    spec.protocol_given = true;
  }
  if (!overrides.speeds.empty()) {
    spec.speeds = app::ParseSpeeds(overrides.speeds);
    app::FailIf(spec.speeds.Check(),
                {{"from", "--speeds"}, {"to", "--speeds"}, {"points", "--speeds"}});
    spec.speeds_given = true;
  }
  std::vector<double> checked = original->NominalParameters();
  for (const auto& [name, value] : app::ParseSets(overrides.sets)) {
    original->Override(checked, name, value);  // an unknown name, a value out of its domain
    const auto& design = original->design_space().names;
    if (std::find(design.begin(), design.end(), name) != design.end())
      throw UsageError("--set " + name,
                       "is a design parameter: the study varies it within its bounds");
    for (auto& p : spec.parameters)
      if (p.name == name) p.value = value;
    for (auto& scenario : spec.scenarios)
      for (auto& p : scenario.values)
        if (p.name == name) p.value = value;
  }
  return Model::Compile(spec);
}

}  // namespace torsion::opt
