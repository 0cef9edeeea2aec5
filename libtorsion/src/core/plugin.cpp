#include "torsion/plugin.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace torsion {
namespace {

template <typename Map>
auto Make(const Map& map, const std::string& kind, const std::string& name) {
  const auto it = map.find(name);
  if (it == map.end()) {
    std::string known;
    for (const auto& [key, value] : map) known += (known.empty() ? "" : ", ") + key;
    throw std::invalid_argument("unknown " + kind + " '" + name + "'; known: " + known);
  }
  return it->second();
}

template <typename Map>
std::vector<std::string> KeysOf(const Map& map) {
  std::vector<std::string> names;
  for (const auto& entry : map) names.push_back(entry.first);
  return names;
}

}  // namespace

std::string ParetoResult::BriefReport() const {
  std::ostringstream out;
  out << "front of " << front.size() << " points, " << evaluations << " evaluations ("
      << failed_evaluations << " failed), " << seconds << " s";
  if (!hypervolume.empty()) out << ", hypervolume " << hypervolume.back();
  return out.str();
}

std::string RefineResult::BriefReport() const {
  std::ostringstream out;
  out << improved << " points improved, " << added << " added, " << evaluations
      << " evaluations and " << jacobians << " Jacobians, " << seconds << " s";
  return out.str();
}

std::string SensitivityResult::BriefReport() const {
  std::ostringstream out;
  out << parameters.size() << " parameters, " << objectives.size() << " objectives, " << evaluations
      << " evaluations (" << failed_evaluations << " failed), " << seconds << " s";
  return out.str();
}

SensitivityResult SensitivityResult::Start(const Problem& problem, const std::vector<char>& ok) {
  SensitivityResult r;
  r.parameters = problem.variable_names();
  r.objectives = problem.objective_names();
  r.evaluations = static_cast<long>(ok.size());
  for (char good : ok) r.failed_evaluations += !good;
  const std::vector<double> nan(r.parameters.size(), std::numeric_limits<double>::quiet_NaN());
  r.total.assign(r.objectives.size(), nan);
  r.first = r.total;
  return r;
}

void PluginRegistry::AddParetoSearch(const std::string& name, ParetoFactory factory) {
  pareto_[name] = std::move(factory);
}
void PluginRegistry::AddRefiner(const std::string& name, RefinerFactory factory) {
  refiners_[name] = std::move(factory);
}
void PluginRegistry::AddSensitivity(const std::string& name, SensitivityFactory factory) {
  sensitivity_[name] = std::move(factory);
}
std::unique_ptr<ParetoSearch> PluginRegistry::MakeParetoSearch(const std::string& name) const {
  return Make(pareto_, "Pareto search", name);
}
std::unique_ptr<LocalRefiner> PluginRegistry::MakeRefiner(const std::string& name) const {
  return Make(refiners_, "refiner", name);
}
std::unique_ptr<SensitivityMethod> PluginRegistry::MakeSensitivity(const std::string& name) const {
  return Make(sensitivity_, "sensitivity method", name);
}

std::vector<std::string> PluginRegistry::ParetoNames() const { return KeysOf(pareto_); }
std::vector<std::string> PluginRegistry::RefinerNames() const { return KeysOf(refiners_); }
std::vector<std::string> PluginRegistry::SensitivityNames() const { return KeysOf(sensitivity_); }

}  // namespace torsion
