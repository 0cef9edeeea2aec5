// torsion-opt: the model's weight–vibration Pareto study (paper Problem WV-PO, eq. 16) for each
// scenario — NSGA-II search, Ceres refinement of the front — with results, plots and, for
// several models at once, a comparison like the paper's Figure 3 and Tables 1–2.
// Command-line contract: ../shared/DESIGN.md and README.md ("torsion-opt").
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "app_support.hpp"
#include "register_plugins.hpp"
#include "torsion/hypervolume.hpp"
#include "torsion/integrator.hpp"

namespace {

namespace fs = std::filesystem;
using namespace torsion;
using app::FormatNumber;
using Json = nlohmann::ordered_json;

struct OptOptions {
  std::vector<std::string> models;
  std::string scenario = "all";
  std::string out;
  long long seed = -1;       // -1: the model's
  int population = 0;        // 0: the model's
  int generations = -1;      // -1: the model's
  int threads = 0;           // 0: all cores
  bool no_refine = false;
  bool quiet = false;
  bool resume = false;
  bool force = false;
  double time_rpm = 1200;    // Figure 6
};

// Set by SIGINT/SIGTERM; the search stops after the current generation.
std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

// FNV-1a of the model file: a checkpoint belongs to exactly one version of it.
std::string FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t hash = 1469598103934665603ull;
  for (char c; in.get(c);) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << hash;
  return out.str();
}

Json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  try {
    return Json::parse(in);
  } catch (const std::exception&) {
    return Json();  // unreadable: treated as a foreign file
  }
}

// One model × scenario study as planned before anything runs.
struct PlannedStudy {
  std::size_t model = 0;
  std::string scenario, dir;
  ParetoOptions options;
  bool refine = true;
  Json fingerprint;               // what must match to reuse a checkpoint or a results folder
  std::optional<ParetoState> resume;
};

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

Json StateToJson(const ParetoState& s) {
  return Json{{"generation", s.generation}, {"evaluations", s.evaluations},
              {"failed_evaluations", s.failed_evaluations}, {"random_state", s.random_state},
              {"hypervolume", s.hypervolume}, {"x", s.x}, {"f", s.f}};
}

// The first top-level key in which two fingerprints differ ("" if none).
std::string Difference(const Json& a, const Json& b) {
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b.at(key) != value) return key;
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) return key;
  return "";
}

// What one model × scenario study produced.
struct StudyResult {
  std::string model, scenario, dir;
  std::vector<std::string> design_names, objective_names;
  std::vector<ParetoPoint> front;  // with every objective of the model in f
  std::vector<int> search_objectives;
  std::vector<double> reference;
  std::shared_ptr<const Model> model_ptr;
  std::vector<double> parameters;
  int best_f1 = 0;                 // index into front of the lowest first search objective
  // Figures 4–6 data of the best design and of the baseline (empty if not computed).
  std::vector<double> sweep_speeds, best_sweep, baseline_sweep, best_time, baseline_time;
  std::string baseline_name;
};

// The paper's colours for its five concepts (Figure 3), others by gnuplot's palette.
std::string Colour(const std::string& model) {
  if (model == "psptsTMF") return " lc rgb '#d62728'";
  if (model == "ptsTMF") return " lc rgb '#2ca02c'";
  if (model == "DMF") return " lc rgb 'black'";
  if (model == "pstsTMF") return " lc rgb '#1f77b4'";
  if (model == "psptTMF") return " lc rgb '#e6b800'";
  return "";
}

// 2-D hypervolume of the front's search objectives (0 for other than two objectives).
double FrontHypervolume(const std::vector<ParetoPoint>& front, const std::vector<double>& ref) {
  if (ref.size() != 2) return 0.0;
  std::vector<double> f;
  for (const auto& p : front) f.insert(f.end(), p.f.begin(), p.f.begin() + 2);
  return Hypervolume2D(f, ref[0], ref[1]);
}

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

// The baseline of Figures 4–6: the nominal DMF beside the model if there is one, else the
// model's own nominal design.
std::shared_ptr<const Model> Baseline(const std::string& model_path) {
  const fs::path dmf = fs::path(model_path).parent_path() / "DMF.yaml";
  if (fs::exists(dmf)) return Model::Load(dmf.string());
  return Model::Load(model_path);
}

// std of T_g (the first search objective's signal) against speed, best design and baseline,
// over 50–2000 rpm (Figure 4); Figure 5 zooms to the model's grid.
void WriteSweepAndTime(StudyResult& r, const std::string& model_path, double time_rpm) {
  const Model& model = *r.model_ptr;
  const auto& objective = model.objectives()[r.search_objectives[0]];
  if (objective.kind != ObjectiveSpec::Kind::kStdIntegral) return;
  const std::string signal = model.signal_names()[objective.signal];
  const auto baseline = Baseline(model_path);
  const int baseline_signal = baseline->FindSignal(signal);
  const SpeedGrid wide{50, 2000, 391};
  auto sweep = [&](const Model& m, std::vector<double> params, const std::vector<double>& design, int s) {
    const Evaluator e(std::shared_ptr<const Model>(&m, [](const Model*) {}), params, m.protocol(), wide);
    return e.Sweep(design.data(), {s})[0];
  };
  const auto best = sweep(model, r.parameters, r.front[r.best_f1].x, objective.signal);
  std::vector<SignalStats> base;
  std::vector<double> base_params;
  if (baseline_signal >= 0) {
    base_params = baseline->ScenarioParameters(r.scenario == "-" ? "" : r.scenario);
    base = sweep(*baseline, base_params, baseline->design_space().nominal, baseline_signal);
  }
  std::ostringstream csv;
  csv << "speed_rpm,best_std" << (base.empty() ? "" : ",baseline_std") << "\n";
  const auto speeds = wide.Speeds();
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    csv << FormatNumber(speeds[i]) << "," << FormatNumber(best[i].std);
    if (!base.empty()) csv << "," << FormatNumber(base[i].std);
    csv << "\n";
  }
  app::WriteFileAtomic(r.dir + "/sweep.csv", csv.str());
  const std::string base_title = baseline->name() + " nominal";
  for (const auto& [name, range] : std::vector<std::pair<std::string, std::string>>{
           {"sweep", "[50:2000]"}, {"sweep_zoom", "[600:2000]"}}) {
    std::ostringstream plot;
    plot << "set title '" << r.model << ", scenario " << r.scenario << ": std of " << signal
         << " (Figure " << (name == "sweep" ? 4 : 5) << ")' noenhanced\n"
         << "set xlabel 'engine speed [rpm]'\nset ylabel 'std of torque [N·m]'\n"
         << "set xrange " << range << "\n" << (name == "sweep" ? "set logscale y\n" : "")
         << "plot 'sweep.csv' using 1:2 skip 1 with lines lw 2 lc rgb '#d62728' title '" << r.model
         << " best F1' noenhanced";
    if (!base.empty())
      plot << ", 'sweep.csv' using 1:3 skip 1 with lines lw 2 dt 2 lc rgb 'black' title '" << base_title
           << "' noenhanced";
    plot << "\n";
    app::RenderPlot(r.dir, name, plot.str());
  }

  // Figure 6: the time history at one speed.
  const double end = model.protocol().start_s + model.protocol().duration_s;
  auto history = [&](const Model& m, const std::vector<double>& params, const std::vector<double>& design, int s) {
    std::vector<double> p = params;
    std::copy(design.begin(), design.end(), p.begin());
    return SimulateTimeHistory(m.Assemble(p.data(), {s}), time_rpm, std::min(end, 2.0), 5e-4).outputs[0];
  };
  const auto best_t = history(model, r.parameters, r.front[r.best_f1].x, objective.signal);
  std::vector<double> base_t;
  if (baseline_signal >= 0) base_t = history(*baseline, base_params, baseline->design_space().nominal, baseline_signal);
  std::ostringstream tcsv;
  tcsv << "time_s,best" << (base_t.empty() ? "" : ",baseline") << "\n";
  for (std::size_t i = 0; i < best_t.size(); ++i) {
    tcsv << FormatNumber(i * 5e-4) << "," << FormatNumber(best_t[i]);
    if (!base_t.empty()) tcsv << "," << FormatNumber(base_t[i]);
    tcsv << "\n";
  }
  app::WriteFileAtomic(r.dir + "/time.csv", tcsv.str());
  r.sweep_speeds = speeds;
  r.baseline_name = base_title;
  for (const auto& v : best) r.best_sweep.push_back(v.std);
  for (const auto& v : base) r.baseline_sweep.push_back(v.std);
  r.best_time = best_t;
  r.baseline_time = base_t;
  std::ostringstream plot;
  plot << "set title '" << r.model << ", scenario " << r.scenario << ": " << signal << " at "
       << time_rpm << " rpm from rest (Figure 6)' noenhanced\n"
       << "set xlabel 'time [s]'\nset ylabel 'torque [N·m]'\n";
  if (!base_t.empty())
    plot << "plot 'time.csv' using 1:3 skip 1 with lines lw 1 dt 2 lc rgb 'black' title '" << base_title
         << "' noenhanced, 'time.csv' using 1:2 skip 1 with lines lw 1.5 lc rgb '#d62728' title '"
         << r.model << " best F1' noenhanced\n";
  else
    plot << "plot 'time.csv' using 1:2 skip 1 with lines lw 1.5 title 'best F1'\n";
  app::RenderPlot(r.dir, "time", plot.str());
}

void WriteFrontPlot(const StudyResult& r) {
  std::ostringstream plot;
  plot << "set title '" << r.model << ", scenario " << r.scenario << ": Pareto front (Figure 3)' noenhanced\n"
       << "set xlabel '" << r.objective_names[r.search_objectives[0]] << "'\nset ylabel '"
       << r.objective_names[r.search_objectives[1]] << "'\n";
  const int c1 = static_cast<int>(r.design_names.size()) + r.search_objectives[0] + 1;
  const int c2 = static_cast<int>(r.design_names.size()) + r.search_objectives[1] + 1;
  const int refined = static_cast<int>(r.design_names.size() + r.objective_names.size()) + 1;
  plot << "plot 'pareto.csv' using " << c1 << ":" << c2 << " skip 1 with linespoints pt 7 ps 0.6" << Colour(r.model) << " title 'front', "
       << "'pareto.csv' using " << c1 << ":($" << refined << " > 0 ? $" << c2
       << " : 1/0) skip 1 with points pt 6 ps 1.2 lc rgb '#9467bd' title 'refined by Ceres'\n";
  app::RenderPlot(r.dir, "front", plot.str());
}

StudyResult RunStudy(const std::string& model_path, const std::shared_ptr<const Model>& model,
                     const PlannedStudy& plan, const OptOptions& o, bool* interrupted) {
  const std::string& scenario = plan.scenario;
  const std::string& dir = plan.dir;
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const auto& study = model->spec().study.pareto;
  StudyResult r;
  r.model = model->name();
  r.scenario = scenario.empty() ? "-" : scenario;
  r.dir = dir;
  r.model_ptr = model;
  r.parameters = model->ScenarioParameters(scenario);
  r.design_names = model->design_space().names;
  for (const auto& obj : model->objectives()) r.objective_names.push_back(obj.name);
  for (const auto& name : study.objectives) r.search_objectives.push_back(model->FindObjective(name));

  const Evaluator evaluator(model, r.parameters, model->protocol(), model->speeds());
  const EvaluatorProblem problem(evaluator, r.search_objectives);
  const ParetoOptions& options = plan.options;
  r.reference = options.reference;

  const std::string label = r.model + " " + r.scenario;
  auto progress = [&](const GenerationReport& g) {
    if (o.quiet) return;
    const double per_gen = g.generation > 0 ? g.seconds / g.generation : 0;
    std::cerr << "\r" << label << ": generation " << g.generation << "/" << options.generations
              << ", " << g.evaluations << " evaluations, hypervolume " << std::setprecision(5)
              << g.hypervolume << ", best " << r.objective_names[r.search_objectives[0]] << " "
              << std::setprecision(5) << g.best_first << ", " << std::setprecision(2) << std::fixed
              << g.seconds << " s, ~" << per_gen * (options.generations - g.generation)
              << " s left   " << std::defaultfloat << std::setprecision(6) << std::flush;
  };
  const auto& plugins = Plugins();
  ParetoHooks hooks;
  hooks.progress = progress;
  hooks.stop = [] { return g_stop.load(); };
  hooks.resume = plan.resume ? &*plan.resume : nullptr;
  hooks.checkpoint = [&](const ParetoState& state) {
    app::WriteFileAtomic(dir + "/checkpoint.json",
                         Json{{"fingerprint", plan.fingerprint}, {"state", StateToJson(state)}}.dump() + "\n");
  };
  if (plan.resume && !o.quiet)
    std::cerr << label << ": resuming after generation " << plan.resume->generation << "\n";
  const ParetoResult search = plugins.MakeParetoSearch(study.method)->Optimize(problem, options, hooks);
  if (!o.quiet) std::cerr << "\n";
  *interrupted = search.interrupted;
  const double search_s = seconds();
  const double hv_search = FrontHypervolume(search.front, options.reference);

  std::vector<ParetoPoint> front = search.front;
  RefineResult refined;
  const bool refine = plan.refine && !search.interrupted;
  if (refine) {
    RefineOptions ro;
    ro.threads = o.threads;
    refined = plugins.MakeRefiner(model->spec().study.refine.method)->Refine(problem, front, ro);
    front = refined.front;
  }
  const double refine_s = seconds() - search_s;
  const double hv_refined = FrontHypervolume(front, options.reference);
  if (!o.quiet && refine)
    std::cerr << label << ": refinement improved " << refined.improved << " of " << search.front.size()
              << " points, hypervolume " << std::setprecision(7) << hv_search << " → " << hv_refined
              << " (+" << std::setprecision(3) << 100 * (hv_refined / hv_search - 1) << "%), "
              << refine_s << " s\n" << std::setprecision(6);

  // Every objective of the model at each front point, for the table and for re-evaluation.
  std::vector<double> designs;
  for (const auto& p : front) designs.insert(designs.end(), p.x.begin(), p.x.end());
  std::vector<double> all;
  evaluator.EvaluateBatch(designs, all, o.threads);
  const int m = evaluator.objective_count();
  for (std::size_t i = 0; i < front.size(); ++i)
    front[i].f.assign(all.begin() + i * m, all.begin() + (i + 1) * m);
  r.front = front;
  for (std::size_t i = 0; i < front.size(); ++i)
    if (front[i].f[r.search_objectives[0]] < front[r.best_f1].f[r.search_objectives[0]]) r.best_f1 = static_cast<int>(i);

  app::WriteFileAtomic(dir + "/pareto.csv", Csv(r));
  WriteFrontPlot(r);
  if (!front.empty() && !search.interrupted) WriteSweepAndTime(r, model_path, o.time_rpm);

  Json s;
  s["model"] = r.model;
  s["model_file"] = model_path;
  s["scenario"] = r.scenario;
  s["protocol"] = model->protocol().kind == ProtocolSpec::Kind::kSteady ? "steady" : "transient";
  s["window_s"] = {model->protocol().start_s, model->protocol().start_s + model->protocol().duration_s};
  s["speeds"] = {model->speeds().from_rpm, model->speeds().to_rpm, model->speeds().points};
  s["settings"] = {{"method", study.method}, {"objectives", study.objectives},
                   {"population", options.population}, {"generations", options.generations},
                   {"pareto_fraction", options.pareto_fraction}, {"elite_count", options.elite_count},
                   {"seed", options.seed}, {"threads", options.threads},
                   {"crossover_probability", options.crossover_probability},
                   {"crossover_eta", options.crossover_eta}, {"mutation_eta", options.mutation_eta},
                   {"refine", plan.refine ? model->spec().study.refine.method : "none"},
                   {"hypervolume_reference", options.reference}};
  s["timings_s"] = {{"search", search_s}, {"refine", refine_s}, {"total", seconds()}};
  s["evaluations"] = {{"search", search.evaluations}, {"refine", refined.evaluations},
                      {"failed", search.failed_evaluations},
                      {"per_second", (search.evaluations + refined.evaluations) / std::max(seconds(), 1e-9)}};
  s["fingerprint"] = plan.fingerprint;
  s["hypervolume_per_generation"] = search.hypervolume;
  s["hypervolume"] = {{"search", hv_search}, {"refined", hv_refined}};
  s["front_size"] = front.size();
  s["refined_points"] = refined.improved;
  Json best = Json::object();
  for (int k = 0; k < m && !front.empty(); ++k) {
    std::size_t b = 0;
    for (std::size_t i = 0; i < front.size(); ++i)
      if (front[i].f[k] < front[b].f[k]) b = i;
    Json design, objectives;
    for (std::size_t j = 0; j < r.design_names.size(); ++j) design[r.design_names[j]] = front[b].x[j];
    for (int j = 0; j < m; ++j) objectives[r.objective_names[j]] = front[b].f[j];
    best[r.objective_names[k]] = {{"design", design}, {"objectives", objectives}, {"refined", front[b].refined}};
  }
  s["best"] = best;
  s["partial"] = search.interrupted;
  s["generations_done"] = search.generations_done;
  app::WriteFileAtomic(dir + "/summary.json", s.dump(2) + "\n");
  if (!o.quiet)
    std::cerr << label << ": " << front.size() << " points, best "
              << r.objective_names[r.search_objectives[0]] << " " << front[r.best_f1].f[r.search_objectives[0]]
              << ", " << seconds() << " s → " << dir << "\n";
  return r;
}

// Several models: all fronts in one plot and the minimum-F1 design per concept (Tables 1–2).
void WriteComparison(const std::vector<StudyResult>& results, const std::string& dir,
                     const std::string& scenario) {
  std::vector<std::string> names;  // union of design parameter names, first-seen order
  for (const auto& r : results)
    for (const auto& n : r.design_names)
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  std::ostringstream csv, md, plot;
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
    csv << r.model;
    md << "| " << r.model << " |";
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
    md << " " << std::fixed << std::setprecision(1) << f1 << " | " << std::setprecision(2) << inertia
       << " |\n" << std::defaultfloat;
  }
  plot << "set title 'Pareto fronts, scenario " << scenario << " (Figure 3)' noenhanced\n"
       << "set xlabel 'F1 (normalized torque oscillation)'\nset ylabel 'F2 (J / J_max)' noenhanced\n";
  double lowest = INFINITY;
  for (const auto& r : results) lowest = std::min(lowest, r.front[r.best_f1].f[r.search_objectives[0]]);
  plot << "set xrange [" << 0.95 * lowest << ":" << 2.5 * lowest << "]\nplot ";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    const std::string file = fs::relative(fs::path(r.dir) / "pareto.csv", dir).string();
    const int c1 = static_cast<int>(r.design_names.size()) + r.search_objectives[0] + 1;
    const int c2 = static_cast<int>(r.design_names.size()) + r.search_objectives[1] + 1;
    plot << (k ? ", " : "") << "'" << file << "' using " << c1 << ":" << c2
         << " skip 1 with linespoints pt 7 ps 0.5 lw 2" << Colour(r.model) << " title '" << r.model
         << "' noenhanced";
  }
  plot << "\n";

  // Figures 4–6 for all concepts: std of T_g against speed and the time history, best designs
  // against the baseline.
  std::ostringstream sweep, time;
  sweep << "speed_rpm,baseline";
  time << "time_s,baseline";
  for (const auto& r : results) sweep << "," << r.model, time << "," << r.model;
  sweep << "\n";
  time << "\n";
  const auto& first = results.front();
  for (std::size_t i = 0; i < first.sweep_speeds.size(); ++i) {
    sweep << FormatNumber(first.sweep_speeds[i]) << ","
          << (first.baseline_sweep.empty() ? "" : FormatNumber(first.baseline_sweep[i]));
    for (const auto& r : results) sweep << "," << (i < r.best_sweep.size() ? FormatNumber(r.best_sweep[i]) : "");
    sweep << "\n";
  }
  for (std::size_t i = 0; i < first.best_time.size(); ++i) {
    time << FormatNumber(i * 5e-4) << ","
         << (first.baseline_time.empty() ? "" : FormatNumber(first.baseline_time[i]));
    for (const auto& r : results) time << "," << (i < r.best_time.size() ? FormatNumber(r.best_time[i]) : "");
    time << "\n";
  }
  app::WriteFileAtomic(dir + "/sweep.csv", sweep.str());
  app::WriteFileAtomic(dir + "/time.csv", time.str());
  for (const auto& [name, range] : std::vector<std::pair<std::string, std::string>>{
           {"sweep", "[50:2000]"}, {"sweep_zoom", "[600:2000]"}}) {
    std::ostringstream p;
    p << "set title 'std of the transmission torque, best F1 designs, scenario " << scenario
      << " (Figure " << (name == "sweep" ? 4 : 5) << ")' noenhanced\n"
      << "set xlabel 'engine speed [rpm]'\nset ylabel 'std of torque [N·m]'\nset xrange " << range
      << "\n" << (name == "sweep" ? "set logscale y\n" : "")
      << "plot 'sweep.csv' using 1:2 skip 1 with lines lw 2 dt 2 lc rgb 'black' title '"
      << first.baseline_name << "' noenhanced";
    for (std::size_t k = 0; k < results.size(); ++k)
      p << ", 'sweep.csv' using 1:" << k + 3 << " skip 1 with lines lw 2" << Colour(results[k].model)
        << " title '" << results[k].model << "' noenhanced";
    p << "\n";
    app::RenderPlot(dir, name, p.str());
  }
  std::ostringstream tp;
  tp << "set title 'transmission torque from rest, best F1 designs, scenario " << scenario
     << " (Figure 6)' noenhanced\nset xlabel 'time [s]'\nset ylabel 'torque [N·m]'\n"
     << "plot 'time.csv' using 1:2 skip 1 with lines lw 1 dt 2 lc rgb 'black' title '"
     << first.baseline_name << "' noenhanced";
  for (std::size_t k = 0; k < results.size(); ++k)
    tp << ", 'time.csv' using 1:" << k + 3 << " skip 1 with lines lw 1.2" << Colour(results[k].model)
       << " title '" << results[k].model << "' noenhanced";
  tp << "\n";
  app::RenderPlot(dir, "time", tp.str());
  app::WriteFileAtomic(dir + "/table.csv", csv.str());
  app::WriteFileAtomic(dir + "/table.md", md.str());
  app::RenderPlot(dir, "fronts", plot.str());
  std::cerr << "comparison of " << results.size() << " models, scenario " << scenario << " → " << dir << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"torsion-opt: weight–vibration Pareto optimization of torsional network models"};
  OptOptions o;
  cli.add_option("MODEL", o.models, "Model file(s) (YAML)")->required();
  cli.add_option("--scenario", o.scenario, "A scenario of the model(s), or all (default)");
  cli.add_option("--out", o.out, "Results folder (default: results/<model>, results/comparison)");
  cli.add_option("--seed", o.seed, "Random seed (default: the model's study.pareto.seed)")->check(CLI::Range(0LL, 2147483647LL));
  cli.add_option("--population", o.population, "Population size (default: the model's)")->check(CLI::Range(4, 100000));
  cli.add_option("--generations", o.generations, "Generations (default: the model's)")->check(CLI::Range(0, 1000000));
  cli.add_option("--threads", o.threads, "Evaluation threads (default: all cores)")->check(CLI::Range(1, 1024));
  cli.add_flag("--no-refine", o.no_refine, "Skip the Ceres refinement of the front");
  cli.add_flag("--quiet", o.quiet, "No progress on stderr");
  cli.add_flag("--resume", o.resume, "Continue from the checkpoints in the results folders");
  cli.add_flag("--force", o.force, "Overwrite results of another model or other settings");
  cli.add_option("--time-rpm", o.time_rpm, "Engine speed of the time-history plot (Figure 6)")->check(CLI::Range(1.0, 1e5));
  return app::Main(cli, argc, argv, [&]() {
    if (o.threads == 0) o.threads = std::max(1u, std::thread::hardware_concurrency());
    // Load and check everything before any result is written.
    std::vector<std::shared_ptr<const Model>> models;
    for (const auto& path : o.models) {
      models.push_back(Model::Load(path));
      for (const auto& w : models.back()->warnings()) std::cerr << "warning: " << w << "\n";
    }
    std::vector<std::string> scenarios;
    if (o.scenario == "all") {
      scenarios = models[0]->ScenarioNames();
      if (scenarios.empty()) scenarios.push_back("");
    } else {
      scenarios.push_back(o.scenario);
    }
    for (const auto& model : models)
      for (const auto& s : scenarios) model->ScenarioParameters(s);  // throws if unknown
    const bool several = models.size() > 1;
    // Plan every study and check its folder before any result is written.
    std::vector<PlannedStudy> plans;
    for (const auto& scenario : scenarios) {
      for (std::size_t k = 0; k < models.size(); ++k) {
        const Model& model = *models[k];
        const auto& study = model.spec().study.pareto;
        for (const auto& name : study.objectives)
          if (model.FindObjective(name) < 0)
            throw ModelError(SourceMark{model.spec().file, 0, 0}, "study.pareto.objectives",
                             "the model has no objective '" + name +
                                 "' to optimize; name the objectives in study.pareto");
        PlannedStudy plan;
        plan.model = k;
        plan.scenario = scenario;
        const std::string base = o.out.empty() ? "results/" + model.name()
                                 : several   ? o.out + "/" + model.name()
                                             : o.out;
        plan.dir = base + "/" + (scenario.empty() ? "default" : scenario);
        ParetoOptions& options = plan.options;
        options.population = o.population > 0 ? o.population : study.population;
        options.generations = o.generations >= 0 ? o.generations : study.generations;
        options.pareto_fraction = study.pareto_fraction;
        options.elite_count = study.elite_count;
        options.seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : study.seed;
        options.threads = o.threads;
        if (!study.reference.empty()) {
          options.reference = study.reference;
        } else {  // 1.5 × the objectives of the nominal design
          const Evaluator evaluator(models[k], model.ScenarioParameters(scenario), model.protocol(), model.speeds());
          std::vector<double> f(evaluator.objective_count());
          evaluator.Evaluate(model.design_space().nominal.data(), f.data());
          for (const auto& name : study.objectives) options.reference.push_back(1.5 * f[model.FindObjective(name)]);
        }
        std::string error;
        if (!options.IsValid(&error)) throw ModelError(SourceMark{}, "options", error);
        if (static_cast<double>(options.population) * (options.generations + 1) > 1e9)
          throw ModelError(SourceMark{}, "--population/--generations",
                           "more than 1e9 evaluations per study: lower the population or the generations");
        plan.refine = model.spec().study.refine.enabled && !o.no_refine;
        plan.fingerprint = Json{{"model", model.name()}, {"model_file_hash", FileHash(o.models[k])},
                                {"scenario", scenario}, {"population", options.population},
                                {"generations", options.generations},
                                {"pareto_fraction", options.pareto_fraction},
                                {"elite_count", options.elite_count}, {"seed", options.seed},
                                {"reference", options.reference}, {"refine", plan.refine},
                                {"method", study.method}, {"objectives", study.objectives}};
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
                             "checkpoint was written (first difference: '" + differs + "')");
          if (!o.force)
            throw ModelError(SourceMark{existing.string(), 0, 0}, differs,
                             "the folder holds results of another model or other settings (first "
                             "difference: '" + differs + "'); use --force to overwrite, or --out");
        }
        if (o.resume && fs::exists(checkpoint)) {
          try {
            plan.resume = StateFromJson(ReadJson(checkpoint).at("state"));
          } catch (const std::exception& e) {
            throw ModelError(SourceMark{checkpoint.string(), 0, 0}, "state",
                             std::string("the checkpoint is unreadable: ") + e.what());
          }
        }
        plans.push_back(std::move(plan));
      }
    }
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<StudyResult> results;
    for (const auto& plan : plans) {
      bool interrupted = false;
      results.push_back(RunStudy(o.models[plan.model], models[plan.model], plan, o, &interrupted));
      if (interrupted || g_stop) {
        std::cerr << "interrupted: the partial front and the checkpoint are in " << plan.dir
                  << "; continue with --resume\n";
        return 130;
      }
      const bool last_of_scenario = &plan == &plans.back() || (&plan + 1)->scenario != plan.scenario;
      if (several && last_of_scenario) {
        std::vector<StudyResult> same(results.end() - static_cast<std::ptrdiff_t>(models.size()), results.end());
        WriteComparison(same, (o.out.empty() ? "results" : o.out) + "/comparison/" +
                                  (plan.scenario.empty() ? "default" : plan.scenario), plan.scenario);
      }
    }
    std::cerr << "done in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
              << " s\n";
    return 0;
  });
}
