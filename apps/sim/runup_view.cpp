#include "runup_view.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "modal_views.hpp"
#include "torsion/campbell.hpp"
#include "torsion/order_analysis.hpp"
#include "torsion/order_response.hpp"
#include "torsion/runup.hpp"

namespace torsion::app {
namespace {

RunUpSpec ParseRamp(const std::string& text) {
  RunUpSpec spec;
  std::vector<double> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ':');) {
    try {
      std::size_t used = 0;
      parts.push_back(std::stod(part, &used));
      if (used != part.size()) parts.clear();
    } catch (const std::exception&) {
      parts.clear();
    }
    if (parts.empty()) break;
  }
  if (parts.size() != 3)
    throw ModelError(
        SourceMark{}, "--runup",
        "expected FROM:TO:SECONDS (rpm, rpm, s), e.g. 600:2000:10, found '" + text + "'");
  spec.from_rpm = parts[0], spec.to_rpm = parts[1], spec.duration_s = parts[2];
  if (const std::string problem = spec.Problem(); !problem.empty())
    throw UsageError("--runup", problem + ", found '" + text + "'");
  // The order analysis needs whole windows of OrderWindows::revolutions.
  const double revolutions = spec.EngineAngleAt(spec.duration_s) / (2 * 3.14159265358979323846);
  if (revolutions < OrderWindows{}.revolutions + 1)
    throw UsageError(
        "--runup", "the ramp turns the engine " + FormatNumber(std::round(revolutions * 10) / 10) +
                       " revolutions; its order analysis needs at least " +
                       FormatNumber(OrderWindows{}.revolutions + 1) + ": ramp for longer");
  return spec;
}

// Per window speed and order, the steady state's amplitude of each output (|X_h| of the
// harmonic of that order; NaN for an order the model does not excite).
std::vector<std::vector<std::vector<double>>> SteadyAmplitudes(const Network& net,
                                                               const std::vector<double>& speeds,
                                                               const std::vector<double>& orders) {
  std::vector<std::vector<std::vector<double>>> amplitude =
      ComputeOrderResponse(net, speeds, orders).amplitude;
  const std::vector<double> excited = ExcitedOrders(net);
  for (std::size_t q = 0; q < orders.size(); ++q)
    if (std::find(excited.begin(), excited.end(), orders[q]) == excited.end())
      for (auto& output : amplitude) std::fill(output[q].begin(), output[q].end(), std::nan(""));
  return amplitude;
}

// A run-up as the view writes it: the ramp, the network it drove, its history and the orders to
// cut, with the files' label and the plots' title.
struct RunUpView {
  RunUpSpec spec;
  Network net;
  std::vector<double> orders;
  RunUpHistory history;
  int torques = 0;  // the first outputs: every coupling's torque (then the pendulums' angles)
  std::string dir, label, title;
};

// runup_<label>.csv: the time history, every 4th sample (the order analysis uses all of them),
// and its plot.
void WriteHistory(const RunUpView& v) {
  const Network& net = v.net;
  const RunUpSpec& spec = v.spec;
  const RunUpHistory& history = v.history;
  const std::string &dir = v.dir, &title = v.title;
  const int no = static_cast<int>(net.outputs.size());
  const int torques = v.torques;
  const std::string base = "runup_" + v.label;
  std::ostringstream csv;
  csv << "time_s,speed_rpm";
  for (const auto& o : net.outputs) csv << "," << o.name;
  csv << "\n";
  for (std::size_t k = 0; k < history.time_s.size(); k += 4) {
    csv << FormatNumber(history.time_s[k]) << "," << FormatNumber(history.speed_rpm[k]);
    for (int o = 0; o < no; ++o) csv << "," << FormatNumber(history.outputs[o][k]);
    csv << "\n";
  }
  WriteFileAtomic(dir + "/" + base + ".csv", csv.str());
  std::ostringstream plot;
  plot << "set title '" << title << "' noenhanced\nset xlabel 'time [s]'\n"
       << "set ylabel 'torque [N·m]'\nset x2label 'engine speed [rpm]'\n"
       << "set x2range [" << spec.from_rpm << ":" << spec.to_rpm << "]\nset x2tics\n"
       << "set xrange [0:" << spec.duration_s << "]\nset xtics nomirror\nplot ";
  for (int o = 0; o < torques; ++o)
    plot << (o ? ", " : "") << "'" << base << ".csv' using 1:" << o + 3
         << " skip 1 with lines lw 1 title '" << net.outputs[o].name << "' noenhanced";
  plot << "\n";
  RenderPlot(dir, base, plot.str());
}

// Where an order cut of a torque leaves its steady state by more than kSteadyDeparture of the
// steady curve's peak: the ramp passes a resonance too fast for a steady-state reading. The
// departure falls about as the ramp's duration grows (DMF, 800–2000 rpm: 25%, 4.8%, 1.5% of the
// peak at 3, 20, 60 s), so the duration for kSteadyDeparture is estimated in proportion.
constexpr double kSteadyDeparture = 0.05;

void WarnOfFastRamps(const RunUpView& v, const std::vector<OrderCuts>& cuts,
                     const std::vector<std::vector<std::vector<double>>>& steady) {
  for (int o = 0; o < v.torques; ++o)
    for (std::size_t q = 0; q < v.orders.size(); ++q) {
      const std::vector<double>& s = steady[o][q];
      double peak = 0, worst = 0;
      std::size_t at = 0;
      for (double x : s)
        if (std::isfinite(x)) peak = std::max(peak, x);
      if (!(peak > 0)) continue;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double departure = std::abs(cuts[o].amplitude[q][i] - s[i]) / peak;
        if (std::isfinite(departure) && departure > worst) worst = departure, at = i;
      }
      if (!(worst > kSteadyDeparture)) continue;
      std::cerr << "warning: the run-up's order " << FormatNumber(v.orders[q]) << " of "
                << v.net.outputs[o].name << " departs from its steady state by "
                << std::round(100 * worst) << "% of its peak at "
                << FormatNumber(std::round(cuts[o].speed_rpm[at])) << " rpm: the ramp passes "
                << "a resonance too fast for a steady-state reading (about "
                << FormatNumber(std::ceil(v.spec.duration_s * worst / kSteadyDeparture))
                << " s of ramp for " << 100 * kSteadyDeparture << "%)\n";
    }
}

// runup_orders_<label>.csv: the order cuts beside the steady state's amplitudes, and their plot.
// Returns the cuts.
std::vector<OrderCuts> WriteOrderCuts(const RunUpView& v) {
  const Network& net = v.net;
  const RunUpSpec& spec = v.spec;
  const RunUpHistory& history = v.history;
  const std::vector<double>& orders = v.orders;
  const std::string &dir = v.dir, &title = v.title;
  const int no = static_cast<int>(net.outputs.size());
  const int torques = v.torques;
  std::vector<OrderCuts> cuts;
  for (int o = 0; o < no; ++o)
    cuts.push_back(TrackOrders(history, o, orders, spec.samples_per_revolution));
  const auto steady = SteadyAmplitudes(net, cuts[0].speed_rpm, orders);
  WarnOfFastRamps(v, cuts, steady);
  const std::string order_base = "runup_orders_" + v.label;
  std::ostringstream order_csv;
  order_csv << "speed_rpm";
  for (int o = 0; o < no; ++o)
    for (double q : orders)
      order_csv << "," << net.outputs[o].name << "_order_" << FormatNumber(q) << ","
                << net.outputs[o].name << "_order_" << FormatNumber(q) << "_steady";
  order_csv << "\n";
  for (std::size_t i = 0; i < cuts[0].speed_rpm.size(); ++i) {
    order_csv << FormatNumber(cuts[0].speed_rpm[i]);
    for (int o = 0; o < no; ++o)
      for (std::size_t q = 0; q < orders.size(); ++q)
        order_csv << "," << FormatNumber(cuts[o].amplitude[q][i]) << ","
                  << (std::isnan(steady[o][q][i]) ? "" : FormatNumber(steady[o][q][i]));
    order_csv << "\n";
  }
  WriteFileAtomic(dir + "/" + order_base + ".csv", order_csv.str());
  std::ostringstream order_plot;
  order_plot << "set title '" << title << ": order cuts' noenhanced\n"
             << "set xlabel 'engine speed [rpm]'\nset ylabel 'amplitude of the order [N·m]'\n"
             << "set logscale y\nset datafile missing ''\nset key outside right top\n"
             << "set xrange [" << std::min(spec.from_rpm, spec.to_rpm) << ":"
             << std::max(spec.from_rpm, spec.to_rpm) << "]\nplot ";
  // Torques only (the pendulums' swing is in rad): run-up solid, steady state dashed.
  for (int o = 0, line = 0; o < torques; ++o)
    for (std::size_t q = 0; q < orders.size(); ++q, ++line) {
      const int column = 2 + 2 * static_cast<int>(o * orders.size() + q);
      const std::string name = net.outputs[o].name + " order " + FormatNumber(orders[q]);
      order_plot << (line ? ", " : "") << "'" << order_base << ".csv' using 1:" << column
                 << " skip 1 with lines lw 2 " << CurveColour(line) << " title '" << name
                 << ", run-up' noenhanced, '' using 1:" << column + 1 << " skip 1 with lines dt 2 "
                 << CurveColour(line) << " title '" << name << ", steady state' noenhanced";
    }
  order_plot << "\n";
  RenderPlot(dir, order_base, order_plot.str());

  return cuts;
}

// A waterfall per coupling torque: up to 1.5 × the highest order at the top speed, with the
// natural frequencies (grey, from the Campbell diagram) where resonances sit.
void WriteWaterfalls(const RunUpView& v, const std::vector<double>& cut_speeds_rpm) {
  const Network& net = v.net;
  const RunUpSpec& spec = v.spec;
  const RunUpHistory& history = v.history;
  const std::vector<double>& orders = v.orders;
  const std::string &dir = v.dir, &title = v.title;
  const int torques = v.torques;
  const double top = std::max(spec.from_rpm, spec.to_rpm);
  const double max_hz = 1.5 * *std::max_element(orders.begin(), orders.end()) * top / 60.0;
  const Campbell campbell = ComputeCampbell(net, cut_speeds_rpm, orders);
  const std::string modes_base = "runup_modes_" + v.label;
  std::ostringstream modes_csv;
  modes_csv << "speed_rpm";
  for (std::size_t k = 0; k < campbell.modes.size(); ++k) modes_csv << ",mode_" << k + 1 << "_Hz";
  modes_csv << "\n";
  for (std::size_t i = 0; i < campbell.speeds_rpm.size(); ++i) {
    modes_csv << FormatNumber(campbell.speeds_rpm[i]);
    for (const auto& f : campbell.frequencies_hz) modes_csv << "," << FormatNumber(f[i]);
    modes_csv << "\n";
  }
  WriteFileAtomic(dir + "/" + modes_base + ".csv", modes_csv.str());
  for (int o = 0; o < torques; ++o) {
    const Spectrogram s = ComputeSpectrogram(history, o, max_hz, 241, spec.samples_per_revolution);
    const std::string name = net.outputs[o].name;
    const std::string wbase = "runup_waterfall_" + name + "_" + v.label;
    std::ostringstream w;
    w << "speed_rpm,frequency_hz,amplitude\n";  // gnuplot's grid: one blank line per window
    double peak = 0;
    for (std::size_t i = 0; i < s.speed_rpm.size(); ++i) {
      for (std::size_t j = 0; j < s.frequency_hz.size(); ++j) {
        w << FormatNumber(s.speed_rpm[i]) << "," << FormatNumber(s.frequency_hz[j]) << ","
          << FormatNumber(s.amplitude[i][j]) << "\n";
        peak = std::max(peak, s.amplitude[i][j]);
      }
      w << "\n";
    }
    WriteFileAtomic(dir + "/" + wbase + ".csv", w.str());
    std::ostringstream wp;
    wp << "set title '" << title << ": " << name << "' noenhanced\n"
       << "set xlabel 'engine speed [rpm]'\nset ylabel 'frequency [Hz]'\n"
       << "set cblabel 'amplitude [N·m]'\nset logscale cb\n"
       << "set cbrange [" << std::max(peak * 1e-3, 1e-300) << ":" << std::max(peak, 1e-300)
       << "]\nset palette defined (0 '#000004', 1 '#3b0f70', 2 '#8c2981', 3 '#de4968', "
          "4 '#fe9f6d', 5 '#fcfdbf')\n"
       << "set xrange [" << std::min(s.speed_rpm.front(), s.speed_rpm.back()) << ":"
       << std::max(s.speed_rpm.front(), s.speed_rpm.back()) << "]\n"
       << "set yrange [0:" << max_hz << "]\nset datafile separator ','\nset view map\n"
       << "set pm3d map corners2color c1\nunset key\n";
    // The orders as thin white rays, named at the top speed.
    for (double q : orders)
      wp << "set label '" << FormatNumber(q) << "×' at " << top << ","
         << std::min(q * top / 60.0, max_hz) << " left offset 0.5,0 tc rgb '#404040' front\n";
    // The natural frequencies named near the low-speed edge, where the order labels are not;
    // a label that would overlap the one below it moves along the axis (three places).
    const auto& speeds = campbell.speeds_rpm;
    const std::size_t lowest = std::min_element(speeds.begin(), speeds.end()) - speeds.begin();
    const double low = std::min(s.speed_rpm.front(), s.speed_rpm.back());
    const double span = std::abs(s.speed_rpm.back() - s.speed_rpm.front());
    std::vector<double> below(3, -INFINITY);  // the last label's frequency at each place
    for (std::size_t k = 0; k < campbell.modes.size(); ++k) {
      const double f = campbell.frequencies_hz[k][lowest];
      if (campbell.modes[k].rigid_body || !(f < max_hz)) continue;
      std::size_t place = 0;
      while (place < below.size() && f - below[place] < 0.04 * max_hz) ++place;
      if (place == below.size()) continue;  // no room: the line stays, unnamed
      below[place] = f;
      wp << "set label 'mode " << k + 1 << ", " << FormatNumber(std::round(f * 10) / 10)
         << " Hz' at " << low + 0.22 * span * place << "," << f
         << " left offset 0.5,0.6 tc rgb '#c0c0c0' front\n";
    }
    wp << "splot '" << wbase << ".csv' using 1:2:($3 > 0 ? $3 : 1e-300) skip 1 with pm3d";
    for (double q : orders)
      wp << ", '+' using 1:(" << q << "*$1/60):(1) with lines lc rgb '#ffffff' dt 2 lw 1";
    for (std::size_t k = 0; k < campbell.modes.size(); ++k)
      if (!campbell.modes[k].rigid_body)
        wp << ", '" << modes_base << ".csv' using 1:" << k + 2
           << ":(1) skip 1 with lines lc rgb '#a0a0a0' lw 1";
    wp << "\n";
    RenderPlot(dir, wbase, wp.str());
  }
}

}  // namespace

int RunUp(const Analysis& setup, const std::string& ramp, const std::string& orders_text,
          const std::string& out) {
  const Model& model = *setup.model;
  RunUpView v;
  v.spec = ParseRamp(ramp);
  std::vector<int> signals = CouplingSignals(model);
  v.torques = static_cast<int>(signals.size());
  for (const auto& p : model.spec().pendulums)
    signals.push_back(model.FindSignal(p.name + ".angle"));
  v.net = model.Assemble(setup.parameters.data(), signals);
  v.orders = ParseOrders(orders_text, v.net);
  const auto progress = ProgressLine(model.name() + " run-up");
  try {
    v.history = SimulateRunUp(v.net, model.FrameInertia(setup.parameters.data()), v.spec,
                              setup.solver.integrator_tolerance, progress);
  } catch (const std::invalid_argument& e) {
    // What SimulateRunUp refuses is the model's or the ramp's to fix (exit 2), not a failure.
    throw UsageError("--runup", e.what());
  }
  progress(1.0);
  if (v.history.settle_change > 1e-8)
    std::cerr << "warning: the motion at " << FormatNumber(v.spec.from_rpm)
              << " rpm did not repeat after " << v.history.settle_periods
              << " forcing periods (change " << std::setprecision(2) << v.history.settle_change
              << std::setprecision(6)
              << " per period): the run-up starts from where that march stopped\n";
  for (double per_alpha : v.history.engine_torque_per_acceleration)
    std::cerr << "(a free network: its engine torque grows by "
              << FormatNumber(std::round(per_alpha * v.spec.Acceleration() * 10) / 10)
              << " N·m to accelerate it along the ramp)\n";
  v.dir = out.empty() ? ResultsDir(model) : out;
  v.label = FormatNumber(v.spec.from_rpm) + "-" + FormatNumber(v.spec.to_rpm) + "rpm_" +
            FormatNumber(v.spec.duration_s) + "s_" + ScenarioLabel(setup.scenario);
  v.title = model.name() + ": run-up " + FormatNumber(v.spec.from_rpm) + " → " +
            FormatNumber(v.spec.to_rpm) + " rpm in " + FormatNumber(v.spec.duration_s) + " s (" +
            ScenarioLabel(setup.scenario) + ")";
  WriteHistory(v);
  const std::vector<OrderCuts> cuts = WriteOrderCuts(v);
  WriteWaterfalls(v, cuts[0].speed_rpm);
  std::cerr << "wrote " << v.dir << "/runup_" << v.label << ".csv, runup_orders_" << v.label
            << ".csv and runup_waterfall_*_" << v.label << ".csv, with their plots\n";
  return 0;
}

}  // namespace torsion::app
