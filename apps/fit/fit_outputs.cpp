#include "fit_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "app_support.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/model_io.hpp"
#include "torsion/order_response.hpp"

namespace torsion::fit {
namespace {

using app::FormatNumber;
using Json = nlohmann::ordered_json;

std::string Unit(const std::string& signal) {
  const auto ends = [&](const std::string& tail) {
    return signal.size() > tail.size() &&
           signal.compare(signal.size() - tail.size(), tail.size(), tail) == 0;
  };
  return ends(".torque") ? "N·m" : ends(".angle") ? "rad" : "rad/s";
}

// The (signal, order) curves the data hold, in the order of their first rows.
std::vector<std::pair<int, double>> Curves(const std::vector<OrderPoint>& points) {
  std::vector<std::pair<int, double>> curves;
  for (const OrderPoint& p : points)
    if (std::find(curves.begin(), curves.end(), std::pair{p.signal, p.order}) == curves.end())
      curves.emplace_back(p.signal, p.order);
  return curves;
}

std::vector<double> Parameters(const FitRun& run, const std::vector<double>& values) {
  return WithFitted(run.setup->parameters, run.fitted, values.data());
}

// The fitted and the starting model over 301 speeds spanning each curve's data.
std::string CurvesCsv(const FitRun& run) {
  const Model& model = *run.setup->model;
  std::ostringstream csv;
  csv << "speed_rpm,signal,order,fitted,initial\n";
  const std::vector<double> fitted = Parameters(run, run.result.estimates),
                            initial = Parameters(run, run.result.initial);
  for (const auto& [signal, order] : Curves(run.points)) {
    double low = INFINITY, high = -INFINITY;
    for (const OrderPoint& p : run.points)
      if (p.signal == signal && p.order == order)
        low = std::min(low, p.speed_rpm), high = std::max(high, p.speed_rpm);
    std::vector<double> speeds;
    for (int i = 0; i <= 300; ++i) speeds.push_back(low + (high - low) * i / 300.0);
    const OrderResponse a =
        ComputeOrderResponse(model.Assemble(fitted.data(), {signal}), speeds, {order});
    const OrderResponse b =
        ComputeOrderResponse(model.Assemble(initial.data(), {signal}), speeds, {order});
    for (std::size_t i = 0; i < speeds.size(); ++i)
      csv << FormatNumber(speeds[i]) << "," << model.signal_names()[signal] << ","
          << FormatNumber(order) << "," << FormatNumber(a.amplitude[0][0][i]) << ","
          << FormatNumber(b.amplitude[0][0][i]) << "\n";
  }
  return csv.str();
}

std::string PointsCsv(const FitRun& run) {
  const Model& model = *run.setup->model;
  const auto fitted = OrderResponsesAt(model, Parameters(run, run.result.estimates), run.points);
  const auto initial = OrderResponsesAt(model, Parameters(run, run.result.initial), run.points);
  std::ostringstream csv;
  csv << "speed_rpm,signal,order,amplitude,phase,sigma,fitted_amplitude,fitted_phase,"
         "initial_amplitude,residual,file,line\n";
  for (std::size_t p = 0; p < run.points.size(); ++p) {
    const OrderPoint& point = run.points[p];
    csv << FormatNumber(point.speed_rpm) << "," << model.signal_names()[point.signal] << ","
        << FormatNumber(point.order) << "," << FormatNumber(point.amplitude) << ","
        << (point.has_phase ? FormatNumber(point.phase) : "") << ","
        << (point.has_sigma ? FormatNumber(point.sigma) : "") << "," << FormatNumber(fitted[p][0])
        << "," << FormatNumber(fitted[p][1]) << "," << FormatNumber(initial[p][0]) << ","
        << FormatNumber((fitted[p][0] - point.amplitude) / point.sigma) << "," << point.mark.file
        << "," << point.mark.line << "\n";
  }
  return csv.str();
}

void Plots(const FitRun& run, const std::string& dir) {
  const Model& model = *run.setup->model;
  const std::string scenario = app::ScenarioLabel(run.setup->scenario);
  int k = 0;
  std::ostringstream residuals;
  residuals << "set title '" << model.name() << ": residuals of the fit (" << scenario
            << ")' noenhanced\nset xlabel 'engine speed [rpm]'\nset ylabel '"
            << (run.result.sigma_given ? "(fitted - measured) / sigma"
                                       : "fitted - measured amplitude")
            << "' noenhanced\nset datafile separator ','\nset key outside right\n"
            << "set xzeroaxis\nplot ";
  for (const auto& [signal, order] : Curves(run.points)) {
    const std::string& name = model.signal_names()[signal];
    const std::string q = FormatNumber(order);
    const std::string select = "(strcol(2) eq '" + name + "' && $3 == " + q + ")";
    std::ostringstream plot;
    plot << "set title '" << model.name() << ": " << name << ", order " << q << " (" << scenario
         << ")' noenhanced\nset xlabel 'engine speed [rpm]'\nset ylabel 'amplitude of order " << q
         << " [" << Unit(name) << "]' noenhanced\nset datafile separator ','\n"
         << "set logscale y\nplot 'fit.csv' using 1:(" << select
         << " ? $4 : 1/0) skip 1 with points pt 7 ps 0.6 " << app::CurveColour(0)
         << " title 'measured', 'fit_curves.csv' using 1:(" << select
         << " ? $4 : 1/0) skip 1 with lines lw 2 " << app::CurveColour(1)
         << " title 'fitted', '' using 1:(" << select << " ? $5 : 1/0) skip 1 with lines lw 1 dt 2 "
         << app::CurveColour(7) << " title 'start'\n";
    app::RenderPlot(dir, "fit_" + name + "_order" + q, plot.str());
    residuals << (k ? ", " : "") << "'fit.csv' using 1:(" << select
              << " ? $10 : 1/0) skip 1 with points pt 7 ps 0.5 " << app::CurveColour(k)
              << " title '" << name << " order " << q << "' noenhanced";
    ++k;
  }
  app::RenderPlot(dir, "fit_residuals", residuals.str() + "\n");
}

// Every sample of every signal: measured, the fitted model's, the starting model's.
std::string TimeCsv(const FitRun& run) {
  const Model& model = *run.setup->model;
  const TimeData& data = run.time_data;
  const auto fitted =
      TimeHistoryAt(model, Parameters(run, run.result.estimates), data, *run.time_rpm);
  const auto initial =
      TimeHistoryAt(model, Parameters(run, run.result.initial), data, *run.time_rpm);
  std::ostringstream csv;
  csv << "time_s,signal,measured,fitted,initial,residual\n";
  for (std::size_t s = 0; s < data.signals.size(); ++s)
    for (std::size_t i = 0; i < data.time_s.size(); ++i)
      csv << FormatNumber(data.time_s[i]) << "," << model.signal_names()[data.signals[s]] << ","
          << FormatNumber(data.values[s][i]) << "," << FormatNumber(fitted[s][i]) << ","
          << FormatNumber(initial[s][i]) << "," << FormatNumber(fitted[s][i] - data.values[s][i])
          << "\n";
  return csv.str();
}

void TimePlots(const FitRun& run, const std::string& dir) {
  const Model& model = *run.setup->model;
  const std::string title = model.name() + ": fit to the time history at " +
                            FormatNumber(*run.time_rpm) + " rpm (" +
                            app::ScenarioLabel(run.setup->scenario) + ")";
  std::ostringstream residuals;
  residuals << "set title '" << title << ", residuals' noenhanced\nset xlabel 'time [s]'\n"
            << "set ylabel 'fitted - measured' noenhanced\nset datafile separator ','\n"
            << "set key outside right\nset xzeroaxis\nplot ";
  for (std::size_t s = 0; s < run.time_data.signals.size(); ++s) {
    const std::string& name = model.signal_names()[run.time_data.signals[s]];
    const std::string select = "(strcol(2) eq '" + name + "')";
    std::ostringstream plot;
    plot << "set title '" << title << "' noenhanced\nset xlabel 'time [s]'\nset ylabel '" << name
         << " [" << Unit(name) << "]' noenhanced\nset datafile separator ','\n"
         << "set key outside right\nplot 'fit.csv' using 1:(" << select
         << " ? $3 : 1/0) skip 1 with points pt 7 ps 0.4 " << app::CurveColour(0)
         << " title 'measured', '' using 1:(" << select << " ? $4 : 1/0) skip 1 with lines lw 2 "
         << app::CurveColour(1) << " title 'fitted', '' using 1:(" << select
         << " ? $5 : 1/0) skip 1 with lines lw 1 dt 2 " << app::CurveColour(7)
         << " title 'start'\n";
    app::RenderPlot(dir, "fit_" + name + "_time", plot.str());
    residuals << (s ? ", " : "") << "'fit.csv' using 1:(" << select
              << " ? $6 : 1/0) skip 1 with points pt 7 ps 0.4 " << app::CurveColour(s) << " title '"
              << name << "' noenhanced";
  }
  app::RenderPlot(dir, "fit_residuals", residuals.str() + "\n");
}

}  // namespace

void WriteFitFiles(const FitRun& run, const std::string& dir) {
  const Analysis& setup = *run.setup;
  app::WriteFileAtomic(dir + "/fit.json", FitJson(run).dump(2) + "\n");
  if (run.time_rpm) {
    app::WriteFileAtomic(dir + "/fit.csv", TimeCsv(run));
  } else {
    app::WriteFileAtomic(dir + "/fit.csv", PointsCsv(run));
    app::WriteFileAtomic(dir + "/fit_curves.csv", CurvesCsv(run));
  }
  std::vector<std::pair<std::string, double>> nominals;
  for (std::size_t j = 0; j < run.fitted.size(); ++j)
    nominals.emplace_back(run.result.names[j], run.result.estimates[j]);
  std::string files;
  for (const std::string& f : run.data_files) files += " " + f;
  const std::string header = "# " + setup.model->name() + " with " +
                             std::to_string(nominals.size()) +
                             " nominal values fitted by torsion-fit to" + files + " (scenario " +
                             app::ScenarioLabel(setup.scenario) +
                             "); estimates, errors and intervals: fit.json beside this file.\n";
  app::WriteFileAtomic(dir + "/fitted.yaml",
                       ModelTextWith(setup.model->spec().file, header,
                                     setup.model->name() + "_fitted", nominals, dir));
  if (run.time_rpm)
    TimePlots(run, dir);
  else
    Plots(run, dir);
}

void PrintFit(const FitRun& run) {
  const FitResult& r = run.result;
  std::cout << run.setup->model->name() << ", scenario " << app::ScenarioLabel(run.setup->scenario)
            << ": ";
  if (run.time_rpm)
    std::cout << "a time history at " << *run.time_rpm << " rpm, " << run.time_data.time_s.size()
              << " samples (" << r.residuals << " residuals), ";
  else
    std::cout << run.points.size() << " points (" << r.residuals << " residuals), ";
  std::cout << r.names.size() << " parameters, " << r.starts.size()
            << " starts (best: " << r.best_start << ", " << r.starts[r.best_start].iterations
            << " iterations)\n";
  std::cout << "  " << std::left << std::setw(10) << "parameter" << std::right << std::setw(13)
            << "start" << std::setw(13) << "estimate" << std::setw(12) << "std. error"
            << std::setw(28) << "95% interval"
            << "\n";
  for (std::size_t j = 0; j < r.names.size(); ++j) {
    std::cout << "  " << std::left << std::setw(10) << r.names[j] << std::right
              << std::setprecision(6) << std::setw(13) << r.initial[j] << std::setw(13)
              << r.estimates[j];
    if (!r.standard_errors.empty())
      std::cout << std::setw(12) << std::setprecision(3) << r.standard_errors[j] << "    ["
                << std::setprecision(6) << std::setw(10) << r.intervals[j][0] << ", "
                << std::setw(10) << r.intervals[j][1] << "]";
    std::cout << (r.at_bound[j] ? "  (on its bound)" : "") << "\n";
  }
  std::cout << std::setprecision(6) << "  cost " << r.cost << ", residual rms " << r.residual_rms
            << (r.sigma_given ? " (in sigmas)" : "") << "\n";
  if (!r.unidentified.empty()) std::cerr << "warning: " << r.unidentified << "\n";
  if (!r.converged)
    std::cerr << "warning: the best start did not converge: " << r.starts[r.best_start].termination
              << "\n";
  for (std::size_t j = 0; j < r.names.size(); ++j)
    if (r.at_bound[j])
      std::cerr << "warning: " << r.names[j] << " ended on its bound [" << r.lower[j] << ", "
                << r.upper[j] << "]: the data ask for a value beyond it, and its interval is "
                << "that of a free parameter\n";
  if (!r.aperiodic_rpm.empty()) {
    std::string list;
    for (double rpm : r.aperiodic_rpm) list += (list.empty() ? "" : ", ") + FormatNumber(rpm);
    std::cerr << "warning: at " << r.aperiodic_rpm.size() << " measured speed"
              << (r.aperiodic_rpm.size() > 1 ? "s" : "") << " (" << list
              << " rpm) the fitted model has no periodic orbit: its order responses there are "
                 "averages over 200 periods of an aperiodic motion (a rattling gap, say), not "
                 "smooth in the parameters, and may have stalled the fit; leave those speeds out "
                 "of the data\n";
  }
}

}  // namespace torsion::fit
