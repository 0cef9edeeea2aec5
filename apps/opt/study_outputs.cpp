#include "study_outputs.hpp"

#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>

#include "app_support.hpp"
#include "mpi_session.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/time_history.hpp"

namespace torsion::opt {
namespace {

using app::FormatNumber;

std::string Csv(const StudyResult& r) {
  std::ostringstream csv;
  for (const auto& n : r.design_names) csv << n << ",";
  for (const auto& n : r.objective_names) csv << n << ",";
  csv << "refined\n";
  for (const auto& p : r.front) {
    for (double x : p.x) csv << FormatNumber(x) << ",";
    for (double f : p.f) csv << FormatNumber(f) << ",";
    csv << (p.refined ? 1 : 0) << "\n";
  }
  return csv.str();
}

void WriteFrontPlot(const StudyResult& r) {
  std::ostringstream plot;
  plot << "set title '" << r.model->name() << ", scenario " << app::ScenarioLabel(r.scenario)
       << ": Pareto front' noenhanced\n"
       << "set xlabel '" << r.objective_names[r.search_objectives[0]] << "'\nset ylabel '"
       << r.objective_names[r.search_objectives[1]] << "'\n";
  const int c1 = static_cast<int>(r.design_names.size()) + r.search_objectives[0] + 1;
  const int c2 = static_cast<int>(r.design_names.size()) + r.search_objectives[1] + 1;
  const int refined = static_cast<int>(r.design_names.size() + r.objective_names.size()) + 1;
  plot << "plot 'pareto.csv' using " << c1 << ":" << c2 << " skip 1 with linespoints pt 7 ps 0.6"
       << PlotColour(*r.model) << " title 'front'";
  // The refined points ringed, where there are any (a legend entry for none would mislead).
  if (std::any_of(r.front.begin(), r.front.end(), [](const auto& p) { return p.refined; }))
    plot << ", 'pareto.csv' using " << c1 << ":($" << refined << " > 0 ? $" << c2
         << " : 1/0) skip 1 with points pt 6 ps 1.2 lc rgb '#9467bd' title 'refined'";
  plot << "\n";
  app::RenderPlot(r.plan->dir, "front", plot.str());
}

// One curve of Figures 4–6: a signal of a model at one full parameter vector.
struct Curve {
  const Model* model;
  std::vector<double> parameters;
  int signal;

  std::vector<double> StdOverSpeed(const SpeedGrid& grid) const {
    const Evaluator e(std::shared_ptr<const Model>(model, [](const Model*) {}), parameters,
                      model->protocol(), grid);
    const auto sweep = e.Sweep(parameters.data(), {signal});
    std::vector<double> std;
    for (const auto& stats : sweep[0]) std.push_back(stats.std);
    return std;
  }
  // As torsion-sim --time gives it (coupling laws by CVODES with their events), of the same
  // outputs: the same numbers.
  std::vector<double> History(double rpm, double end_s) const {
    std::vector<int> signals = app::TimeHistorySignals(*model);
    auto at = std::find(signals.begin(), signals.end(), signal);
    if (at == signals.end()) at = signals.insert(signals.end(), signal);
    return SimulateAnyNetwork(model->Assemble(parameters.data(), signals), rpm, end_s, kTimeStep,
                              app::kTimeHistoryTolerance)
        .outputs[at - signals.begin()];
  }
};

// x, best[, baseline] per row.
std::string CurvesCsv(const std::string& header, const std::vector<double>& x,
                      const std::vector<double>& best, const std::vector<double>& baseline) {
  std::ostringstream csv;
  csv << header << "\n";
  for (std::size_t i = 0; i < x.size(); ++i) {
    csv << FormatNumber(x[i]) << "," << FormatNumber(best[i]);
    if (!baseline.empty()) csv << "," << FormatNumber(baseline[i]);
    csv << "\n";
  }
  return csv.str();
}

// Figures 4–5: std of the signal against speed over the curves' grid (log scale; the paper's
// 50–2000 rpm for its 600–2000), and over the model's range.
void WriteSweepFiles(const StudyResult& r, const std::string& signal) {
  const std::string& dir = r.plan->dir;
  const bool base = !r.baseline_sweep.empty();
  app::WriteFileAtomic(dir + "/sweep.csv",
                       CurvesCsv(base ? "speed_rpm,best_std,baseline_std" : "speed_rpm,best_std",
                                 r.sweep_speeds, r.best_sweep, r.baseline_sweep));
  const SpeedGrid& grid = r.model->speeds();
  auto range = [](double from, double to) {
    return "[" + FormatNumber(from) + ":" + FormatNumber(to) + "]";
  };
  for (const auto& [name, xrange] : std::vector<std::pair<std::string, std::string>>{
           {"sweep", range(r.sweep_speeds.front(), r.sweep_speeds.back())},
           {"sweep_zoom", range(grid.from_rpm, grid.to_rpm)}}) {
    std::ostringstream plot;
    plot << "set title '" << r.model->name() << ", scenario " << app::ScenarioLabel(r.scenario)
         << ": std of " << signal << (name == "sweep" ? "" : " (the model speed range)")
         << "' noenhanced\n"
         << "set xlabel 'engine speed [rpm]'\nset ylabel 'std of torque [N·m]'\n"
         << "set xrange " << xrange << "\n"
         << (name == "sweep" ? "set logscale y\n" : "")
         << "plot 'sweep.csv' using 1:2 skip 1 with lines lw 2 lc rgb '#d62728' title '"
         << r.model->name() << " best F1' noenhanced";
    if (base)
      plot << ", 'sweep.csv' using 1:3 skip 1 with lines lw 2 dt 2 lc rgb 'black' title '"
           << r.baseline_name << "' noenhanced";
    plot << "\n";
    app::RenderPlot(dir, name, plot.str());
  }
}

// Figure 6: the signal against time from rest at one speed.
void WriteTimeFiles(const StudyResult& r, const std::string& signal, double time_rpm) {
  const std::string& dir = r.plan->dir;
  const bool base = !r.baseline_time.empty();
  std::vector<double> time(r.best_time.size());
  for (std::size_t i = 0; i < time.size(); ++i) time[i] = i * kTimeStep;
  app::WriteFileAtomic(dir + "/time.csv", CurvesCsv(base ? "time_s,best,baseline" : "time_s,best",
                                                    time, r.best_time, r.baseline_time));
  std::ostringstream plot;
  plot << "set title '" << r.model->name() << ", scenario " << app::ScenarioLabel(r.scenario)
       << ": " << signal << " at " << time_rpm << " rpm from rest' noenhanced\n"
       << "set xlabel 'time [s]'\nset ylabel 'torque [N·m]'\n";
  if (base)
    plot << "plot 'time.csv' using 1:3 skip 1 with lines lw 1 dt 2 lc rgb 'black' title '"
         << r.baseline_name
         << "' noenhanced, 'time.csv' using 1:2 skip 1 with lines lw 1.5 lc rgb '#d62728' title '"
         << r.model->name() << " best F1' noenhanced\n";
  else
    plot << "plot 'time.csv' using 1:2 skip 1 with lines lw 1.5 title 'best F1'\n";
  app::RenderPlot(dir, "time", plot.str());
}

// Figures 4–6 of the first search objective's signal (T_g): the best-F1 design against the
// nominal design of the baseline model, kept in `r` for the comparison.
void WriteSweepAndTime(StudyResult& r, double time_rpm) {
  const Model& model = *r.model;
  const auto& objective = model.objectives()[r.search_objectives[0]];
  if (!objective.kind->on_signal()) return;
  const std::string signal = model.signal_names()[objective.signal];
  std::vector<double> best_parameters = r.parameters;
  const auto& best_design = r.front[r.best_f1].x;
  std::copy(best_design.begin(), best_design.end(), best_parameters.begin());
  const Curve best{&model, best_parameters, objective.signal};
  const Model& baseline = *r.plan->baseline;
  const int baseline_signal = baseline.FindSignal(signal);
  std::optional<Curve> base;
  if (baseline_signal >= 0)
    base = Curve{&baseline, baseline.ScenarioParameters(r.plan->scenario), baseline_signal};

  // A linear model's curves from a twelfth of its lowest speed (closed form: microseconds a
  // speed); with coupling laws each speed is an orbit to shoot, so its own grid (not 391 speeds
  // that would cost more than the search).
  const SpeedGrid wide = model.physics() == NetworkPhysics::kLinear
                             ? SpeedGrid{model.speeds().from_rpm / 12, model.speeds().to_rpm, 391}
                             : model.speeds();
  const double end = std::min(model.protocol().start_s + model.protocol().duration_s, 2.0);
  r.sweep_speeds = wide.Speeds();
  r.best_sweep = best.StdOverSpeed(wide);
  r.best_time = best.History(time_rpm, end);
  if (base) {
    r.baseline_sweep = base->StdOverSpeed(wide);
    r.baseline_time = base->History(time_rpm, end);
  }
  r.baseline_name = baseline.name() + " nominal";
  WriteSweepFiles(r, signal);
  WriteTimeFiles(r, signal, time_rpm);
}

// The first-order optimality residuals of the refined front points (ParetoPoint::optimality):
// how many, their median and their largest.
Json OptimalityReport(const std::vector<ParetoPoint>& front) {
  std::vector<double> values;
  for (const auto& p : front)
    if (p.refined && std::isfinite(p.optimality)) values.push_back(p.optimality);
  if (values.empty()) return {{"points", 0}};
  std::sort(values.begin(), values.end());
  return {{"points", values.size()}, {"median", values[values.size() / 2]}, {"max", values.back()}};
}

// The lowest value of each objective on the front: its design and all its objectives.
Json BestPerObjective(const StudyResult& r) {
  Json best = Json::object();
  const auto& front = r.front;
  const int m = static_cast<int>(r.objective_names.size());
  for (int k = 0; k < m && !front.empty(); ++k) {
    std::size_t b = 0;
    for (std::size_t i = 0; i < front.size(); ++i)
      if (front[i].f[k] < front[b].f[k]) b = i;
    Json design, objectives;
    for (std::size_t j = 0; j < r.design_names.size(); ++j)
      design[r.design_names[j]] = front[b].x[j];
    for (int j = 0; j < m; ++j) objectives[r.objective_names[j]] = front[b].f[j];
    best[r.objective_names[k]] = {
        {"design", design}, {"objectives", objectives}, {"refined", front[b].refined}};
  }
  return best;
}

void WriteSummary(const StudyResult& r) {
  const Model& model = *r.model;
  const PlannedStudy& plan = *r.plan;
  const ParetoOptions& options = plan.options;
  const auto& study = model.spec().study;
  Json s;
  s["model"] = model.name();
  s["model_file"] = r.model_path;
  s["scenario"] = r.scenario;
  s["protocol"] = ToString(model.protocol().kind);
  s["window_s"] = {model.protocol().start_s,
                   model.protocol().start_s + model.protocol().duration_s};
  s["speeds"] = {model.speeds().from_rpm, model.speeds().to_rpm, model.speeds().points};
  if (plan.fingerprint.contains("overrides")) s["overrides"] = plan.fingerprint["overrides"];
  s["settings"] = {{"method", study.pareto.method}, {"objectives", study.pareto.objectives}};
  s["settings"].update(SearchSettingsJson(options));
  s["settings"].update(Json{{"threads", options.threads},
                            {"refine", plan.refine ? study.refine.method : "none"},
                            {"hypervolume_reference", options.reference}});
  const double total_s = r.Seconds();
  s["timings_s"] = {{"search", r.search_s}, {"refine", r.refine_s}, {"total", total_s}};
  s["evaluations"] = {
      {"search", r.search.evaluations},
      {"refine", r.refinement.evaluations},
      {"refine_jacobians", r.refinement.jacobians},
      {"failed", r.search.failed_evaluations},
      {"per_second", (r.search.evaluations + r.refinement.evaluations) / std::max(total_s, 1e-9)}};
  s["fingerprint"] = plan.fingerprint;
  s["hypervolume_per_generation"] = r.search.hypervolume;
  s["hypervolume"] = {{"search", r.hypervolume_search}, {"refined", r.hypervolume_refined}};
  s["front_size"] = r.front.size();
  s["refined_points"] = r.refinement.improved;
  s["added_points"] = r.refinement.added;
  s["refined_optimality"] = OptimalityReport(r.front);
  s["best"] = BestPerObjective(r);
  s["partial"] = r.interrupted;
  s["generations_done"] = r.search.generations_done;
  if (const Json processes = app::ProcessReport(options.ranks, r.processes_at_start);
      !processes.is_null())
    s["processes"] = processes;
  app::WriteFileAtomic(plan.dir + "/summary.json", s.dump(2) + "\n");
}

}  // namespace

std::string PlotColour(const Model& model) {
  const std::string& colour = model.spec().study.report.colour;
  return colour.empty() ? "" : " lc rgb '" + colour + "'";
}

void WriteStudyOutputs(StudyResult& r, const OptOptions& options) {
  app::WriteFileAtomic(r.plan->dir + "/pareto.csv", Csv(r));
  WriteFrontPlot(r);
  if (!r.front.empty() && !r.interrupted) WriteSweepAndTime(r, options.time_rpm);
  WriteSummary(r);
  if (!options.quiet && !r.front.empty())
    std::cerr << r.model->name() << " " << app::ScenarioLabel(r.scenario) << ": " << r.front.size()
              << " points, best " << r.objective_names[r.search_objectives[0]] << " "
              << r.front[r.best_f1].f[r.search_objectives[0]] << ", " << r.Seconds() << " s → "
              << r.plan->dir << "\n";
}

}  // namespace torsion::opt
