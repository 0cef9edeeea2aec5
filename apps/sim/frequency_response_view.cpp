#include "frequency_response_view.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "modal_views.hpp"
#include "plots.hpp"
#include "torsion/frequency_response.hpp"

namespace torsion::app {
namespace {

// Where a sweep lands when it falls off the branch at a fold: the other stable part of the
// branch at the fold's speed (its points i − 1, i bracket it), or −1 if there is none.
int JumpTarget(const FrequencyResponse& r, const Bifurcation& fold) {
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    const auto &a = r.points[i - 1], &b = r.points[i];
    const bool near_fold =
        static_cast<int>(i) >= fold.after_point - 1 && static_cast<int>(i) <= fold.after_point + 1;
    if (near_fold || !a.stable || !b.stable) continue;
    if ((a.speed_rpm - fold.at.speed_rpm) * (b.speed_rpm - fold.at.speed_rpm) <= 0)
      return static_cast<int>(i);
  }
  return -1;
}

double StdAt(const FrequencyResponse& r, int i, int output, double rpm) {
  const auto &a = r.points[i - 1], &b = r.points[i];
  const double u =
      b.speed_rpm == a.speed_rpm ? 0.0 : (rpm - a.speed_rpm) / (b.speed_rpm - a.speed_rpm);
  return a.stats[output].std + u * (b.stats[output].std - a.stats[output].std);
}

// One signal's branch as gnuplot data blocks of its stable and of its unstable stretches, each
// stretch ending on the next one's first point (so the solid and the dashed lines meet).
void WriteBlocks(const FrequencyResponse& r, int output, const std::string& name,
                 std::ostream& plot) {
  for (const bool stable : {true, false}) {
    plot << "$" << name << (stable ? "_stable" : "_unstable") << " << EOD\n";
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      if (r.points[i].stable != stable) continue;
      const std::size_t first = i;
      while (i + 1 < r.points.size() && r.points[i + 1].stable == stable) ++i;
      for (std::size_t k = first; k <= std::min(i + 1, r.points.size() - 1); ++k)
        plot << FormatNumber(r.points[k].speed_rpm) << ","
             << FormatNumber(r.points[k].stats[output].std) << "\n";
      plot << "\n";
    }
    plot << "EOD\n";
  }
}

// frequency_response.csv: a row per point of the branch, and a row per located bifurcation
// between the two points that bracket it (its `bifurcation` cell named, the points' empty).
// The part Re(Y·e^{iqφ_e}) as amplitude·sin(q·φ_e + phase), the model's and orders.csv's form.
double Amplitude(std::complex<double> y) { return std::abs(y); }
double Phase(std::complex<double> y) { return std::arg(std::complex<double>(0.0, 1.0) * y); }

std::string ResponseCsv(const Model& model, const Network& net, const FrequencyResponse& r,
                        const std::vector<double>& orders) {
  std::ostringstream csv;
  csv << "speed_rpm";
  for (const auto& o : net.outputs) csv << "," << o.name << "_std," << o.name << "_mean";
  for (const auto& o : net.outputs)
    for (double q : orders)
      csv << "," << o.name << "_order_" << FormatNumber(q) << "_amplitude," << o.name << "_order_"
          << FormatNumber(q) << "_phase";
  csv << ",stable,fold,period_doubling,floquet_max,newton_iterations,neimark_sacker,bifurcation";
  for (int k = 1; k <= kShownMultipliers; ++k) csv << ",mu" << k << "_abs,mu" << k << "_arg";
  for (const auto& state : {"angle", "speed"})
    for (const auto& node : model.dof_names()) csv << ",start_" << node << "." << state;
  csv << "\n";
  auto row = [&](const ResponsePoint& p, const std::string& bifurcation) {
    csv << FormatNumber(p.speed_rpm);
    for (const auto& s : p.stats) csv << "," << FormatNumber(s.std) << "," << FormatNumber(s.mean);
    for (Eigen::Index o = 0; o < p.order_parts.rows(); ++o)
      for (Eigen::Index q = 0; q < p.order_parts.cols(); ++q)
        csv << "," << FormatNumber(Amplitude(p.order_parts(o, q))) << ","
            << FormatNumber(Phase(p.order_parts(o, q)));
    csv << "," << p.stable << "," << p.fold << "," << p.period_doubling << ","
        << FormatNumber(p.floquet_max) << "," << p.newton_iterations << "," << p.neimark_sacker
        << "," << bifurcation;
    for (int k = 0; k < kShownMultipliers; ++k) {
      if (k < static_cast<int>(p.multipliers.size()))
        csv << "," << FormatNumber(std::abs(p.multipliers[k])) << ","
            << FormatNumber(std::arg(p.multipliers[k]));
      else
        csv << ",,";
    }
    for (Eigen::Index i = 0; i < p.start.size(); ++i) csv << "," << FormatNumber(p.start(i));
    csv << "\n";
  };
  std::size_t next = 0;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    for (; next < r.bifurcations.size() && r.bifurcations[next].after_point == static_cast<int>(i);
         ++next)
      row(r.bifurcations[next].at, r.bifurcations[next].Name());
    row(r.points[i], "");
  }
  return csv.str();
}

// --continuation --json: the points as arrays along the branch, each bifurcation an object.
nlohmann::ordered_json ResponseJson(const Analysis& setup, const Network& net,
                                    const FrequencyResponse& r, const std::vector<double>& orders) {
  nlohmann::ordered_json out;
  out["model"] = setup.model->name();
  out["scenario"] = ScenarioLabel(setup.scenario);
  auto point = [&](const ResponsePoint& p, nlohmann::ordered_json& into) {
    into["speed_rpm"].push_back(p.speed_rpm);
    into["stable"].push_back(p.stable);
    into["floquet_max"].push_back(p.floquet_max);
    for (std::size_t o = 0; o < net.outputs.size(); ++o) {
      into["std"][net.outputs[o].name].push_back(p.stats[o].std);
      for (std::size_t q = 0; q < orders.size(); ++q) {
        auto& order = into["orders"][FormatNumber(orders[q])][net.outputs[o].name];
        const std::complex<double> y = p.order_parts(o, q);
        order["amplitude"].push_back(Amplitude(y));
        order["phase"].push_back(Phase(y));
      }
    }
  };
  nlohmann::ordered_json points;
  for (const auto& p : r.points) point(p, points);
  out["points"] = points;
  out["bifurcations"] = nlohmann::ordered_json::array();
  for (const auto& b : r.bifurcations) {
    nlohmann::ordered_json one = {
        {"kind", b.Name()}, {"speed_rpm", b.at.speed_rpm}, {"floquet_max", b.at.floquet_max}};
    for (std::size_t o = 0; o < net.outputs.size(); ++o)
      one["std"][net.outputs[o].name] = b.at.stats[o].std;
    out["bifurcations"].push_back(one);
  }
  out["complete"] = r.complete;
  if (!r.complete) out["ended"] = r.ended;
  return out;
}

}  // namespace

int FrequencyResponseView(const Analysis& setup, const std::string& orders_text, bool descending,
                          bool json, const std::string& dir) {
  const Model& model = *setup.model;
  if (setup.protocol.kind != Protocol::Kind::kSteady)
    throw UsageError("--continuation",
                     "traces the periodic steady state: it needs the steady protocol "
                     "(--protocol steady, or protocol: {kind: steady} in the model)");
  RequireForcedAnalysis(setup);
  // Every signal of the model (its outputs in the order of its signal names).
  std::vector<int> signals(model.signal_names().size());
  for (std::size_t i = 0; i < signals.size(); ++i) signals[i] = static_cast<int>(i);
  const Network net = model.Assemble(setup.parameters.data(), signals);
  ContinuationOptions options;
  if (!orders_text.empty()) options.orders = ParseOrders(orders_text, net);
  options.from_rpm = descending ? setup.speeds.to_rpm : setup.speeds.from_rpm;
  options.to_rpm = descending ? setup.speeds.from_rpm : setup.speeds.to_rpm;
  int traced = 0;
  options.on_point = [&traced](const ResponsePoint& p) {
    if (++traced % 20 == 0)
      std::cerr << "\rcontinuation: " << traced << " points, at " << static_cast<int>(p.speed_rpm)
                << " rpm   " << std::flush;
  };
  FrequencyResponse r;
  try {
    r = TraceFrequencyResponse(net, options);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--continuation", e.what());
  }
  if (traced >= 20) std::cerr << "\r" << std::string(48, ' ') << "\r";

  const std::string base = "frequency_response";
  WriteFileAtomic(dir + "/" + base + ".csv", ResponseCsv(model, net, r, options.orders));
  if (json) std::cout << ResponseJson(setup, net, r, options.orders).dump(2) << "\n";

  // The coupling torques' std against speed, like the sweep's plot.
  std::ostringstream plot;
  plot << "set title '" << model.name() << ": frequency response by continuation"
       << (setup.scenario.empty() ? "" : " (scenario " + setup.scenario + ")") << "' noenhanced\n"
       << "set xlabel 'engine speed [rpm]'\nset ylabel 'std of torque [N·m]'\nset logscale y\n"
       << "set xrange [" << FormatNumber(setup.speeds.from_rpm) << ":"
       << FormatNumber(setup.speeds.to_rpm) << "]\nset key inside top right opaque box\n";
  int unstable = 0;
  for (const auto& p : r.points) unstable += !p.stable;
  const std::vector<Bifurcation> folds = r.Of(Bifurcation::Kind::kFold);
  std::vector<std::string> series;
  for (const int o : CouplingSignals(model)) {
    const std::string block = "s" + std::to_string(o);
    WriteBlocks(r, static_cast<int>(o), block, plot);
    const std::string colour = CurveColour(static_cast<int>(o));
    if (unstable < static_cast<int>(r.points.size()))
      series.push_back("$" + block + "_stable using 1:2 with lines lw 2 " + colour + " title '" +
                       net.outputs[o].name + "' noenhanced");
    if (unstable > 0)
      series.push_back("$" + block + "_unstable using 1:2 with lines lw 2 dt 2 " + colour +
                       " notitle");
    // A sweep falls off the branch at a fold and jumps to the other stable part.
    for (const auto& fold : folds) {
      const int target = JumpTarget(r, fold);
      if (target < 0) continue;
      plot << "set arrow from " << FormatNumber(fold.at.speed_rpm) << ","
           << FormatNumber(fold.at.stats[o].std) << " to " << FormatNumber(fold.at.speed_rpm) << ","
           << FormatNumber(StdAt(r, target, o, fold.at.speed_rpm))
           << " head filled size screen 0.012,20 lw 1.5 " << colour << "\n";
    }
  }
  if (unstable > 0) series.push_back("NaN with lines lw 2 dt 2 lc rgb 'black' title 'unstable'");
  // The bifurcations as points on every coupling's curve, a legend entry per kind.
  using Kind = Bifurcation::Kind;
  for (const auto& [kind, style, title] :
       {std::tuple{Kind::kFold, "pt 7 ps 1.3", "fold (arrow: the jump of a sweep)"},
        std::tuple{Kind::kPeriodDoubling, "pt 6 ps 1.6 lw 2", "period doubling"},
        std::tuple{Kind::kNeimarkSacker, "pt 4 ps 1.4 lw 2", "Neimark–Sacker (torus)"}}) {
    const std::vector<Bifurcation> found = r.Of(kind);
    if (found.empty()) continue;
    const std::string block = "$" + found[0].Name();
    plot << block << " << EOD\n";
    for (const auto& b : found)
      for (const int o : CouplingSignals(model))
        plot << FormatNumber(b.at.speed_rpm) << "," << FormatNumber(b.at.stats[o].std) << "\n";
    plot << "EOD\n";
    series.push_back(block + " using 1:2 with points " + style + " lc rgb 'black' title '" + title +
                     "'");
  }
  plot << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) plot << (i ? ", " : "") << series[i];
  plot << "\n";
  RenderPlot(dir, base, plot.str());

  std::cerr << "frequency response: " << r.points.size() << " points, " << unstable << " unstable";
  for (const auto kind : {Kind::kFold, Kind::kPeriodDoubling, Kind::kNeimarkSacker}) {
    const std::vector<Bifurcation> found = r.Of(kind);
    Bifurcation named;
    named.kind = kind;
    std::cerr << ", " << found.size() << " " << named.Name() << "(s)";
    for (std::size_t i = 0; i < found.size(); ++i)
      std::cerr << (i ? ", " : " at ") << FormatNumber(found[i].at.speed_rpm) << " rpm";
  }
  std::cerr << "\n";
  std::cerr << "wrote " << dir << "/" << base << ".csv and " << base << ".png\n";
  if (!r.complete) {
    std::cerr << "warning: the branch stopped at "
              << FormatNumber(r.points.empty() ? options.from_rpm : r.points.back().speed_rpm)
              << " rpm: " << r.ended << "\n";
    return 1;
  }
  return 0;
}

}  // namespace torsion::app
