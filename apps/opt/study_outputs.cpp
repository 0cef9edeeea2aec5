#include "study_outputs.hpp"

#include <iostream>
#include <sstream>

#include "app_support.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/integrator.hpp"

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
  plot << "set title '" << r.model->name() << ", scenario " << r.scenario
       << ": Pareto front (Figure 3)' noenhanced\n"
       << "set xlabel '" << r.objective_names[r.search_objectives[0]] << "'\nset ylabel '"
       << r.objective_names[r.search_objectives[1]] << "'\n";
  const int c1 = static_cast<int>(r.design_names.size()) + r.search_objectives[0] + 1;
  const int c2 = static_cast<int>(r.design_names.size()) + r.search_objectives[1] + 1;
  const int refined = static_cast<int>(r.design_names.size() + r.objective_names.size()) + 1;
  plot << "plot 'pareto.csv' using " << c1 << ":" << c2 << " skip 1 with linespoints pt 7 ps 0.6"
       << PlotColour(*r.model) << " title 'front', "
       << "'pareto.csv' using " << c1 << ":($" << refined << " > 0 ? $" << c2
       << " : 1/0) skip 1 with points pt 6 ps 1.2 lc rgb '#9467bd' title 'refined by Ceres'\n";
  app::RenderPlot(r.plan->dir, "front", plot.str());
}

// std of the first search objective's signal (T_g) against speed, best design and baseline,
// over 50–2000 rpm (Figure 4; Figure 5 zooms to the model's grid), and its time history from
// rest at `time_rpm` (Figure 6).
void WriteSweepAndTime(StudyResult& r, double time_rpm) {
  const Model& model = *r.model;
  const auto& objective = model.objectives()[r.search_objectives[0]];
  if (objective.kind != ObjectiveSpec::Kind::kStdIntegral) return;
  const std::string& dir = r.plan->dir;
  const std::string signal = model.signal_names()[objective.signal];
  const Model& baseline = *r.plan->baseline;
  const int baseline_signal = baseline.FindSignal(signal);
  const std::vector<double> base_params =
      baseline_signal >= 0 ? baseline.ScenarioParameters(r.plan->scenario) : std::vector<double>{};
  const SpeedGrid wide{50, 2000, 391};
  auto sweep = [&](const Model& m, const std::vector<double>& params,
                   const std::vector<double>& design, int s) {
    const Evaluator e(std::shared_ptr<const Model>(&m, [](const Model*) {}), params, m.protocol(),
                      wide);
    return e.Sweep(design.data(), {s})[0];
  };
  const auto best = sweep(model, r.parameters, r.front[r.best_f1].x, objective.signal);
  std::vector<SignalStats> base;
  if (baseline_signal >= 0)
    base = sweep(baseline, base_params, baseline.design_space().nominal, baseline_signal);
  std::ostringstream csv;
  csv << "speed_rpm,best_std" << (base.empty() ? "" : ",baseline_std") << "\n";
  const auto speeds = wide.Speeds();
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    csv << FormatNumber(speeds[i]) << "," << FormatNumber(best[i].std);
    if (!base.empty()) csv << "," << FormatNumber(base[i].std);
    csv << "\n";
  }
  app::WriteFileAtomic(dir + "/sweep.csv", csv.str());
  const std::string base_title = baseline.name() + " nominal";
  for (const auto& [name, range] : std::vector<std::pair<std::string, std::string>>{
           {"sweep", "[50:2000]"}, {"sweep_zoom", "[600:2000]"}}) {
    std::ostringstream plot;
    plot << "set title '" << model.name() << ", scenario " << r.scenario << ": std of " << signal
         << " (Figure " << (name == "sweep" ? 4 : 5) << ")' noenhanced\n"
         << "set xlabel 'engine speed [rpm]'\nset ylabel 'std of torque [N·m]'\n"
         << "set xrange " << range << "\n"
         << (name == "sweep" ? "set logscale y\n" : "")
         << "plot 'sweep.csv' using 1:2 skip 1 with lines lw 2 lc rgb '#d62728' title '"
         << model.name() << " best F1' noenhanced";
    if (!base.empty())
      plot << ", 'sweep.csv' using 1:3 skip 1 with lines lw 2 dt 2 lc rgb 'black' title '"
           << base_title << "' noenhanced";
    plot << "\n";
    app::RenderPlot(dir, name, plot.str());
  }

  const double end = model.protocol().start_s + model.protocol().duration_s;
  auto history = [&](const Model& m, const std::vector<double>& params,
                     const std::vector<double>& design, int s) {
    std::vector<double> p = params;
    std::copy(design.begin(), design.end(), p.begin());
    return SimulateTimeHistory(m.Assemble(p.data(), {s}), time_rpm, std::min(end, 2.0), kTimeStep)
        .outputs[0];
  };
  const auto best_t = history(model, r.parameters, r.front[r.best_f1].x, objective.signal);
  std::vector<double> base_t;
  if (baseline_signal >= 0)
    base_t = history(baseline, base_params, baseline.design_space().nominal, baseline_signal);
  std::ostringstream tcsv;
  tcsv << "time_s,best" << (base_t.empty() ? "" : ",baseline") << "\n";
  for (std::size_t i = 0; i < best_t.size(); ++i) {
    tcsv << FormatNumber(i * kTimeStep) << "," << FormatNumber(best_t[i]);
    if (!base_t.empty()) tcsv << "," << FormatNumber(base_t[i]);
    tcsv << "\n";
  }
  app::WriteFileAtomic(dir + "/time.csv", tcsv.str());
  r.sweep_speeds = speeds;
  r.baseline_name = base_title;
  for (const auto& v : best) r.best_sweep.push_back(v.std);
  for (const auto& v : base) r.baseline_sweep.push_back(v.std);
  r.best_time = best_t;
  r.baseline_time = base_t;
  std::ostringstream plot;
  plot << "set title '" << model.name() << ", scenario " << r.scenario << ": " << signal << " at "
       << time_rpm << " rpm from rest (Figure 6)' noenhanced\n"
       << "set xlabel 'time [s]'\nset ylabel 'torque [N·m]'\n";
  if (!base_t.empty())
    plot << "plot 'time.csv' using 1:3 skip 1 with lines lw 1 dt 2 lc rgb 'black' title '"
         << base_title
         << "' noenhanced, 'time.csv' using 1:2 skip 1 with lines lw 1.5 lc rgb '#d62728' title '"
         << model.name() << " best F1' noenhanced\n";
  else
    plot << "plot 'time.csv' using 1:2 skip 1 with lines lw 1.5 title 'best F1'\n";
  app::RenderPlot(dir, "time", plot.str());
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
  s["settings"] = {{"method", study.pareto.method},
                   {"objectives", study.pareto.objectives},
                   {"population", options.population},
                   {"generations", options.generations},
                   {"pareto_fraction", options.pareto_fraction},
                   {"elite_count", options.elite_count},
                   {"seed", options.seed},
                   {"threads", options.threads},
                   {"crossover_probability", options.crossover_probability},
                   {"crossover_eta", options.crossover_eta},
                   {"mutation_eta", options.mutation_eta},
                   {"refine", plan.refine ? study.refine.method : "none"},
                   {"hypervolume_reference", options.reference}};
  const double total_s = r.Seconds();
  s["timings_s"] = {{"search", r.search_s}, {"refine", r.refine_s}, {"total", total_s}};
  s["evaluations"] = {
      {"search", r.search.evaluations},
      {"refine", r.refinement.evaluations},
      {"failed", r.search.failed_evaluations},
      {"per_second", (r.search.evaluations + r.refinement.evaluations) / std::max(total_s, 1e-9)}};
  s["fingerprint"] = plan.fingerprint;
  s["hypervolume_per_generation"] = r.search.hypervolume;
  s["hypervolume"] = {{"search", r.hypervolume_search}, {"refined", r.hypervolume_refined}};
  s["front_size"] = r.front.size();
  s["refined_points"] = r.refinement.improved;
  s["best"] = BestPerObjective(r);
  s["partial"] = r.search.interrupted;
  s["generations_done"] = r.search.generations_done;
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
  if (!r.front.empty() && !r.search.interrupted) WriteSweepAndTime(r, options.time_rpm);
  WriteSummary(r);
  if (!options.quiet && !r.front.empty())
    std::cerr << r.model->name() << " " << r.scenario << ": " << r.front.size() << " points, best "
              << r.objective_names[r.search_objectives[0]] << " "
              << r.front[r.best_f1].f[r.search_objectives[0]] << ", " << r.Seconds() << " s → "
              << r.plan->dir << "\n";
}

}  // namespace torsion::opt
