// The Python module `torsion` (its compiled part, torsion._torsion): load a model, evaluate
// designs in parallel with the GIL released, modes, sweeps, time histories; the studies
// (Pareto search, sensitivity) are in studies.cpp. Errors in the model or the keywords raise
// torsion.ModelError with the text torsion-sim prints.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>

#include "analysis_keywords.hpp"
#include "bindings.hpp"
#include "torsion/error.hpp"
#include "torsion/model_io.hpp"
#include "torsion/modes.hpp"
#include "torsion/order_analysis.hpp"
#include "torsion/order_response.hpp"
#include "torsion/runup.hpp"
#include "torsion/time_history.hpp"

namespace py = pybind11;

namespace torsion::python {
namespace {

// A keyword's number within torsion-sim's limits for its flag, or a ValueError naming it.
double InRange(double value, double low, double high, const char* keyword) {
  if (!(std::isfinite(value) && value >= low && value <= high))
    throw py::value_error(std::string(keyword) + ": expected a number in [" + ShortestText(low) +
                          ", " + ShortestText(high) + "], found " + ShortestText(value));
  return value;
}

AnalysisKeywords Keywords(const std::optional<std::string>& scenario,
                          const std::map<std::string, double>& set,
                          const std::optional<std::string>& protocol,
                          const std::optional<double>& duration,
                          const std::optional<std::tuple<double, double, int>>& speeds,
                          const std::string& solver, double tolerance) {
  return AnalysisKeywords{scenario, set, protocol, duration, speeds, solver, tolerance};
}

py::list Modes(const PyModel& m, const std::optional<double>& rpm,
               const std::optional<std::string>& scenario, const std::map<std::string, double>& set,
               const std::optional<Array>& design, const std::string& linearize) {
  const Analysis setup = m.AnalysisAt(scenario, set, design);
  const Model& model = *setup.model;
  if (rpm) InRange(*rpm, 1e-3, 1e5, "rpm");
  if (linearize != "operating-point" && linearize != "first-stage")
    throw py::value_error("linearize: expected 'operating-point' or 'first-stage', found '" +
                          linearize + "'");
  const Network net = model.Assemble(setup.parameters.data(), {})
                          .AtSpeed(setup.ModesSpeed(rpm, "rpm"))
                          .Linearized(linearize == "first-stage" ? Linearization::kFirstStage
                                                                 : Linearization::kOperatingPoint);
  const auto modes = ComputeModes(net, net.rigid_modes);
  py::list out;
  for (const auto& mode : modes) {
    py::dict d, shape;
    d["frequency_hz"] = mode.frequency_hz;
    d["damped_frequency_hz"] = mode.damped_frequency_hz;
    d["damping_ratio"] = mode.damping_ratio;
    d["overdamped"] = mode.overdamped;
    d["rigid_body"] = mode.rigid_body;
    const auto& nodes = model.dof_names();
    for (std::size_t i = 0; i < nodes.size(); ++i) shape[py::str(nodes[i])] = mode.shape(i);
    d["shape"] = shape;
    out.append(d);
  }
  return out;
}

// The `signals` keyword: the given names, or every coupling torque.
std::vector<std::string> SignalNames(const Model& model,
                                     const std::optional<std::vector<std::string>>& signals) {
  if (signals) return *signals;
  std::vector<std::string> names;
  for (const auto& c : model.spec().couplings) names.push_back(c.name + ".torque");
  return names;
}

std::vector<int> SignalIndices(const Model& model, const std::vector<std::string>& names) {
  std::vector<int> indices;
  for (const auto& name : names) {
    const int index = model.FindSignal(name);
    if (index < 0) throw UsageError("signals", "no signal '" + name + "'");
    indices.push_back(index);
  }
  return indices;
}

py::dict TimeHistoryOf(const PyModel& m, double rpm, const std::optional<double>& end, double step,
                       const std::optional<std::vector<std::string>>& signals,
                       const std::optional<std::string>& scenario,
                       const std::map<std::string, double>& set, const std::optional<Array>& design,
                       double tolerance) {
  const Analysis setup = m.AnalysisAt(scenario, set, design);
  const Model& model = *setup.model;
  // As torsion-sim --time: from rest, a net mean torque on a free part accelerates it.
  InRange(rpm, 1e-3, 1e5, "rpm");
  if (end) InRange(*end, 1e-6, 1e4, "end");
  InRange(step, 1e-7, 10.0, "step");
  setup.Require(AnalysisNeeds::TimeHistory(), "time_history()");
  const std::vector<std::string> names = SignalNames(model, signals);
  const Network net = model.Assemble(setup.parameters.data(), SignalIndices(model, names));
  const double end_s = setup.HistoryEnd(end, "end");
  if (end_s / step > 2e7)
    throw py::value_error("step: more than 2e7 samples: raise step or lower end (as torsion-sim)");
  TimeHistory history;
  {
    py::gil_scoped_release release;
    history = SimulateAnyNetwork(net, rpm, end_s, step, tolerance);
  }
  py::dict out;
  out["time_s"] = ToArray(history.time_s);
  for (std::size_t o = 0; o < names.size(); ++o)
    out[py::str(names[o])] = ToArray(history.outputs[o]);
  return out;
}

py::dict RunUpOf(const PyModel& m, double from_rpm, double to_rpm, double seconds,
                 const std::optional<std::vector<double>>& orders,
                 const std::optional<std::vector<std::string>>& signals,
                 const std::optional<std::string>& scenario,
                 const std::map<std::string, double>& set, const std::optional<Array>& design,
                 double tolerance) {
  const Analysis setup = m.AnalysisAt(scenario, set, design);
  const Model& model = *setup.model;
  setup.Require(AnalysisNeeds::TimeHistory(), "runup()");
  const RunUpSpec spec{from_rpm, to_rpm, seconds, 64};
  if (const std::string problem = spec.Problem(); !problem.empty())
    throw py::value_error("runup: " + problem);
  const std::vector<std::string> names = SignalNames(model, signals);
  const Network net = model.Assemble(setup.parameters.data(), SignalIndices(model, names));
  std::vector<double> order_list;
  if (orders) {
    order_list = *orders;
  } else {
    for (const auto& h : net.harmonics) order_list.push_back(h.order);
  }
  RunUpHistory history;
  std::vector<OrderCuts> cuts;
  {
    py::gil_scoped_release release;
    history = SimulateRunUp(net, model.FrameInertia(setup.parameters.data()), spec, tolerance);
    for (std::size_t o = 0; o < names.size(); ++o)
      cuts.push_back(TrackOrders(history, static_cast<int>(o), order_list, 64));
  }
  py::dict out, order_cuts;
  out["time_s"] = ToArray(history.time_s);
  out["speed_rpm"] = ToArray(history.speed_rpm);
  for (std::size_t o = 0; o < names.size(); ++o) {
    out[py::str(names[o])] = ToArray(history.outputs[o]);
    py::dict per_order;
    for (std::size_t q = 0; q < order_list.size(); ++q)
      per_order[py::float_(order_list[q])] = ToArray(cuts[o].amplitude[q]);
    order_cuts[py::str(names[o])] = per_order;
  }
  order_cuts["speed_rpm"] = ToArray(cuts.empty() ? std::vector<double>{} : cuts[0].speed_rpm);
  out["order_cuts"] = order_cuts;
  return out;
}

py::dict OrderResponseOf(const PyModel& m, const std::optional<std::vector<double>>& orders,
                         const std::optional<std::vector<std::string>>& signals,
                         const std::optional<std::string>& scenario,
                         const std::map<std::string, double>& set,
                         const std::optional<Array>& design) {
  const Analysis setup = m.AnalysisAt(scenario, set, design);
  const Model& model = *setup.model;
  setup.Require(AnalysisNeeds{true, true, false, false}, "order_response()");  // no protocol
  const std::vector<std::string> names = SignalNames(model, signals);
  const Network net = model.Assemble(setup.parameters.data(), SignalIndices(model, names));
  const std::vector<double> order_list = orders ? *orders : ExcitedOrders(net);
  if (const std::string why = WhyNoOrderResponse(net, order_list); !why.empty())
    throw UsageError("orders", why);
  OrderResponse r;
  {
    py::gil_scoped_release release;
    r = ComputeOrderResponse(net, setup.speeds.Speeds(), order_list,
                             setup.solver.integrator_tolerance);
  }
  py::dict out;
  out["speed_rpm"] = ToArray(r.speeds_rpm);
  out["orders"] = r.orders;
  if (!r.orbits.empty()) {
    std::vector<std::string> orbits;
    for (const OrbitStatus& status : r.orbits) orbits.push_back(status.Name());
    out["orbit"] = orbits;
  }
  for (std::size_t o = 0; o < names.size(); ++o) {
    const auto matrix = [&](const std::vector<std::vector<double>>& rows) {
      Array a({rows.size(), r.speeds_rpm.size()});
      auto view = a.mutable_unchecked<2>();
      for (std::size_t q = 0; q < rows.size(); ++q)
        for (std::size_t i = 0; i < r.speeds_rpm.size(); ++i) view(q, i) = rows[q][i];
      return a;
    };
    py::dict signal;
    signal["amplitude"] = matrix(r.amplitude[o]);
    signal["phase"] = matrix(r.phase[o]);
    out[py::str(names[o])] = signal;
  }
  return out;
}

void BindEvaluator(py::module_& m) {
  py::enum_<EvalStatus>(m, "Status", "Outcome of one design's evaluation.", py::arithmetic())
      .value("OK", EvalStatus::kOk)
      .value("SOLVER_FAILED", EvalStatus::kSolverFailed)
      .value("NON_FINITE", EvalStatus::kNonFinite)
      .value("INFEASIBLE", EvalStatus::kInfeasible);

  py::class_<PyEvaluator>(m, "Evaluator",
                          "The objectives of designs of one model, scenario, protocol and speed "
                          "grid. Made by Model.evaluator().")
      .def_property_readonly(
          "design_names", [](const PyEvaluator& e) { return e.evaluator->design_space().names; },
          "The design parameters, in the order of X's columns.")
      .def_property_readonly(
          "bounds",
          [](const PyEvaluator& e) {
            std::vector<std::pair<double, double>> b;
            const auto& space = e.evaluator->design_space();
            for (int j = 0; j < space.size(); ++j) b.emplace_back(space.lower[j], space.upper[j]);
            return b;
          },
          "(lower, upper) per design parameter, as scipy.optimize takes them.")
      .def_property_readonly(
          "nominal",
          [](const PyEvaluator& e) {
            return ToArray(std::vector<double>(
                e.setup.parameters.begin(), e.setup.parameters.begin() + e.evaluator->dimension()));
          },
          "The design of the scenario and `set` values (the model's nominal design otherwise).")
      .def_property_readonly(
          "objective_names", [](const PyEvaluator& e) { return e.evaluator->objective_names(); },
          "The objectives, in the order of the result's columns.")
      .def_property_readonly("scenario", [](const PyEvaluator& e) { return e.setup.scenario; })
      .def_property_readonly("speeds_rpm",
                             [](const PyEvaluator& e) { return ToArray(e.evaluator->speeds()); })
      .def("evaluate", &PyEvaluator::Evaluate, py::arg("X"), py::arg("threads") = 0,
           py::arg("return_status") = false,
           "Objectives of the designs X (n × d, or one design of d values): an (n × m) array, "
           "NaN where a design failed. Evaluated in parallel on `threads` (0: all cores) with "
           "the GIL released; the result does not depend on the thread count. With "
           "return_status, also the Status code of each design.")
      .def("sweep", &PyEvaluator::Sweep, py::arg("design") = py::none(),
           py::arg("signals") = py::none(),
           "Mean and std of every signal (or the given ones) at every speed: {'speeds_rpm', "
           "'mean': {signal: array}, 'std': {signal: array}}, as torsion-sim --sweep writes; "
           "under the steady protocol with coupling laws also 'orbit' (periodic, "
           "subharmonic:K, aperiodic), 'floquet_max' (NaN if aperiodic), 'newton_iterations', "
           "'jump' (1: not reached from the previous speed's orbit), 'settle_periods', and an "
           "aperiodic speed's 'window_periods' and 'window_tolerance', as the sweep's CSV.");
}

void BindModel(py::module_& m) {
  py::class_<PyModel>(m, "Model", "A model file, loaded and checked. Made by torsion.load().")
      .def_property_readonly("name", [](const PyModel& pm) { return pm.model->name(); })
      .def_property_readonly("file", [](const PyModel& pm) { return pm.model->spec().file; })
      .def_property_readonly("scenarios",
                             [](const PyModel& pm) { return pm.model->ScenarioNames(); })
      .def_property_readonly("parameter_names",
                             [](const PyModel& pm) { return pm.model->parameter_names(); })
      .def_property_readonly("design_names",
                             [](const PyModel& pm) { return pm.model->design_space().names; })
      .def_property_readonly("signal_names",
                             [](const PyModel& pm) { return pm.model->signal_names(); })
      .def_property_readonly("nodes", [](const PyModel& pm) { return pm.model->dof_names(); })
      .def_property_readonly(
          "warnings", [](const PyModel& pm) { return pm.model->warnings(); },
          "What the loader noticed but allowed (a nominal outside its bounds, ...).")
      .def(
          "evaluator",
          [](const PyModel& pm, const std::optional<std::string>& scenario,
             const std::map<std::string, double>& set, const std::optional<std::string>& protocol,
             const std::optional<double>& duration,
             const std::optional<std::tuple<double, double, int>>& speeds,
             const std::string& solver, double tolerance) {
            return PyEvaluator(pm.AnalysisFor(
                Keywords(scenario, set, protocol, duration, speeds, solver, tolerance)));
          },
          py::kw_only(), py::arg("scenario") = py::none(),
          py::arg("set") = std::map<std::string, double>{}, py::arg("protocol") = py::none(),
          py::arg("duration") = py::none(), py::arg("speeds") = py::none(),
          py::arg("solver") = "auto", py::arg("tolerance") = SolverOptions().integrator_tolerance,
          "An Evaluator for a scenario (default: the first), parameter overrides `set` "
          "({name: value}, like --set), protocol ('transient' or 'steady'), window duration "
          "[s], speeds (from_rpm, to_rpm, points), solver ('auto', 'exact', 'vanloan', "
          "'integrator') and the integrator's tolerance: torsion-sim's options.")
      .def("modes", &Modes, py::kw_only(), py::arg("rpm") = py::none(),
           py::arg("scenario") = py::none(), py::arg("set") = std::map<std::string, double>{},
           py::arg("design") = py::none(), py::arg("linearize") = "operating-point",
           "Natural frequencies, damping ratios and mode shapes (a list of dicts, as "
           "torsion-sim --modes --json): for a model with coupling laws, of the linearization "
           "about the static state under the mean torque ('operating-point', each law on the "
           "slope it sits on there) or with every law at its first slope ('first-stage'); "
           "rigid-body modes at exactly 0 Hz. rpm: the engine speed of a model with "
           "centrifugal pendulums (default: the grid's lowest).")
      .def("time_history", &TimeHistoryOf, py::arg("rpm"), py::kw_only(),
           py::arg("end") = py::none(), py::arg("step") = 1e-3, py::arg("signals") = py::none(),
           py::arg("scenario") = py::none(), py::arg("set") = std::map<std::string, double>{},
           py::arg("design") = py::none(), py::arg("tolerance") = 1e-9,
           "The time history from zero relative state at one engine speed: {'time_s': array, "
           "signal: array}, every coupling torque by default (torsion-sim --time). `end` "
           "defaults to the protocol's window end, `step` is the sampling interval [s].")
      .def("runup", &RunUpOf, py::arg("from_rpm"), py::arg("to_rpm"), py::arg("seconds"),
           py::kw_only(), py::arg("orders") = py::none(), py::arg("signals") = py::none(),
           py::arg("scenario") = py::none(), py::arg("set") = std::map<std::string, double>{},
           py::arg("design") = py::none(), py::arg("tolerance") = 1e-9,
           "A run-up (or run-down) as torsion-sim --runup: {'time_s', 'speed_rpm', signal: "
           "array (64 samples per engine revolution), 'order_cuts': {'speed_rpm': window "
           "centres, signal: {order: amplitude}}}, every coupling torque and the model's "
           "orders by default. Linear models only.")
      .def("order_response", &OrderResponseOf, py::kw_only(), py::arg("orders") = py::none(),
           py::arg("signals") = py::none(), py::arg("scenario") = py::none(),
           py::arg("set") = std::map<std::string, double>{}, py::arg("design") = py::none(),
           "The steady-state order responses over the model's speed grid, as torsion-sim "
           "--sweep --orders writes them: {'speed_rpm', 'orders', signal: {'amplitude', "
           "'phase'} (orders × speeds; the order's part is amplitude·sin(order·φ_e + phase))}, "
           "every coupling torque and the model's orders by default. Linear models only.")
      .def("pareto", &Pareto, py::kw_only(), py::arg("scenario") = py::none(),
           py::arg("set") = std::map<std::string, double>{}, py::arg("threads") = 0,
           py::arg("refine") = py::none(),
           ("The model's Pareto study (study.pareto: NSGA-II on F1, F2 by default, then the "
            "refinement unless refine=False), as torsion-opt runs it: {'design_names', "
            "'objective_names', 'designs' (k × d), 'objectives' (k × m, the searched "
            "objectives), 'hypervolume' per generation, 'evaluations'}. The same seed and "
            "options give the same front on any thread count. Keywords over the model's "
            "study.pareto:" +
            OptionKeywordsDoc<ParetoOptions>())
               .c_str())
      .def("sensitivity", &Sensitivity, py::kw_only(), py::arg("method") = py::none(),
           py::arg("scenario") = py::none(), py::arg("set") = std::map<std::string, double>{},
           py::arg("threads") = 0,
           ("Global sensitivity indices of every objective to every design parameter (method "
            "'mdrm' or 'sobol', default the model's study.sensitivity), the inputs about the "
            "scenario's design as torsion-gsa takes them: {'method', 'parameters', "
            "'objectives', 'total' and 'first' (objectives × parameters), bootstrap intervals "
            "for Sobol, 'evaluations', 'warnings'}. Keywords over the model's "
            "study.sensitivity:" +
            OptionKeywordsDoc<SensitivityOptions>())
               .c_str())
      .def("fit", &Fit, py::arg("data") = std::vector<std::string>{}, py::kw_only(),
           py::arg("parameters") = py::none(), py::arg("scenario") = py::none(),
           py::arg("set") = std::map<std::string, double>{}, py::arg("loss") = py::none(),
           py::arg("time_rpm") = py::none(), py::arg("threads") = 0,
           ("Fits design parameters to measured order responses as torsion-fit does: `data` "
            "one or more CSV files (speed_rpm, signal, order, amplitude[, phase][, sigma]; "
            "default the model's study.fit.data), `parameters` design parameter names "
            "(default study.fit.parameters), `loss` 'none', 'huber:δ' or 'cauchy:δ'; with "
            "`time_rpm` the data are one time history at that speed (time_s, SIGNAL, …), "
            "fitted against the model's from rest, coupling laws included. Returns "
            "what fit.json holds: {'estimates', 'standard_errors', 'intervals', 'correlation', "
            "'unidentified', 'cost', 'residual_rms', 'starts', …}. Keywords over the model's "
            "study.fit:" +
            OptionKeywordsDoc<FitOptions>())
               .c_str());
}

}  // namespace

PYBIND11_MODULE(_torsion, m) {
  m.doc() = "libtorsion: torsional-vibration simulation and optimization of drivetrains.";
  static py::exception<ModelError> model_error(m, "ModelError", PyExc_ValueError);
  static py::exception<UsageError> usage_error(m, "UsageError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      model_error(e.what());
    } catch (const UsageError& e) {
      usage_error(e.what());
    }
  });

  BindEvaluator(m);
  BindModel(m);
  m.def(
      "load",
      [](const std::string& path, const std::map<std::string, double>& set) {
        PyModel pm{LoadModel(path), set};
        pm.AnalysisFor({});  // checks `set` now, so a bad override fails at load()
        return pm;
      },
      py::arg("path"), py::arg("set") = std::map<std::string, double>{},
      "Loads a model file (YAML). Errors raise torsion.ModelError 'file:line:col: key: "
      "message'. `set` ({name: value}) overrides parameters for everything made from it.");
}

}  // namespace torsion::python
