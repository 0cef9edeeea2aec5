#include "gsa_outputs.hpp"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "torsion/enum_names.hpp"

namespace torsion::gsa {
namespace {

using app::FormatNumber;

// {objective: {parameter: value}}, NaN as null.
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

std::string Base(const GsaRun& run) { return "gsa_" + run.method; }

// One row per parameter: its total, then its first-order index for each objective.
std::string IndicesCsv(const SensitivityResult& r) {
  std::ostringstream csv;
  csv << "parameter";
  for (const auto& obj : r.objectives) csv << "," << obj << "_total";
  for (const auto& obj : r.objectives) csv << "," << obj << "_first";
  csv << "\n";
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    csv << r.parameters[i];
    for (std::size_t k = 0; k < r.objectives.size(); ++k) csv << "," << FormatNumber(r.total[k][i]);
    for (std::size_t k = 0; k < r.objectives.size(); ++k) csv << "," << FormatNumber(r.first[k][i]);
    csv << "\n";
  }
  return csv.str();
}

// Transposed for gnuplot's histogram: rows are objectives, columns parameters.
std::string ByObjectiveCsv(const SensitivityResult& r) {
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
  return table.str();
}

// Figure 2: total indices, one cluster per objective, one bar per parameter.
std::string TotalIndicesPlot(const GsaRun& run) {
  const SensitivityResult& r = run.result;
  const std::string base = Base(run);
  std::ostringstream plot;
  plot << "set title '" << run.setup->model->name() << ", scenario "
       << app::ScenarioLabel(run.setup->scenario) << ": total sensitivity indices (" << run.method
       << ")' noenhanced\n"
       << "set style data histograms\nset style histogram cluster gap 1\nset style fill solid "
          "0.85 border -1\n"
       << "set boxwidth 0.9\nset yrange [0:1]\nset ylabel 'total index'\nset key outside right "
          "top noenhanced\n"
       << "set xtics noenhanced\n"
       << "plot ";
  // Twelve distinct colours (gnuplot's default cycle repeats after eight).
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                           "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#637939"};
  for (std::size_t i = 0; i < r.parameters.size(); ++i)
    plot << (i ? ", " : "") << "'" << base << "_by_objective.csv' using " << i + 2
         << (i ? "" : ":xtic(1)") << " skip 1 lc rgb '" << colours[i % 12] << "' title '"
         << r.parameters[i] << "'";
  plot << "\n";
  return plot.str();
}

}  // namespace

Json RunRecord(const GsaRun& run) {
  const Analysis& setup = *run.setup;
  const SensitivityResult& r = run.result;
  const SensitivityOptions& o = run.options;
  Json doc;
  doc["model"] = setup.model->name();
  doc["scenario"] = setup.scenario;
  // What the flags changed in the model, as torsion-opt's summary records it.
  doc["protocol"] = ToString(setup.protocol.kind);
  doc["speeds"] = {setup.speeds.from_rpm, setup.speeds.to_rpm, setup.speeds.points};
  if (!run.sets.empty()) doc["set"] = run.sets;
  doc["method"] = run.method;
  doc["distribution"] = ToString(o.distribution);
  if (o.distribution == SensitivityOptions::Distribution::kNormal) doc["cov"] = o.cov;
  if (run.method == "mdrm") doc["points"] = o.points;
  if (run.method == "sobol") doc["samples"] = o.samples;
  doc["evaluations"] = r.evaluations;
  doc["failed_evaluations"] = r.failed_evaluations;
  doc["seconds"] = r.seconds;
  doc["indices"] = Indices(r, r.total);
  doc["first_order"] = Indices(r, r.first);
  if (run.method == "sobol" && o.bootstrap > 0) {
    doc["indices_low"] = Indices(r, r.total_low);
    doc["indices_high"] = Indices(r, r.total_high);
  }
  doc["warnings"] = r.warnings;
  return doc;
}

void WriteGsaFiles(const GsaRun& run, const Json& record, const std::string& dir) {
  const std::string base = Base(run);
  app::WriteFileAtomic(dir + "/" + base + ".json", record.dump(2) + "\n");
  app::WriteFileAtomic(dir + "/" + base + ".csv", IndicesCsv(run.result));
  app::WriteFileAtomic(dir + "/" + base + "_by_objective.csv", ByObjectiveCsv(run.result));
  app::RenderPlot(dir, base, TotalIndicesPlot(run));
}

void PrintGsa(const GsaRun& run, const Json& record, bool json) {
  const SensitivityResult& r = run.result;
  if (json) {
    std::cout << Json{{"method", run.method},           {"model", record["model"]},
                      {"scenario", record["scenario"]}, {"evaluations", r.evaluations},
                      {"indices", record["indices"]},   {"first_order", record["first_order"]}}
                     .dump(2)
              << "\n";
    return;
  }
  std::cout << run.setup->model->name() << ", scenario " << app::ScenarioLabel(run.setup->scenario)
            << ", " << run.method << ", " << r.evaluations << " evaluations, "
            << std::setprecision(3) << r.seconds << " s\n";
  std::cout << "total indices  ";
  for (const auto& obj : r.objectives) std::cout << std::setw(8) << obj;
  std::cout << "\n";
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    std::cout << std::setw(14) << std::left << r.parameters[i] << std::right;
    for (std::size_t k = 0; k < r.objectives.size(); ++k)
      std::cout << std::setw(8) << std::fixed << std::setprecision(4) << r.total[k][i];
    std::cout << "\n" << std::defaultfloat;
  }
}

}  // namespace torsion::gsa
