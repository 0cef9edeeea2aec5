#include "fit_record.hpp"

#include <cmath>

#include "app_support.hpp"
#include "torsion/enum_names.hpp"

namespace torsion::fit {

namespace {

using Json = nlohmann::ordered_json;

Json ByName(const std::vector<std::string>& names, const std::vector<double>& values) {
  Json out = Json::object();
  for (std::size_t j = 0; j < names.size() && j < values.size(); ++j) out[names[j]] = values[j];
  return out;
}

}  // namespace

Json FitJson(const FitRun& run) {
  const FitResult& r = run.result;
  const Analysis& setup = *run.setup;
  Json out;
  out["model"] = setup.model->name();
  out["model_file"] = setup.model->spec().file;
  out["scenario"] = app::ScenarioLabel(setup.scenario);
  out["data"] = run.data_files;
  if (run.time_rpm) {
    out["kind"] = "time_history";
    out["speed_rpm"] = *run.time_rpm;
    out["points"] = run.time_data.time_s.size();
  } else {
    out["kind"] = "order_responses";
    out["points"] = run.points.size();
  }
  out["residuals"] = r.residuals;
  out["parameters"] = r.names;
  out["estimates"] = ByName(r.names, r.estimates);
  if (r.standard_errors.empty()) {
    out["standard_errors"] = nullptr;
    out["intervals"] = nullptr;
    out["correlation"] = nullptr;
  } else {
    out["standard_errors"] = ByName(r.names, r.standard_errors);
    Json intervals = Json::object();
    for (std::size_t j = 0; j < r.names.size(); ++j)
      intervals[r.names[j]] = {r.intervals[j][0], r.intervals[j][1]};
    out["intervals"] = intervals;
    out["correlation"] = r.correlation;
  }
  out["confidence"] = 0.95;
  out["sigma_given"] = r.sigma_given;
  out["residual_scale"] = r.residual_scale;
  out["condition"] = std::isfinite(r.condition) ? Json(r.condition) : Json(nullptr);
  if (r.unidentified.empty()) {
    out["unidentified"] = nullptr;
  } else {
    out["unidentified"] = {{"message", r.unidentified},
                           {"direction", ByName(r.names, r.direction)}};
  }
  std::vector<std::string> at_bound;
  for (std::size_t j = 0; j < r.names.size(); ++j)
    if (r.at_bound[j]) at_bound.push_back(r.names[j]);
  out["at_bound"] = at_bound;
  out["aperiodic_rpm"] = r.aperiodic_rpm;
  out["initial"] = ByName(r.names, r.initial);
  Json bounds = Json::object();
  for (std::size_t j = 0; j < r.names.size(); ++j) bounds[r.names[j]] = {r.lower[j], r.upper[j]};
  out["bounds"] = bounds;
  out["cost"] = r.cost;
  out["residual_rms"] = r.residual_rms;
  out["iterations"] = r.starts[r.best_start].iterations;
  out["converged"] = r.converged;
  out["loss"] = run.options.loss == FitOptions::Loss::kNone
                    ? Json("none")
                    : Json{{ToString(run.options.loss), run.options.loss_scale}};
  out["jacobian"] = r.exact_jacobian ? "exact" : "differences";
  out["best_start"] = r.best_start;
  Json starts = Json::array();
  for (const FitStart& s : r.starts)
    starts.push_back({{"from", ByName(r.names, s.from)},
                      {"to", ByName(r.names, s.to)},
                      {"cost", std::isfinite(s.cost) ? Json(s.cost) : Json(nullptr)},
                      {"iterations", s.iterations},
                      {"converged", s.converged},
                      {"termination", s.termination}});
  out["starts"] = starts;
  return out;
}

}  // namespace torsion::fit
