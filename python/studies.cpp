// The studies from Python: a Pareto search (the model's study.pareto, NSGA-II by default, then
// its refinement) and global sensitivity indices (M-DRM or Sobol), run by the same plugins as
// torsion-opt and torsion-gsa, returned as arrays and dicts.
#include "bindings.hpp"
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

}  // namespace

py::dict Pareto(const PyModel& pm, const std::optional<std::string>& scenario,
                const std::map<std::string, double>& set, std::optional<int> population,
                std::optional<int> generations, std::optional<std::uint64_t> seed, int threads,
                std::optional<bool> refine) {
  const AnalysisSetup setup = pm.SetupAt(scenario, set);
  const Model& model = *setup.model;
  const auto& study = model.spec().study;
  setup.Require(AnalysisNeeds::Evaluation(), "pareto()");
  CheckStudy(model, Plugins(), {true, refine.value_or(study.refine.enabled)});
  const Evaluator evaluator = setup.MakeEvaluator();
  ParetoOptions options = study.pareto.options;
  if (population) options.population = *population;
  if (generations) options.generations = *generations;
  if (seed) options.seed = *seed;
  options.threads = Threads(threads);
  if (const auto violation = options.Check())
    throw ViolationError(*violation, SourceMark{}, violation->field);
  std::vector<int> objectives;
  for (const auto& name : study.pareto.objectives) objectives.push_back(model.FindObjective(name));
  if (options.reference.empty()) {  // as torsion-opt: 1.5 × the nominal design's objectives
    std::vector<double> f(evaluator.objective_count());
    evaluator.Evaluate(model.design_space().nominal.data(), f.data());
    for (int k : objectives) options.reference.push_back(1.5 * f[k]);
  }
  const EvaluatorProblem problem(evaluator, objectives);
  py::dict out;
  std::vector<ParetoPoint> front;
  {
    py::gil_scoped_release release;
    const ParetoResult search =
        Plugins().MakeParetoSearch(study.pareto.method)->Optimize(problem, options);
    front = search.front;
    if (refine.value_or(study.refine.enabled)) {
      RefineOptions ro = study.refine.options;
      ro.threads = options.threads;
      front = Plugins().MakeRefiner(study.refine.method)->Refine(problem, front, ro).front;
    }
    py::gil_scoped_acquire acquire;
    out["hypervolume"] = ToArray(search.hypervolume);
    out["evaluations"] = search.evaluations;
  }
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
                     const std::map<std::string, double>& set,
                     const std::optional<std::string>& distribution, std::optional<double> cov,
                     std::optional<int> points, std::optional<int> samples,
                     std::optional<int> bootstrap, std::optional<std::uint64_t> seed, int threads) {
  const AnalysisSetup setup = pm.SetupAt(scenario, set);
  const Model& model = *setup.model;
  setup.Require(AnalysisNeeds::Evaluation(), "sensitivity()");
  CheckStudy(model, Plugins(), {});
  const auto& defaults = model.spec().study.sensitivity;
  SensitivityOptions o = defaults.options;
  if (distribution) {
    const auto d = Parse<SensitivityOptions::Distribution>(*distribution);
    if (!d)
      throw ModelError(SourceMark{}, "distribution",
                       "expected " + NameList<SensitivityOptions::Distribution>() + ", found '" +
                           *distribution + "'");
    o.distribution = *d;
  }
  if (cov) o.cov = *cov;
  if (points) o.points = *points;
  if (samples) o.samples = *samples;
  if (bootstrap) o.bootstrap = *bootstrap;
  if (seed) o.seed = *seed;
  o.threads = Threads(threads);
  if (const auto violation = o.Check())
    throw ViolationError(*violation, SourceMark{}, violation->field);
  const std::string name = method ? *method : defaults.method;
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

}  // namespace torsion::python
