// What the binding files share: NumPy conversion, the Python-side Model (a loaded model and the
// `set` given to load()) and Evaluator, and the studies (studies.cpp).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "analysis_keywords.hpp"
#include "torsion/error.hpp"
#include "torsion/periodic_orbit.hpp"
#include "torsion/study.hpp"

namespace torsion::python {

namespace py = pybind11;

// 0 threads: all cores.
inline int Threads(int threads) {
  return threads > 0 ? threads
                     : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

inline Array ToArray(const std::vector<double>& values) {
  Array out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

// The design vector: the given one (checked against the design space), else the parameters'.
inline std::vector<double> DesignOf(const Analysis& setup, const std::optional<Array>& design) {
  const int d = setup.model->design_space().size();
  if (!design) return std::vector<double>(setup.parameters.begin(), setup.parameters.begin() + d);
  if (design->ndim() != 1 || design->shape(0) != d)
    throw UsageError("design", "expected " + std::to_string(d) + " values (" +
                                   std::to_string(design->size()) +
                                   " given), in the order of design_names");
  return std::vector<double>(design->data(), design->data() + d);
}

// A loaded model with the `set` given to load(): it applies to every call, whose own `set`
// takes precedence.
struct PyModel {
  std::shared_ptr<const Model> model;
  std::map<std::string, double> set;

  Analysis AnalysisFor(AnalysisKeywords keywords) const {
    for (const auto& [name, value] : set) keywords.set.try_emplace(name, value);
    return Resolve(model, keywords);
  }
  // The scenario's setup with `set`, its parameters at `design` (none: the scenario's design).
  Analysis AnalysisAt(const std::optional<std::string>& scenario,
                      const std::map<std::string, double>& call_set,
                      const std::optional<Array>& design = std::nullopt) const {
    AnalysisKeywords keywords;
    keywords.scenario = scenario;
    keywords.set = call_set;
    Analysis setup = AnalysisFor(keywords);
    const std::vector<double> x = DesignOf(setup, design);
    std::copy(x.begin(), x.end(), setup.parameters.begin());
    // A design no model can have (a negative inertia) is refused as `set` refuses it.
    if (const std::string problem = setup.model->DesignProblem(setup.parameters.data());
        !problem.empty())
      throw UsageError("design", problem);
    if (const std::string problem = setup.model->LawViolation(setup.parameters.data());
        !problem.empty())
      throw UsageError("design", problem);
    return setup;
  }
};

struct PyEvaluator {
  Analysis setup;
  std::shared_ptr<Evaluator> evaluator;

  explicit PyEvaluator(Analysis s) : setup(std::move(s)) {
    setup.Require(AnalysisNeeds::Sweep(), "evaluator()");
    evaluator = std::make_shared<Evaluator>(setup.MakeEvaluator());
  }

  py::object Evaluate(const Array& x, int threads, bool return_status) const {
    setup.Require(AnalysisNeeds::Evaluation(), "evaluate()");
    const int d = evaluator->dimension(), m = evaluator->objective_count();
    const bool single = x.ndim() == 1;
    if (!(single ? x.shape(0) == d : x.ndim() == 2 && x.shape(1) == d))
      throw UsageError("X", "expected an array of shape (n, " + std::to_string(d) + ") or (" +
                                std::to_string(d) + ",): one column per design parameter");
    const std::vector<double> designs(x.data(), x.data() + x.size());
    std::vector<double> objectives;
    std::vector<EvalStatus> status;
    {
      py::gil_scoped_release release;
      status = evaluator->EvaluateBatch(designs, objectives, Threads(threads));
    }
    const py::ssize_t n = single ? 1 : x.shape(0);
    Array f = single ? Array(m) : Array({n, static_cast<py::ssize_t>(m)});
    std::copy(objectives.begin(), objectives.end(), f.mutable_data());
    if (!return_status) return std::move(f);
    py::array_t<int> codes(n);
    for (py::ssize_t i = 0; i < n; ++i) codes.mutable_data()[i] = static_cast<int>(status[i]);
    return py::make_tuple(f, codes);
  }

  py::dict Sweep(const std::optional<Array>& design,
                 const std::optional<std::vector<std::string>>& signals) const {
    const Model& model = *setup.model;
    std::vector<std::string> names = signals ? *signals : model.signal_names();
    std::vector<int> indices;
    for (const auto& name : names) {
      const int index = model.FindSignal(name);
      if (index < 0) throw UsageError("signals", "no signal '" + name + "'");
      indices.push_back(index);
    }
    const std::vector<double> x = DesignOf(setup, design);
    std::vector<std::vector<SignalStats>> stats;
    std::vector<OrbitStatus> orbits;
    {
      py::gil_scoped_release release;
      stats = evaluator->Sweep(x.data(), indices, &orbits);
    }
    py::dict mean, std_dev;
    for (std::size_t s = 0; s < names.size(); ++s) {
      std::vector<double> a, b;
      for (const auto& st : stats[s]) a.push_back(st.mean), b.push_back(st.std);
      mean[py::str(names[s])] = ToArray(a);
      std_dev[py::str(names[s])] = ToArray(b);
    }
    py::dict out;
    out["speeds_rpm"] = ToArray(evaluator->speeds());
    out["mean"] = mean;
    out["std"] = std_dev;
    // The steady protocol on a network with coupling laws: how each speed's orbit was found.
    if (!orbits.empty()) {
      std::vector<std::string> kind;
      std::vector<double> floquet, iterations, jump, settle, window, agree;
      for (const auto& o : orbits) {
        kind.push_back(o.Name());
        floquet.push_back(o.floquet_max);
        iterations.push_back(o.newton_iterations);
        jump.push_back(o.jump);
        settle.push_back(o.settle_periods);
        window.push_back(o.window_periods);
        agree.push_back(o.window_tolerance);
      }
      out["orbit"] = kind;
      out["floquet_max"] = ToArray(floquet);
      out["newton_iterations"] = ToArray(iterations);
      out["jump"] = ToArray(jump);
      out["settle_periods"] = ToArray(settle);
      out["window_periods"] = ToArray(window);
      out["window_tolerance"] = ToArray(agree);
    }
    return out;
  }
};

// model.pareto(...), model.sensitivity(...) and model.fit(...) (studies.cpp).
// The studies' option keywords (population=, cov=, …) are those the options structs declare
// (study_options.hpp), read and checked by the study layer as the programs' flags are.
py::dict Pareto(const PyModel& model, const std::optional<std::string>& scenario,
                const std::map<std::string, double>& set, int threads, std::optional<bool> refine,
                const py::kwargs& options);
py::dict Sensitivity(const PyModel& model, const std::optional<std::string>& method,
                     const std::optional<std::string>& scenario,
                     const std::map<std::string, double>& set, int threads,
                     const py::kwargs& options);
// Data: order-data CSV files (none: the model's study.fit.data).
py::dict Fit(const PyModel& model, const std::variant<std::string, std::vector<std::string>>& data,
             const std::optional<std::vector<std::string>>& parameters,
             const std::optional<std::string>& scenario, const std::map<std::string, double>& set,
             const std::optional<std::string>& loss, std::optional<double> time_rpm, int threads,
             const py::kwargs& options);
// The keywords' help: "population: individuals per generation; …".
template <typename Options>
std::string OptionKeywordsDoc() {
  std::string out;
  for (const OptionInfo& info : DeclaredOptions<Options>())
    if (!info.run_setting) out += std::string("\n  ") + info.key + ": " + info.doc;
  return out;
}

}  // namespace torsion::python
