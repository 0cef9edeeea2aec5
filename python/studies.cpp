// The studies from Python: a Pareto search (the model's study.pareto, NSGA-II by default, then
// its refinement), global sensitivity indices (M-DRM or Sobol) and a calibration, run by the
// same code as torsion-opt, torsion-gsa and torsion-fit, returned as arrays and dicts.
#include <cmath>

#include "bindings.hpp"
#include "fit_record.hpp"
#include "fit_setup.hpp"
#include "register_plugins.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/evaluator_problem.hpp"
#include "torsion/study.hpp"

namespace torsion::python {
namespace {

Array Matrix(const std::vector<ParetoPoint>& front, bool designs) {
  const py::ssize_t rows = static_cast<py::ssize_t>(front.size());
  const py::ssize_t cols =
      front.empty() ? 0 : static_cast<py::ssize_t>(designs ? front[0].x.size() : front[0].f.size());
  Array out({rows, cols});
  for (py::ssize_t i = 0; i < rows; ++i) {
    const auto& v = designs ? front[i].x : front[i].f;
    std::copy(v.begin(), v.end(), out.mutable_data() + i * cols);
  }
  return out;
}

Array Matrix(const std::vector<std::vector<double>>& rows) {
  const py::ssize_t n = static_cast<py::ssize_t>(rows.size());
  const py::ssize_t m = n == 0 ? 0 : static_cast<py::ssize_t>(rows[0].size());
  Array out({n, m});
  for (py::ssize_t i = 0; i < n; ++i)
    std::copy(rows[i].begin(), rows[i].end(), out.mutable_data() + i * m);
  return out;
}

// Keyword values as text, as Python prints them (repr of a float reads back to it).
GivenOptions Given(const py::kwargs& options) {
  GivenOptions given;
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    std::string text;
    if (value.is_none()) continue;  // as not given
    if (py::isinstance<py::bool_>(value))
      text = value.cast<bool>() ? "true" : "false";
    else if (py::isinstance<py::str>(value))
      text = value.cast<std::string>();
    else if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))
      text = py::repr(value).cast<std::string>();
    else
      throw UsageError(name, "expected a number, true/false or a name, found " +
                                 py::repr(value).cast<std::string>());
    given.emplace_back(name, text);
  }
  return given;
}

}  // namespace

py::dict Pareto(const PyModel& pm, const std::optional<std::string>& scenario,
                const std::map<std::string, double>& set, int threads,
                std::optional<bool> refine_keyword, const py::kwargs& keywords) {
  const Analysis setup = pm.AnalysisAt(scenario, set);
  const Model& model = *setup.model;
  const bool refine = refine_keyword.value_or(model.spec().study.refine.enabled);
  setup.Require(AnalysisNeeds::Evaluation(), "pareto()");
  CheckStudy(model, Plugins(), {true, refine});
  ParetoOptions options =
      ResolveParetoOptions(model, Given(keywords), Spelling::kKeyword, Threads(threads));
  const Evaluator evaluator = setup.MakeEvaluator();
  options.reference = ReferencePoint(model, evaluator);
  const std::vector<int> objectives = SearchObjectives(model);
  const EvaluatorProblem problem(evaluator, objectives);
  py::dict out;
  ParetoStudyResult study;
  {
    py::gil_scoped_release release;
    study = RunParetoStudy(Plugins(), model, problem, options, {},
                           ResolveRefineOptions(model, options.threads), refine);
  }
  out["hypervolume"] = ToArray(study.search.hypervolume);
  out["evaluations"] = study.search.evaluations;
  const std::vector<ParetoPoint>& front = study.front;
  std::vector<std::string> names;
  for (int k : objectives) names.push_back(evaluator.objective_names()[k]);
  out["design_names"] = model.design_space().names;
  out["objective_names"] = names;
  out["designs"] = Matrix(front, true);
  out["objectives"] = Matrix(front, false);
  return out;
}

py::dict Sensitivity(const PyModel& pm, const std::optional<std::string>& method,
                     const std::optional<std::string>& scenario,
                     const std::map<std::string, double>& set, int threads,
                     const py::kwargs& keywords) {
  const Analysis setup = pm.AnalysisAt(scenario, set);
  const Model& model = *setup.model;
  setup.Require(AnalysisNeeds::Evaluation(), "sensitivity()");
  CheckStudy(model, Plugins(), {});
  const SensitivityOptions o =
      ResolveSensitivityOptions(model, Given(keywords), Spelling::kKeyword, Threads(threads));
  const std::string name = method ? *method : model.spec().study.sensitivity.method;
  if (method) CheckMethodName("method", name, Plugins().SensitivityNames());
  const Evaluator evaluator = setup.MakeEvaluator();
  std::vector<int> all(evaluator.objective_count());
  for (int k = 0; k < evaluator.objective_count(); ++k) all[k] = k;
  const int d = evaluator.dimension();
  const EvaluatorProblem centred(
      evaluator, all, std::vector<double>(setup.parameters.begin(), setup.parameters.begin() + d));
  SensitivityResult r;
  {
    py::gil_scoped_release release;
    r = Plugins().MakeSensitivity(name)->Analyze(centred, o);
  }
  py::dict out;
  out["method"] = name;
  out["parameters"] = r.parameters;
  out["objectives"] = r.objectives;
  out["total"] = Matrix(r.total);
  out["first"] = Matrix(r.first);
  if (!r.total_low.empty()) {
    out["total_low"] = Matrix(r.total_low);
    out["total_high"] = Matrix(r.total_high);
    out["first_low"] = Matrix(r.first_low);
    out["first_high"] = Matrix(r.first_high);
  }
  out["evaluations"] = r.evaluations;
  out["warnings"] = r.warnings;
  return out;
}

py::dict Fit(const PyModel& pm, const std::variant<std::string, std::vector<std::string>>& data,
             const std::optional<std::vector<std::string>>& parameters,
             const std::optional<std::string>& scenario, const std::map<std::string, double>& set,
             const std::optional<std::string>& loss, std::optional<double> time_rpm, int threads,
             const py::kwargs& keywords) {
  if (time_rpm && !(std::isfinite(*time_rpm) && *time_rpm > 0))
    throw UsageError("time_rpm", "expected an engine speed > 0 [rpm]");
  const Analysis setup = pm.AnalysisAt(scenario, set);
  const Model& model = *setup.model;
  setup.Require({true, true, false, false}, "fit()");
  fit::FitRun run;
  run.setup = &setup;
  std::string list;
  for (const std::string& name : parameters.value_or(std::vector<std::string>{}))
    list += (list.empty() ? "" : ",") + name;
  if (parameters && parameters->empty()) throw UsageError("parameters", "name at least one");
  run.fitted = fit::FittedParameters(model, list, "parameters");
  std::vector<std::string> given;
  for (const auto& [name, value] : set) given.push_back(name);
  fit::CheckStarts(model, setup.parameters, run.fitted, given, "set");
  run.options = ResolveFitOptions(model, Given(keywords), Spelling::kKeyword, Threads(threads));
  if (loss) fit::ApplyLoss(*loss, "loss", run.options);
  const std::vector<std::string> files = std::holds_alternative<std::string>(data)
                                             ? std::vector<std::string>{std::get<std::string>(data)}
                                             : std::get<std::vector<std::string>>(data);
  fit::ReadFitData(model, setup.parameters, fit::DataFiles(model, files, "data"), time_rpm, "data",
                   run);
  {
    py::gil_scoped_release release;
    fit::RunFit(run);
  }
  return py::module_::import("json").attr("loads")(fit::FitJson(run).dump());
}

}  // namespace torsion::python
