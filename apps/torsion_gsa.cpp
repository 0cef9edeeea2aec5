// torsion-gsa: global sensitivity indices of every objective for every design parameter
// (paper section 3, Figure 2) by M-DRM (eq. 11) or Sobol/Saltelli sampling.
// Command-line contract: README.md ("torsion-gsa").
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app_support.hpp"
#include "mpi_session.hpp"
#include "register_plugins.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/evaluator_problem.hpp"
#include "torsion/study.hpp"

namespace {

using namespace torsion;
using app::FormatNumber;
using Json = nlohmann::ordered_json;

Json Indices(const SensitivityResult& r, const std::vector<std::vector<double>>& values) {
  Json out = Json::object();
  for (std::size_t o = 0; o < r.objectives.size(); ++o) {
    Json row = Json::object();
    for (std::size_t i = 0; i < r.parameters.size(); ++i)
      row[r.parameters[i]] = std::isfinite(values[o][i]) ? Json(values[o][i]) : Json(nullptr);
    out[r.objectives[o]] = row;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const app::MpiSession mpi(&argc, &argv);  // `mpirun -n N`: every rank evaluates a share
  CLI::App cli{"torsion-gsa: global sensitivity indices of a model's objectives"};
  app::ModelOptions model_options;
  model_options.AddTo(cli);
  std::string method, out;
  std::optional<int> threads;
  GivenOptions given;  // over the model's study.sensitivity
  bool json = false;
  cli.add_option("--method", method, "mdrm | sobol (default: the model's study.sensitivity.method)")
      ->check(CLI::IsMember(Plugins().SensitivityNames()));
  app::AddStudyFlags<SensitivityOptions>(cli, given, "sensitivity");
  cli.add_option("--threads", threads, "Evaluation threads (default: all cores)");
  cli.add_option("--out", out, "Results folder (default: results/<model>/<scenario>)");
  cli.add_flag("--json", json, "Print JSON on stdout and nothing else");
  return app::Main(cli, argc, argv, [&]() {
    const app::Setup setup = app::LoadSetup(model_options);
    setup.Require(AnalysisNeeds::Evaluation(), "torsion-gsa");
    CheckStudy(*setup.model, Plugins(), {});
    if (!json) app::PrintWarnings(*setup.model);
    const SensitivityOptions o = ResolveSensitivityOptions(*setup.model, given, Spelling::kFlag,
                                                           threads.value_or(app::DefaultThreads()));
    const std::string name = method.empty() ? setup.model->spec().study.sensitivity.method : method;

    const Evaluator evaluator = setup.MakeEvaluator();
    std::vector<int> all;
    for (int m = 0; m < evaluator.objective_count(); ++m) all.push_back(m);
    // Sensitivity is around the design given (nominal + --set), not the model's nominal.
    const EvaluatorProblem centred(evaluator, all, setup.Design());
    const SensitivityResult r = Plugins().MakeSensitivity(name)->Analyze(centred, o);
    for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";

    Json doc;
    doc["model"] = setup.model->name();
    doc["scenario"] = setup.scenario;
    // What the flags changed in the model, as torsion-opt's summary records it.
    doc["protocol"] = ToString(setup.protocol.kind);
    doc["speeds"] = {setup.speeds.from_rpm, setup.speeds.to_rpm, setup.speeds.points};
    if (!model_options.sets.empty()) doc["set"] = model_options.sets;
    doc["method"] = name;
    doc["distribution"] = ToString(o.distribution);
    if (o.distribution == SensitivityOptions::Distribution::kNormal) doc["cov"] = o.cov;
    if (name == "mdrm") doc["points"] = o.points;
    if (name == "sobol") doc["samples"] = o.samples;
    doc["evaluations"] = r.evaluations;
    doc["failed_evaluations"] = r.failed_evaluations;
    doc["seconds"] = r.seconds;
    doc["indices"] = Indices(r, r.total);
    doc["first_order"] = Indices(r, r.first);
    if (name == "sobol" && o.bootstrap > 0) {
      doc["indices_low"] = Indices(r, r.total_low);
      doc["indices_high"] = Indices(r, r.total_high);
    }
    doc["warnings"] = r.warnings;

    const std::string dir =
        out.empty() ? app::ResultsDir(*setup.model) + "/" + app::ScenarioLabel(setup.scenario)
                    : out;
    const std::string base = "gsa_" + name;
    std::ostringstream csv;
    csv << "parameter";
    for (const auto& obj : r.objectives) csv << "," << obj << "_total";
    for (const auto& obj : r.objectives) csv << "," << obj << "_first";
    csv << "\n";
    for (std::size_t i = 0; i < r.parameters.size(); ++i) {
      csv << r.parameters[i];
      for (std::size_t k = 0; k < r.objectives.size(); ++k)
        csv << "," << FormatNumber(r.total[k][i]);
      for (std::size_t k = 0; k < r.objectives.size(); ++k)
        csv << "," << FormatNumber(r.first[k][i]);
      csv << "\n";
    }
    app::WriteFileAtomic(dir + "/" + base + ".json", doc.dump(2) + "\n");
    app::WriteFileAtomic(dir + "/" + base + ".csv", csv.str());
    // Figure 2: total indices, one cluster per objective, one bar per parameter.
    std::ostringstream plot;
    plot << "set title '" << setup.model->name() << ", scenario " << setup.scenario
         << ": total sensitivity indices (" << name << ", Figure 2)' noenhanced\n"
         << "set style data histograms\nset style histogram cluster gap 1\nset style fill solid "
            "0.85 border -1\n"
         << "set boxwidth 0.9\nset yrange [0:1]\nset ylabel 'total index'\nset key outside right "
            "top noenhanced\n"
         << "set xtics noenhanced\n"
         << "plot ";
    // Transposed for gnuplot's histogram: rows are objectives, columns parameters.
    std::ostringstream table;
    table << "objective";
    for (const auto& p : r.parameters) table << "," << p;
    table << "\n";
    for (std::size_t k = 0; k < r.objectives.size(); ++k) {
      table << r.objectives[k];
      for (std::size_t i = 0; i < r.parameters.size(); ++i)
        table << "," << FormatNumber(r.total[k][i]);
      table << "\n";
    }
    app::WriteFileAtomic(dir + "/" + base + "_by_objective.csv", table.str());
    // Twelve distinct colours (gnuplot's default cycle repeats after eight).
    const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                             "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#637939"};
    for (std::size_t i = 0; i < r.parameters.size(); ++i)
      plot << (i ? ", " : "") << "'" << base << "_by_objective.csv' using " << i + 2
           << (i ? "" : ":xtic(1)") << " skip 1 lc rgb '" << colours[i % 12] << "' title '"
           << r.parameters[i] << "'";
    plot << "\n";
    app::RenderPlot(dir, base, plot.str());

    if (json) {
      std::cout << Json{{"method", name},
                        {"model", doc["model"]},
                        {"scenario", doc["scenario"]},
                        {"evaluations", r.evaluations},
                        {"indices", doc["indices"]},
                        {"first_order", doc["first_order"]}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << setup.model->name() << ", scenario " << setup.scenario << ", " << name << ", "
                << r.evaluations << " evaluations, " << std::setprecision(3) << r.seconds << " s\n";
      std::cout << "total indices  ";
      for (const auto& obj : r.objectives) std::cout << std::setw(8) << obj;
      std::cout << "\n";
      for (std::size_t i = 0; i < r.parameters.size(); ++i) {
        std::cout << std::setw(14) << std::left << r.parameters[i] << std::right;
        for (std::size_t k = 0; k < r.objectives.size(); ++k)
          std::cout << std::setw(8) << std::fixed << std::setprecision(4) << r.total[k][i];
        std::cout << "\n" << std::defaultfloat;
      }
      std::cerr << "wrote " << dir << "/" << base << ".json, .csv, .png\n";
    }
    return r.failed_evaluations > 0 ? 1 : 0;
  });
}
