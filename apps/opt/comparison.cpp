#include "comparison.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app_support.hpp"
#include "study_outputs.hpp"

namespace torsion::opt {
namespace {

namespace fs = std::filesystem;
using app::FormatNumber;

// The minimum-F1 design of each model, like the paper's Tables 1–2: table.csv and table.md.
void WriteTable(const std::vector<StudyResult>& results, const std::string& dir) {
  std::vector<std::string> names;  // union of design parameter names, first-seen order
  for (const auto& r : results)
    for (const auto& n : r.design_names)
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  std::ostringstream csv, md;
  csv << "concept";
  md << "| concept |";
  for (const auto& n : names) csv << "," << n, md << " " << n << " |";
  csv << ",F1,J\n";
  md << " F̃1 | J = ΣJ [kg·m²] |\n|---|";
  for (std::size_t i = 0; i < names.size() + 2; ++i) md << "---|";
  md << "\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    const auto& best = r.front[r.best_f1];
    csv << r.model->name();
    md << "| " << r.model->name() << " |";
    double inertia = 0;
    for (const auto& n : names) {
      const auto it = std::find(r.design_names.begin(), r.design_names.end(), n);
      if (it == r.design_names.end()) {
        csv << ",";
        md << " – |";
        continue;
      }
      const double v = best.x[it - r.design_names.begin()];
      if (n.rfind("J_", 0) == 0) inertia += v;
      csv << "," << FormatNumber(v);
      std::ostringstream cell;
      cell << std::setprecision(v < 10 ? 3 : 5) << v;
      md << " " << cell.str() << " |";
    }
    const double f1 = best.f[r.search_objectives[0]];
    csv << "," << FormatNumber(f1) << "," << FormatNumber(inertia) << "\n";
    md << " " << std::fixed << std::setprecision(1) << f1 << " | " << std::setprecision(2)
       << inertia << " |\n"
       << std::defaultfloat;
  }
  app::WriteFileAtomic(dir + "/table.csv", csv.str());
  app::WriteFileAtomic(dir + "/table.md", md.str());
}

// All fronts in one plot (Figure 3).
void WriteFrontsPlot(const std::vector<StudyResult>& results, const std::string& dir,
                     const std::string& scenario) {
  std::ostringstream plot;
  const StudyResult& first = results.front();
  plot << "set title 'Pareto fronts, scenario " << app::ScenarioLabel(scenario) << "' noenhanced\n"
       << "set xlabel '" << first.objective_names[first.search_objectives[0]]
       << "' noenhanced\nset ylabel '" << first.objective_names[first.search_objectives[1]]
       << "' noenhanced\n";
  double lowest = INFINITY;
  for (const auto& r : results)
    lowest = std::min(lowest, r.front[r.best_f1].f[r.search_objectives[0]]);
  plot << "set xrange [" << 0.95 * lowest << ":" << 2.5 * lowest << "]\nplot ";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    const std::string file = fs::relative(fs::path(r.plan->dir) / "pareto.csv", dir).string();
    const int c1 = static_cast<int>(r.design_names.size()) + r.search_objectives[0] + 1;
    const int c2 = static_cast<int>(r.design_names.size()) + r.search_objectives[1] + 1;
    plot << (k ? ", " : "") << "'" << file << "' using " << c1 << ":" << c2
         << " skip 1 with linespoints pt 7 ps 0.5 lw 2" << PlotColour(*r.model) << " title '"
         << r.model->name() << "' noenhanced";
  }
  plot << "\n";

  app::RenderPlot(dir, "fronts", plot.str());
}

// Figures 4–6 for all models: std of T_g against speed and its time history, the best designs
// against the baseline.
void WriteSweepsAndTimes(const std::vector<StudyResult>& results, const std::string& dir,
                         const std::string& scenario) {
  std::ostringstream sweep, time;
  sweep << "speed_rpm,baseline";
  time << "time_s,baseline";
  for (const auto& r : results) sweep << "," << r.model->name(), time << "," << r.model->name();
  sweep << "\n";
  time << "\n";
  const auto& first = results.front();
  for (std::size_t i = 0; i < first.sweep_speeds.size(); ++i) {
    sweep << FormatNumber(first.sweep_speeds[i]) << ","
          << (first.baseline_sweep.empty() ? "" : FormatNumber(first.baseline_sweep[i]));
    for (const auto& r : results)
      sweep << "," << (i < r.best_sweep.size() ? FormatNumber(r.best_sweep[i]) : "");
    sweep << "\n";
  }
  for (std::size_t i = 0; i < first.best_time.size(); ++i) {
    time << FormatNumber(i * kTimeStep) << ","
         << (first.baseline_time.empty() ? "" : FormatNumber(first.baseline_time[i]));
    for (const auto& r : results)
      time << "," << (i < r.best_time.size() ? FormatNumber(r.best_time[i]) : "");
    time << "\n";
  }
  app::WriteFileAtomic(dir + "/sweep.csv", sweep.str());
  app::WriteFileAtomic(dir + "/time.csv", time.str());
  // The first model's signal, speeds and grid, as each study's own Figures 4–6 take them.
  const Model& model = *first.model;
  const auto& objective = model.objectives()[first.search_objectives[0]];
  const std::string signal =
      objective.kind->on_signal() ? model.signal_names()[objective.signal] : "the signal";
  const std::string label = app::ScenarioLabel(scenario);
  auto range = [](double from, double to) {
    return "[" + FormatNumber(from) + ":" + FormatNumber(to) + "]";
  };
  const std::string wide = first.sweep_speeds.empty()
                               ? range(model.speeds().from_rpm, model.speeds().to_rpm)
                               : range(first.sweep_speeds.front(), first.sweep_speeds.back());
  for (const auto& [name, xrange] : std::vector<std::pair<std::string, std::string>>{
           {"sweep", wide},
           {"sweep_zoom", range(model.speeds().from_rpm, model.speeds().to_rpm)}}) {
    std::ostringstream p;
    p << "set title 'std of " << signal << ", best F1 designs, scenario " << label
      << (name == "sweep" ? "" : " (the model speed range)") << "' noenhanced\n"
      << "set xlabel 'engine speed [rpm]'\nset ylabel 'std of torque [N·m]'\nset xrange " << xrange
      << "\n"
      << (name == "sweep" ? "set logscale y\n" : "")
      << "plot 'sweep.csv' using 1:2 skip 1 with lines lw 2 dt 2 lc rgb 'black' title '"
      << first.baseline_name << "' noenhanced";
    for (std::size_t k = 0; k < results.size(); ++k)
      p << ", 'sweep.csv' using 1:" << k + 3 << " skip 1 with lines lw 2"
        << PlotColour(*results[k].model) << " title '" << results[k].model->name()
        << "' noenhanced";
    p << "\n";
    app::RenderPlot(dir, name, p.str());
  }
  std::ostringstream tp;
  tp << "set title '" << signal << " from rest, best F1 designs, scenario " << label
     << "' noenhanced\nset xlabel 'time [s]'\nset ylabel 'torque [N·m]'\n"
     << "plot 'time.csv' using 1:2 skip 1 with lines lw 1 dt 2 lc rgb 'black' title '"
     << first.baseline_name << "' noenhanced";
  for (std::size_t k = 0; k < results.size(); ++k)
    tp << ", 'time.csv' using 1:" << k + 3 << " skip 1 with lines lw 1.2"
       << PlotColour(*results[k].model) << " title '" << results[k].model->name() << "' noenhanced";
  tp << "\n";
  app::RenderPlot(dir, "time", tp.str());
}

}  // namespace

void WriteComparison(const std::vector<StudyResult>& results, const std::string& dir,
                     const std::string& scenario) {
  WriteSweepsAndTimes(results, dir, scenario);
  WriteTable(results, dir);
  WriteFrontsPlot(results, dir, scenario);
  std::cerr << "comparison of " << results.size() << " models, scenario " << scenario << " → "
            << dir << "\n";
}

}  // namespace torsion::opt
