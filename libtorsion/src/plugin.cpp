#include "torsion/plugin.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace torsion {
namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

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

}  // namespace

bool ParetoOptions::IsValid(std::string* error) const {
  if (population < 4 || population % 2)
    return Fail(error, "ParetoOptions::population = " + std::to_string(population) +
                           ". Violated constraint: population >= 4 and even");
  if (population > 100000) return Fail(error, "ParetoOptions::population > 100000");
  if (generations < 0 || generations > 1000000)
    return Fail(error, "ParetoOptions::generations = " + std::to_string(generations) +
                           ". Violated constraint: 0 <= generations <= 1e6");
  if (!(pareto_fraction > 0 && pareto_fraction <= 1))
    return Fail(error, "ParetoOptions::pareto_fraction. Violated constraint: 0 < pareto_fraction <= 1");
  if (elite_count < 0 || elite_count > population)
    return Fail(error, "ParetoOptions::elite_count. Violated constraint: 0 <= elite_count <= population");
  if (threads < 1) return Fail(error, "ParetoOptions::threads. Violated constraint: threads >= 1");
  if (!(crossover_probability >= 0 && crossover_probability <= 1))
    return Fail(error, "ParetoOptions::crossover_probability. Violated constraint: in [0, 1]");
  if (!(crossover_eta > 0) || !(mutation_eta > 0))
    return Fail(error, "ParetoOptions::crossover_eta/mutation_eta. Violated constraint: > 0");
  if (mutation_probability > 1)
    return Fail(error, "ParetoOptions::mutation_probability. Violated constraint: <= 1");
  return true;
}

bool RefineOptions::IsValid(std::string* error) const {
  if (max_iterations < 1) return Fail(error, "RefineOptions::max_iterations. Violated constraint: >= 1");
  if (threads < 1) return Fail(error, "RefineOptions::threads. Violated constraint: >= 1");
  if (objective == constraint)
    return Fail(error, "RefineOptions::objective == constraint. Violated constraint: they differ");
  return true;
}

bool SensitivityOptions::IsValid(std::string* error) const {
  if (!(cov > 0 && cov < 1)) return Fail(error, "SensitivityOptions::cov. Violated constraint: 0 < cov < 1");
  if (points < 1 || points > 64)
    return Fail(error, "SensitivityOptions::points. Violated constraint: 1 <= points <= 64");
  if (samples < 16 || samples > (1 << 22))
    return Fail(error, "SensitivityOptions::samples. Violated constraint: 16 <= samples <= 2^22");
  if (intervals < 1 || intervals > 64)
    return Fail(error, "SensitivityOptions::intervals. Violated constraint: 1 <= intervals <= 64");
  if (bootstrap < 0) return Fail(error, "SensitivityOptions::bootstrap. Violated constraint: >= 0");
  if (threads < 1) return Fail(error, "SensitivityOptions::threads. Violated constraint: >= 1");
  return true;
}

std::string ParetoResult::BriefReport() const {
  std::ostringstream out;
  out << "front of " << front.size() << " points, " << evaluations << " evaluations ("
      << failed_evaluations << " failed), " << seconds << " s";
  if (!hypervolume.empty()) out << ", hypervolume " << hypervolume.back();
  return out.str();
}

std::string RefineResult::BriefReport() const {
  std::ostringstream out;
  out << improved << " of " << front.size() << " points improved, " << evaluations
      << " evaluations, " << seconds << " s";
  return out.str();
}

std::string SensitivityResult::BriefReport() const {
  std::ostringstream out;
  out << parameters.size() << " parameters, " << objectives.size() << " objectives, "
      << evaluations << " evaluations (" << failed_evaluations << " failed), " << seconds << " s";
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

}  // namespace torsion
