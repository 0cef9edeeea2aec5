#include "study_plan.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "app_support.hpp"
#include "register_plugins.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/model_io.hpp"
#include "torsion/study.hpp"

namespace torsion::opt {
namespace {

namespace fs = std::filesystem;

// The refinement's method and declared settings (not its run settings: threads).
Json RefineSettingsJson(const Model& model) {
  const auto& refine = model.spec().study.refine;
  Json out = Json{{"method", refine.method}};
  RefineOptions::Fields(refine.options, [&](const auto& value, const OptionInfo& info) {
    if (!info.run_setting) out[info.key] = value;
  });
  return out;
}

Json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  try {
    return Json::parse(in);
  } catch (const std::exception&) {
    return Json();  // unreadable: treated as a foreign file
  }
}

// The first top-level key in which two fingerprints differ ("" if none).
std::string Difference(const Json& a, const Json& b) {
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b.at(key) != value) return key;
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) return key;
  return "";
}

// The model's study.pareto with the command line's flags over it, and its reference point.
ParetoOptions SearchOptions(const OptOptions& o, const Model& model, const std::string& scenario,
                            const std::shared_ptr<const Model>& shared) {
  ParetoOptions options = ResolveParetoOptions(model, o.search, Spelling::kFlag, o.threads);
  options.ranks = o.ranks;
  const Evaluator evaluator(shared, model.ScenarioParameters(scenario), model.protocol(),
                            model.speeds());
  options.reference = ReferencePoint(model, evaluator);
  return options;
}

// Refuses a folder whose checkpoint or summary belongs to another study (unless --force), and
// reads the checkpoint to resume.
void GuardFolder(const OptOptions& o, PlannedStudy& plan) {
  const fs::path checkpoint = fs::path(plan.dir) / "checkpoint.json";
  const fs::path summary = fs::path(plan.dir) / "summary.json";
  for (const fs::path& existing : {checkpoint, summary}) {
    if (!fs::exists(existing)) continue;
    const Json old = ReadJson(existing);
    const Json old_fingerprint = old.contains("fingerprint") ? old["fingerprint"] : Json();
    const std::string differs = Difference(old_fingerprint, plan.fingerprint);
    if (differs.empty()) continue;
    if (o.resume)
      throw ModelError(SourceMark{existing.string(), 0, 0}, differs,
                       "cannot resume: the model file or the settings changed since this "
                       "checkpoint was written (first difference: '" +
                           differs + "')");
    if (!o.force)
      throw ModelError(SourceMark{existing.string(), 0, 0}, differs,
                       "the folder holds results of another model or other settings (first "
                       "difference: '" +
                           differs + "'); use --force to overwrite, or --out");
  }
  if (o.resume && fs::exists(checkpoint)) {
    try {
      plan.resume = StateFromJson(ReadJson(checkpoint).at("state"));
    } catch (const std::exception& e) {
      throw ModelError(SourceMark{checkpoint.string(), 0, 0}, "state",
                       std::string("the checkpoint is unreadable: ") + e.what());
    }
  }
}

// The model whose nominal design Figures 4–6 show beside the best design: study.report.baseline
// (relative to the model file), else the model itself.
std::shared_ptr<const Model> Baseline(const std::string& model_path,
                                      const std::shared_ptr<const Model>& model) {
  const auto& report = model->spec().study.report;
  if (report.baseline.empty()) return model;
  const fs::path path = fs::path(model_path).parent_path() / report.baseline;
  if (!fs::is_regular_file(path))
    throw ModelError(report.baseline_mark, "study.report.baseline",
                     "no such file: " + path.string());
  return LoadModel(path.string());
}

}  // namespace

std::string ComparisonDir(const OptOptions& options, const std::string& scenario) {
  return (options.out.empty() ? "results" : options.out) + "/comparison/" +
         app::ScenarioLabel(scenario);
}

Plan PlanStudies(const OptOptions& o, const std::vector<std::shared_ptr<const Model>>& models) {
  std::vector<std::string> scenarios;
  if (o.scenario == "all") {
    scenarios = models[0]->ScenarioNames();
    if (scenarios.empty()) scenarios.push_back("");
  } else {
    scenarios.push_back(o.scenario);
  }
  for (const auto& model : models) {
    CheckStudy(*model, Plugins(), {true, model->spec().study.refine.enabled && !o.no_refine});
    for (const auto& s : scenarios) model->ScenarioParameters(s);  // throws if unknown
  }
  const bool several = models.size() > 1;
  // Several models write into folders named after them: two of one name would share one.
  for (std::size_t k = 0; k < models.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (models[j]->name() == models[k]->name())
        throw UsageError("MODEL", o.models[j] + " and " + o.models[k] + " are both named '" +
                                      models[k]->name() +
                                      "': their results would share a folder; give each model "
                                      "its own name");
  Plan result;
  for (const auto& scenario : scenarios) {
    for (std::size_t k = 0; k < models.size(); ++k) {
      const Model& model = *models[k];
      const auto& study = model.spec().study.pareto;
      PlannedStudy plan;
      plan.model = k;
      plan.scenario = scenario;
      const std::string base = o.out.empty() ? app::ResultsDir(model)
                               : several     ? o.out + "/" + model.name()
                                             : o.out;
      plan.dir = base + "/" + app::ScenarioLabel(scenario);
      plan.options = SearchOptions(o, model, scenario, models[k]);
      plan.refine = model.spec().study.refine.enabled && !o.no_refine;
      plan.baseline = Baseline(o.models[k], models[k]);
      const ParetoOptions& options = plan.options;
      // What changes the results: the model without its study block, and the settings of the
      // steps that run as resolved (file and flags alike); not the file's bytes.
      plan.fingerprint = Json{{"model", model.name()},
                              {"model_content", ModelContentDigest(o.models[k])},
                              {"scenario", scenario}};
      plan.fingerprint.update(SearchSettingsJson(options));
      plan.fingerprint.update(Json{{"reference", options.reference},
                                   {"refine", plan.refine},
                                   {"method", study.method},
                                   {"objectives", study.objectives}});
      if (plan.refine) plan.fingerprint["refine_settings"] = RefineSettingsJson(model);
      if (!o.overrides.empty()) plan.fingerprint["overrides"] = o.overrides.ToJson();
      // The lock first: a concurrent run's files are not read as if they were finished.
      result.locks.emplace_back(plan.dir);
      GuardFolder(o, plan);
      result.studies.push_back(std::move(plan));
    }
    if (several) result.locks.emplace_back(ComparisonDir(o, scenario));
  }
  return result;
}

Json SearchSettingsJson(const ParetoOptions& options) {
  Json out = Json::object();
  ParetoOptions::Fields(options, [&](const auto& value, const OptionInfo& info) {
    if (!info.run_setting) out[info.key] = value;
  });
  return out;
}

Json StateToJson(const ParetoState& s) {
  return Json{{"generation", s.generation},
              {"evaluations", s.evaluations},
              {"failed_evaluations", s.failed_evaluations},
              {"random_state", s.random_state},
              {"hypervolume", s.hypervolume},
              {"x", s.x},
              {"f", s.f}};
}

ParetoState StateFromJson(const Json& j) {
  ParetoState s;
  s.generation = j.at("generation").get<int>();
  s.x = j.at("x").get<std::vector<double>>();
  s.f = j.at("f").get<std::vector<double>>();
  s.random_state = j.at("random_state").get<std::string>();
  s.hypervolume = j.at("hypervolume").get<std::vector<double>>();
  s.evaluations = j.at("evaluations").get<long>();
  s.failed_evaluations = j.at("failed_evaluations").get<long>();
  return s;
}

}  // namespace torsion::opt
