#include "frequency_response_view.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "plots.hpp"
#include "torsion/frequency_response.hpp"

namespace torsion::app {
namespace {

// Where a sweep lands when it falls off the branch at a fold: the other stable part of the
// branch at the fold's speed (its points i − 1, i bracket it), or −1 if there is none.
int JumpTarget(const FrequencyResponse& r, const Fold& fold) {
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    const auto &a = r.points[i - 1], &b = r.points[i];
    const bool near_fold =
        static_cast<int>(i) >= fold.after_point - 1 && static_cast<int>(i) <= fold.after_point + 1;
    if (near_fold || !a.stable || !b.stable) continue;
    if ((a.speed_rpm - fold.speed_rpm) * (b.speed_rpm - fold.speed_rpm) <= 0)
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

}  // namespace

int FrequencyResponseView(const Analysis& setup, const std::string& dir) {
  const Model& model = *setup.model;
  if (setup.protocol.kind != Protocol::Kind::kSteady)
    throw UsageError("--continuation",
                     "traces the periodic steady state: it needs the steady protocol "
                     "(--protocol steady, or protocol: {kind: steady} in the model)");
  if (model.speed_dependent())
    throw UsageError("--continuation",
                     "a model with centrifugal pendulums or torque tables changes its network "
                     "with the speed, which the continuation does not follow: --sweep alone");
  RequireForcedAnalysis(setup);
  const Network net = model.Assemble(setup.parameters.data(), CouplingSignals(model));
  ContinuationOptions options;
  options.from_rpm = setup.speeds.from_rpm;
  options.to_rpm = setup.speeds.to_rpm;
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
  std::ostringstream csv;
  csv << "speed_rpm";
  for (const auto& o : net.outputs) csv << "," << o.name << "_std";
  csv << ",stable,fold,period_doubling,floquet_max,newton_iterations\n";
  for (const auto& p : r.points) {
    csv << FormatNumber(p.speed_rpm);
    for (const auto& s : p.stats) csv << "," << FormatNumber(s.std);
    csv << "," << p.stable << "," << p.fold << "," << p.period_doubling << ","
        << FormatNumber(p.floquet_max) << "," << p.newton_iterations << "\n";
  }
  WriteFileAtomic(dir + "/" + base + ".csv", csv.str());

  // The coupling torques' std against speed, like the sweep's plot.
  std::ostringstream plot;
  plot << "set title '" << model.name() << ": frequency response by continuation"
       << (setup.scenario.empty() ? "" : " (scenario " + setup.scenario + ")") << "' noenhanced\n"
       << "set xlabel 'engine speed [rpm]'\nset ylabel 'std of torque [N·m]'\nset logscale y\n"
       << "set xrange [" << FormatNumber(options.from_rpm) << ":" << FormatNumber(options.to_rpm)
       << "]\nset key inside top right opaque box\n";
  int unstable = 0, doublings = 0;
  for (const auto& p : r.points) unstable += !p.stable, doublings += p.period_doubling;
  std::vector<std::string> series;
  for (std::size_t o = 0; o < net.outputs.size(); ++o) {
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
    for (const auto& fold : r.folds) {
      const int target = JumpTarget(r, fold);
      if (target < 0) continue;
      plot << "set arrow from " << FormatNumber(fold.speed_rpm) << ","
           << FormatNumber(fold.stats[o].std) << " to " << FormatNumber(fold.speed_rpm) << ","
           << FormatNumber(StdAt(r, target, static_cast<int>(o), fold.speed_rpm))
           << " head filled size screen 0.012,20 lw 1.5 " << colour << "\n";
    }
  }
  if (unstable > 0) series.push_back("NaN with lines lw 2 dt 2 lc rgb 'black' title 'unstable'");
  if (!r.folds.empty()) {
    plot << "$folds << EOD\n";
    for (const auto& fold : r.folds)
      for (const auto& s : fold.stats)
        plot << FormatNumber(fold.speed_rpm) << "," << FormatNumber(s.std) << "\n";
    plot << "EOD\n";
    series.push_back(
        "$folds using 1:2 with points pt 7 ps 1.3 lc rgb 'black' title 'fold (arrow: the jump "
        "of a sweep)'");
  }
  if (doublings > 0) {
    plot << "$doublings << EOD\n";
    for (const auto& p : r.points)
      if (p.period_doubling)
        for (const auto& s : p.stats)
          plot << FormatNumber(p.speed_rpm) << "," << FormatNumber(s.std) << "\n";
    plot << "EOD\n";
    series.push_back(
        "$doublings using 1:2 with points pt 6 ps 1.6 lw 2 lc rgb 'black' title 'period "
        "doubling'");
  }
  plot << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) plot << (i ? ", " : "") << series[i];
  plot << "\n";
  RenderPlot(dir, base, plot.str());

  std::cerr << "frequency response: " << r.points.size() << " points, " << unstable << " unstable, "
            << r.folds.size() << " fold(s)";
  for (std::size_t i = 0; i < r.folds.size(); ++i)
    std::cerr << (i ? ", " : " at ") << std::fixed << std::setprecision(2) << r.folds[i].speed_rpm
              << std::defaultfloat << " rpm";
  std::cerr << ", " << doublings << " period doubling(s)\n";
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
