// torsion-sim: evaluate one design of a model — objectives, modes, speed sweeps, time histories.
// Command-line contract: docs/guide/programs.md ("torsion-sim"), every flag in
// docs/reference/cli.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app_support.hpp"
#include "interrupt_cleanup.hpp"
#include "sim/excitation_view.hpp"
#include "sim/frequency_response_view.hpp"
#include "sim/modal_views.hpp"
#include "sim/order_response_view.hpp"
#include "sim/runup_view.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/model_io.hpp"
#include "torsion/periodic_orbit.hpp"
#include "torsion/response_solver.hpp"
#include "torsion/time_history.hpp"

namespace {

using namespace torsion;
using app::FormatNumber;

nlohmann::ordered_json DesignJson(const Analysis& setup) {
  nlohmann::ordered_json design;
  const auto& space = setup.model->design_space();
  for (int i = 0; i < space.size(); ++i) design[space.names[i]] = setup.parameters[i];
  return design;
}

// How many speeds' steady states are periodic, subharmonic and aperiodic orbits.
std::array<int, 3> OrbitCounts(const std::vector<OrbitStatus>& orbits) {
  std::array<int, 3> counts{0, 0, 0};
  for (const auto& o : orbits) ++counts[static_cast<int>(o.kind)];
  return counts;
}

// The means `mean: balance` gave its torques at the grid's lowest speed, by name.
std::vector<std::pair<std::string, double>> BalancedMeans(const Analysis& setup) {
  const Network net =
      setup.model->Assemble(setup.parameters.data(), {}).AtSpeed(setup.speeds.from_rpm);
  std::vector<std::pair<std::string, double>> means;
  for (const auto& t : setup.model->spec().torques)
    if (t.balance) means.emplace_back(t.name, net.balanced_means[means.size()]);
  return means;
}

int Evaluate(const Analysis& setup, bool json) {
  const Evaluator evaluator = setup.MakeEvaluator();
  const std::vector<double> design = setup.Design();
  std::vector<double> values(evaluator.objective_count());
  const auto workspace = evaluator.MakeWorkspace();
  const EvalStatus status = evaluator.Evaluate(design.data(), values.data(), *workspace);
  const auto names = evaluator.objective_names();
  if (json) {
    nlohmann::ordered_json out;
    out["model"] = setup.model->name();
    out["scenario"] = setup.scenario;
    out["protocol"] = ToString(setup.protocol.kind);
    if (setup.protocol.kind == Protocol::Kind::kTransient) {
      out["window_s"] = {setup.protocol.start_s,
                         setup.protocol.start_s + setup.protocol.duration_s};
    }
    out["speeds"] = {setup.speeds.from_rpm, setup.speeds.to_rpm, setup.speeds.points};
    out["design"] = DesignJson(setup);
    nlohmann::ordered_json objectives;
    for (std::size_t i = 0; i < names.size(); ++i) objectives[names[i]] = values[i];
    out["objectives"] = objectives;
    out["status"] = ToString(status);
    // Periodic orbits (the steady protocol with coupling laws): the speeds of each kind, as
    // the evaluation found them.
    const auto* orbits = workspace->solver->speed_statuses();
    if (status == EvalStatus::kOk && orbits && !orbits->empty()) {
      const auto counts = OrbitCounts(*orbits);
      out["orbits"] = {
          {"periodic", counts[0]}, {"subharmonic", counts[1]}, {"aperiodic", counts[2]}};
    }
    for (const auto& [name, mean] : BalancedMeans(setup)) out["balanced_means"][name] = mean;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << setup.model->name() << ", scenario " << app::ScenarioLabel(setup.scenario)
              << ", protocol " << ToString(setup.protocol.kind);
    if (setup.protocol.kind == Protocol::Kind::kTransient)
      std::cout << " [" << setup.protocol.start_s << ", "
                << setup.protocol.start_s + setup.protocol.duration_s << "] s";
    std::cout << ", " << setup.speeds.points << " speeds " << setup.speeds.from_rpm << "–"
              << setup.speeds.to_rpm << " rpm\n";
    const auto& space = setup.model->design_space();
    for (int i = 0; i < space.size(); ++i)
      std::cout << "  " << std::setw(6) << std::left << space.names[i] << " = "
                << setup.parameters[i] << "\n";
    for (const auto& [name, mean] : BalancedMeans(setup))
      std::cout << "  " << name << ": mean balanced to " << FormatNumber(mean) << " N·m\n";
    for (std::size_t i = 0; i < names.size(); ++i)
      std::cout << "  " << std::setw(6) << std::left << names[i] << " = " << std::setprecision(8)
                << values[i] << "\n";
    if (status != EvalStatus::kOk) std::cout << "  status: " << ToString(status) << "\n";
  }
  return status == EvalStatus::kOk ? 0 : 1;
}

std::string OutDir(const std::string& out, const Analysis& setup) {
  return out.empty() ? app::ResultsDir(*setup.model) : out;
}

// A pendulum's swing beyond what its linearization holds to
// (docs/guide/speed-dependent-physics.md: 1.6% at 0.3 rad, growing as its square), warned with the
// largest swing and where: the results there are approximate.
constexpr double kPendulumLinearSwing = 0.3;  // [rad], amplitude

void WarnOfLargeSwings(const Model& model, const std::vector<double>& speeds,
                       const std::vector<std::vector<SignalStats>>& stats) {
  for (const auto& p : model.spec().pendulums) {
    const int s = model.FindSignal(p.name + ".angle");
    std::size_t worst = 0;
    for (std::size_t i = 0; i < speeds.size(); ++i)
      if (stats[s][i].std > stats[s][worst].std) worst = i;
    // A harmonic swing of std σ has the amplitude √2·σ.
    const double amplitude = std::sqrt(2.0) * stats[s][worst].std;
    if (!(amplitude > kPendulumLinearSwing)) continue;
    std::ostringstream message;
    message.precision(2);
    message << "the pendulum swings " << amplitude << " rad (std " << stats[s][worst].std
            << " rad) at " << app::FormatNumber(speeds[worst]) << " rpm, beyond the "
            << kPendulumLinearSwing
            << " rad to which its linearization holds to 1.6%: its results there are "
               "approximate (the full kinematics swing less)";
    std::cerr << "warning: " << LocatedText(p.mark, "pendulums." + p.name, message.str()) << "\n";
  }
}

// --sweep --json: what sweep_<scenario>.csv holds, as arrays over the speeds.
nlohmann::ordered_json SweepJson(const Analysis& setup, const std::vector<double>& speeds,
                                 const std::vector<std::vector<SignalStats>>& stats,
                                 const std::vector<OrbitStatus>& orbits) {
  nlohmann::ordered_json out;
  out["model"] = setup.model->name();
  out["scenario"] = app::ScenarioLabel(setup.scenario);
  out["protocol"] = ToString(setup.protocol.kind);
  out["speeds_rpm"] = speeds;
  const auto& names = setup.model->signal_names();
  for (std::size_t s = 0; s < stats.size(); ++s) {
    std::vector<double> std_dev, mean;
    for (const auto& one : stats[s]) std_dev.push_back(one.std), mean.push_back(one.mean);
    out["signals"][names[s]] = {{"std", std_dev}, {"mean", mean}};
  }
  if (orbits.empty()) return out;
  nlohmann::ordered_json o;
  for (const auto& orbit : orbits) {
    o["orbit"].push_back(orbit.Name());
    o["floquet_max"].push_back(orbit.floquet_max);  // NaN (aperiodic) is null
    o["newton_iterations"].push_back(orbit.newton_iterations);
    o["jump"].push_back(orbit.jump);
    o["settle_periods"].push_back(orbit.settle_periods);
    o["window_periods"].push_back(orbit.window_periods);
    o["window_tolerance"].push_back(orbit.window_tolerance);
  }
  out["orbits"] = o;
  return out;
}

int Sweep(const Analysis& setup, bool descending, bool json, const std::string& out) {
  const Evaluator evaluator = setup.MakeEvaluator();
  const std::vector<double> design = setup.Design();
  std::vector<int> signals;
  for (int i = 0; i < static_cast<int>(setup.model->signal_names().size()); ++i)
    signals.push_back(i);
  std::vector<OrbitStatus> orbits;
  const auto stats = evaluator.Sweep(design.data(), signals, &orbits, descending);
  std::vector<double> speeds = evaluator.speeds();
  if (descending) std::reverse(speeds.begin(), speeds.end());
  const auto& names = setup.model->signal_names();
  std::ostringstream csv;
  csv << "speed_rpm";
  for (int s : signals) csv << "," << names[s] << "_std," << names[s] << "_mean";
  // The steady protocol on a network with coupling laws: how each speed's orbit was found.
  if (!orbits.empty())
    csv << ",orbit,floquet_max,newton_iterations,jump,settle_periods,window_periods,"
           "window_tolerance";
  csv << "\n";
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    csv << FormatNumber(speeds[i]);
    for (std::size_t s = 0; s < signals.size(); ++s)
      csv << "," << FormatNumber(stats[s][i].std) << "," << FormatNumber(stats[s][i].mean);
    if (!orbits.empty()) {
      const OrbitStatus& o = orbits[i];
      csv << "," << o.Name() << ","
          << (std::isnan(o.floquet_max) ? "" : FormatNumber(o.floquet_max)) << ","
          << o.newton_iterations << "," << o.jump << "," << o.settle_periods << ","
          << o.window_periods << "," << FormatNumber(o.window_tolerance);
    }
    csv << "\n";
  }
  WarnOfLargeSwings(*setup.model, speeds, stats);
  if (!orbits.empty()) {
    const auto counts = OrbitCounts(orbits);
    std::cerr << "steady state: " << counts[0] << " periodic, " << counts[1] << " subharmonic, "
              << counts[2] << " aperiodic speeds\n";
  }
  const std::string dir = OutDir(out, setup);
  const std::string base = "sweep_" + app::ScenarioLabel(setup.scenario);
  app::WriteFileAtomic(dir + "/" + base + ".csv", csv.str());
  if (json) std::cout << SweepJson(setup, speeds, stats, orbits).dump(2) << "\n";
  // Like the paper's Figures 4–5: std of each coupling torque against engine speed.
  std::ostringstream plot;
  plot << "set title '" << setup.model->name() << ": std of coupling torques ("
       << ToString(setup.protocol.kind) << ", scenario " << app::ScenarioLabel(setup.scenario)
       << ")' noenhanced\n"
       << "set xlabel 'engine speed [rpm]'\nset ylabel 'std of torque [N·m]'\nset logscale y\n"
       << "plot ";
  bool first = true;
  for (int s : app::CouplingSignals(*setup.model)) {
    const int column = 2 + 2 * s;
    plot << (first ? "" : ", ") << "'" << base << ".csv' using 1:" << column
         << " skip 1 with lines lw 2 title '" << names[s] << "' noenhanced";
    first = false;
  }
  // The speeds whose steady state is no period-1 orbit, marked on every curve.
  if (!orbits.empty()) {
    const int kind = 2 + 2 * static_cast<int>(signals.size());
    bool titled = false;
    for (int s : app::CouplingSignals(*setup.model)) {
      const int column = 2 + 2 * s;
      plot << ", '" << base << ".csv' using 1:(strstrt(strcol(" << kind
           << "),'subharmonic') ? column(" << column
           << ") : NaN) skip 1 with points pt 8 ps 1.2 lc rgb 'black' "
           << (titled ? "notitle" : "title 'subharmonic orbit'") << ", '" << base
           << ".csv' using 1:(strcol(" << kind << ") eq 'aperiodic' ? column(" << column
           << ") : NaN) skip 1 with points pt 2 ps 1.2 lc rgb 'red' "
           << (titled ? "notitle" : "title 'aperiodic (marched)'");
      titled = true;
    }
  }
  plot << "\n";
  app::RenderPlot(dir, base, plot.str());
  std::cerr << "wrote " << dir << "/" << base << ".csv and " << base << ".png\n";
  return 0;
}

// The hysteresis loops of a time history: torque against twist for every coupling with a law
// (the picture engineers look at first), twist from the angles of its two nodes.
void WriteLoops(const Analysis& setup, const Network& net, const TimeHistory& history,
                int angles_from, const std::string& dir, const std::string& base, double rpm) {
  std::ostringstream csv, plot;
  csv << "time_s";
  std::vector<int> laws;
  for (std::size_t o = 0; o < net.outputs.size(); ++o)
    if (net.outputs[o].law >= 0) laws.push_back(static_cast<int>(o));
  for (int o : laws) {
    const std::string coupling = net.outputs[o].name.substr(0, net.outputs[o].name.find('.'));
    csv << "," << coupling << ".twist_rad," << coupling << ".torque_Nm";
  }
  csv << "\n";
  // A node's angle in the history (0 for a shaft): the node angles follow the torques.
  const auto& nodes = setup.model->dof_names();
  auto angle = [&](const std::string& node, std::size_t i) {
    const auto it = std::find(nodes.begin(), nodes.end(), node);
    return it == nodes.end() ? 0.0 : history.outputs[angles_from + (it - nodes.begin())][i];
  };
  std::vector<const CouplingSpec*> couplings;
  for (int o : laws)
    for (const auto& c : setup.model->spec().couplings)
      if (c.name + ".torque" == net.outputs[o].name) couplings.push_back(&c);
  for (std::size_t i = 0; i < history.time_s.size(); ++i) {
    csv << FormatNumber(history.time_s[i]);
    for (std::size_t k = 0; k < laws.size(); ++k)
      csv << "," << FormatNumber(angle(couplings[k]->from, i) - angle(couplings[k]->to, i)) << ","
          << FormatNumber(history.outputs[laws[k]][i]);
    csv << "\n";
  }
  app::WriteFileAtomic(dir + "/" + base + ".csv", csv.str());
  plot << "set title '" << setup.model->name() << ": torque against twist at " << rpm
       << " rpm (scenario " << app::ScenarioLabel(setup.scenario) << ")' noenhanced\n"
       << "set xlabel 'twist [rad]'\nset ylabel 'torque [N·m]'\nplot ";
  for (std::size_t k = 0; k < laws.size(); ++k)
    plot << (k ? ", " : "") << "'" << base << ".csv' using " << 2 + 2 * k << ":" << 3 + 2 * k
         << " skip 1 with lines lw 1 title '" << net.outputs[laws[k]].name << "' noenhanced";
  plot << "\n";
  app::RenderPlot(dir, base, plot.str());
  std::cerr << "wrote " << dir << "/" << base << ".csv and " << base << ".png\n";
}

int Time(const Analysis& setup, double rpm, double end_s, double step_s, bool exact,
         const std::string& out) {
  const Model& model = *setup.model;
  // No balance of the mean torques needed: a time history starts from rest, and a free part
  // under a net mean torque accelerates as a whole, as under a step profile.
  const std::vector<int> signals = app::TimeHistorySignals(model);
  const int torques = static_cast<int>(app::CouplingSignals(model).size());
  const bool laws = model.physics() != NetworkPhysics::kLinear;
  const Network net = model.Assemble(setup.parameters.data(), signals);
  const auto progress = app::ProgressLine(model.name() + " time history");
  const TimeHistory history = SimulateAnyNetwork(
      net, rpm, end_s, step_s, setup.solver.integrator_tolerance, exact, progress);
  progress(1.0);
  std::ostringstream csv;
  csv << "time_s";
  for (int o = 0; o < torques; ++o) csv << "," << net.outputs[o].name;
  csv << "\n";
  for (std::size_t i = 0; i < history.time_s.size(); ++i) {
    csv << FormatNumber(history.time_s[i]);
    for (int o = 0; o < torques; ++o) csv << "," << FormatNumber(history.outputs[o][i]);
    csv << "\n";
  }
  const std::string dir = OutDir(out, setup);
  std::ostringstream suffix;
  suffix << rpm << "rpm_" << app::ScenarioLabel(setup.scenario);
  const std::string base = "time_" + suffix.str();
  app::WriteFileAtomic(dir + "/" + base + ".csv", csv.str());
  // Like the paper's Figure 6: the coupling torques against time from zero relative state.
  std::ostringstream plot;
  plot << "set title '" << model.name() << ": torques at " << rpm << " rpm (scenario "
       << app::ScenarioLabel(setup.scenario) << ")' noenhanced\n"
       << "set xlabel 'time [s]'\nset ylabel 'torque [N·m]'\nplot ";
  for (int o = 0; o < torques; ++o)
    plot << (o ? ", " : "") << "'" << base << ".csv' using 1:" << o + 2
         << " skip 1 with lines lw 1.5 title '" << net.outputs[o].name << "' noenhanced";
  plot << "\n";
  app::RenderPlot(dir, base, plot.str());
  std::cerr << "wrote " << dir << "/" << base << ".csv and " << base << ".png\n";
  if (laws) WriteLoops(setup, net, history, torques, dir, "hysteresis_" + suffix.str(), rpm);
  return 0;
}

// The static characteristic of one coupling: its spring (stages, gap) against twist at rest,
// and with friction the band ± the sliding friction torque a slow cycle runs around.
int Law(const Analysis& setup, const std::string& coupling, const std::string& out) {
  const Model& model = *setup.model;
  const int signal = model.FindSignal(coupling + ".torque");
  if (signal < 0) {
    std::vector<std::string> names;
    for (const auto& c : model.spec().couplings) names.push_back(c.name);
    throw UsageError("--law", "no coupling '" + coupling + "'" + DidYouMean(coupling, names));
  }
  const Network net = model.Assemble(setup.parameters.data(), {signal});
  CouplingLaw law;
  if (net.outputs[0].law >= 0) {
    law = net.laws[net.outputs[0].law];
  } else {  // a linear coupling: its torque row is k on the twist
    const auto& angle = net.outputs[0].angle;
    const double k = std::max(angle.maxCoeff(), -angle.minCoeff());
    law.elastic = ElasticLaw::Make(SpringStages{{}, {k}}, SpringStages{{}, {k}}, 0.0, 0.0);
  }
  double reach = 0.05;
  for (double e : law.elastic.edges) reach = std::max(reach, 1.5 * std::abs(e));
  const double friction = law.friction.sliding();
  std::ostringstream csv;
  csv << "twist_rad,torque_Nm" << (friction > 0 ? ",sliding_up_Nm,sliding_down_Nm" : "") << "\n";
  const int points = 801;
  for (int i = 0; i < points; ++i) {
    const double x = -reach + 2 * reach * i / (points - 1);
    const double torque = law.elastic.Torque(x, 0.0);
    csv << FormatNumber(x) << "," << FormatNumber(torque);
    if (friction > 0)
      csv << "," << FormatNumber(torque + friction) << "," << FormatNumber(torque - friction);
    csv << "\n";
  }
  const std::string dir = OutDir(out, setup);
  const std::string base = "law_" + coupling + "_" + app::ScenarioLabel(setup.scenario);
  app::WriteFileAtomic(dir + "/" + base + ".csv", csv.str());
  std::ostringstream plot;
  plot << "set title '" << model.name() << ": coupling " << coupling
       << ", torque against twist at rest' noenhanced\n"
       << "set xlabel 'twist [rad]'\nset ylabel 'torque [N·m]'\nset grid\nplot '" << base
       << ".csv' using 1:2 skip 1 with lines lw 2 title 'spring'";
  if (friction > 0)
    plot << ", '' using 1:3 skip 1 with lines dt 2 title 'sliding, twist growing', '' using 1:4 "
            "skip 1 with lines dt 2 title 'sliding, twist shrinking'";
  plot << "\n";
  app::RenderPlot(dir, base, plot.str());
  std::cerr << "wrote " << dir << "/" << base << ".csv and " << base << ".png\n";
  return 0;
}

// ---- The command line ------------------------------------------------------------------------

// What torsion-sim does: one action per run, chosen by its flag (none: evaluate the design).
enum class Action { kEvaluate, kModes, kCampbell, kSweep, kLaw, kRunUp, kTime, kExcitation };

// Each action's flag and the flags it takes besides the model options every action takes
// (MODEL, --scenario, --set): the one statement of which flag goes with which action. A flag
// given to an action that does not take it is refused, not ignored.
struct ActionFlags {
  Action action;
  const char* flag;  // "" for the evaluation
  std::vector<std::string> takes;
};
// The action as messages name it: its flag, or what the evaluation is.
constexpr const char* kEvaluationName =
    "an evaluation (no --modes, --campbell, --sweep, --law, --runup, --time or --excitation)";
std::string NameOf(const ActionFlags& row) { return *row.flag ? row.flag : kEvaluationName; }
const std::vector<ActionFlags>& Actions() {
  static const std::vector<ActionFlags> actions = {
      {Action::kModes, "--modes", {"--json", "--speed", "--linearize"}},
      {Action::kCampbell, "--campbell", {"--speeds", "--orders", "--json", "--out", "--linearize"}},
      {Action::kSweep,
       "--sweep",
       {"--protocol", "--duration", "--speeds", "--solver", "--tolerance", "--out",
        "--continuation", "--orders", "--json"}},
      {Action::kLaw, "--law", {"--out"}},
      {Action::kRunUp, "--runup", {"--solver", "--tolerance", "--orders", "--out"}},
      {Action::kTime,
       "--time",
       {"--duration", "--solver", "--tolerance", "--end", "--step", "--out"}},
      {Action::kExcitation, "--excitation", {"--speed", "--out"}},
      {Action::kEvaluate,
       "",
       {"--protocol", "--duration", "--speeds", "--solver", "--tolerance", "--json"}},
  };
  return actions;
}
// The flags that act on some actions only (the rows' `takes`).
const std::vector<std::string> kModifiers = {
    "--protocol", "--duration", "--speeds", "--solver", "--tolerance",    "--json",     "--out",
    "--end",      "--step",     "--orders", "--speed",  "--continuation", "--linearize"};

struct SimFlags {
  app::ModelOptions model;
  bool schema = false, json = false, modes = false, sweep = false, campbell = false;
  bool excitation = false;
  bool continuation = false;
  bool descending = false;  // --sweep with --speeds FROM:TO:POINTS, FROM > TO: swept down
  std::string orders, runup, law, out;
  std::string linearize = "operating-point";
  double modes_rpm = 0, time_rpm = 0, time_end = 0, time_step = 1e-3;
};

void AddFlags(CLI::App& cli, SimFlags& f) {
  f.model.AddTo(cli, /*model_required=*/false);  // --schema needs none
  cli.add_flag("--schema", f.schema, "Print the JSON Schema of the model format and exit");
  cli.add_flag("--json", f.json, "Print JSON on stdout and nothing else");
  cli.add_flag("--modes", f.modes, "Natural frequencies, damping ratios, mode shapes");
  cli.add_flag("--sweep", f.sweep, "std of every signal per speed (CSV + plot)");
  cli.add_flag("--continuation", f.continuation,
               "With --sweep and the steady protocol: trace the periodic orbit through the "
               "speed range by pseudo-arclength continuation, around the folds of a resonance "
               "that bends over (frequency_response.csv + plot)");
  cli.add_flag("--campbell", f.campbell,
               "Campbell diagram: natural frequencies, engine orders and their crossings in the "
               "speed range, with each mode's energy per node and coupling (CSV + plot)");
  cli.add_flag("--excitation", f.excitation,
               "Each engine's excitation per order: every cylinder's torque and their "
               "phase-summed torque (excitation.csv + bar plot), one cylinder over its cycle");
  cli.add_option("--linearize", f.linearize,
                 "With --modes or --campbell, for a model with coupling laws: where each law is "
                 "linearized — operating-point (the static state under the mean torque, each "
                 "law on the slope it sits on there) or first-stage (every law at its first "
                 "contact slope, gaps closed)")
      ->check(CLI::IsMember({"operating-point", "first-stage"}))
      ->capture_default_str();
  cli.add_option("--speed", f.modes_rpm,
                 "With --modes, for a model with centrifugal pendulums (whose modes change "
                 "with the speed), or with --excitation (the oscillating masses' torque grows "
                 "with its square): the engine speed [rpm] (default: the grid's lowest)")
      ->check(app::Within(1e-3, 1e5));
  cli.add_option(
      "--orders", f.orders,
      "With --campbell or --runup: the engine orders, a list (2,4,6) or FROM:TO:STEP (default: "
      "the orders of the model's torques); with --sweep (and --continuation): the orders whose "
      "responses to write, with coupling laws any whole multiple of the forcing's base order "
      "(orders.csv: amplitude and phase per speed, signal and order)");
  cli.add_option("--time", f.time_rpm, "Time history at this engine speed [rpm] (CSV + plot)")
      ->check(app::Within(1e-3, 1e5));
  cli.add_option("--end", f.time_end,
                 "With --time: end time [s] (default: the protocol's window end)")
      ->check(app::Within(1e-6, 1e4));
  cli.add_option("--step", f.time_step, "With --time: sampling step [s]")
      ->check(app::Within(1e-7, 10.0));
  cli.add_option(
      "--runup", f.runup,
      "Run-up (or run-down) FROM:TO:SECONDS [rpm, rpm, s]: time history, order cuts against the "
      "steady state and a waterfall of every coupling torque (CSV + plots); --orders picks the "
      "orders");
  cli.add_option("--out", f.out, "Results folder (default: results/<model>)");
  cli.add_option("--law", f.law,
                 "The static characteristic of a coupling: torque against twist (CSV + plot)");
}

// The action the flags choose, after refusing two actions at once and every flag the action
// does not take.
const ActionFlags& ChooseAction(const CLI::App& cli) {
  const ActionFlags* chosen = &Actions().back();
  for (const auto& row : Actions()) {
    if (!*row.flag || !cli.count(row.flag)) continue;
    if (*chosen->flag)
      throw UsageError(row.flag, std::string("choose one action: ") + chosen->flag + " and " +
                                     row.flag + " were both given");
    chosen = &row;
  }
  for (const auto& flag : kModifiers)
    if (cli.count(flag) &&
        std::find(chosen->takes.begin(), chosen->takes.end(), flag) == chosen->takes.end())
      throw UsageError(flag, "has no effect with " + NameOf(*chosen));
  return *chosen;
}

// The solvers each action can use, and --tolerance only where something is integrated.
void CheckSolver(const CLI::App& cli, Action action, const SimFlags& f, const Analysis& setup) {
  const Model& model = *setup.model;
  const std::string& solver = f.model.solver;
  if (action == Action::kRunUp && solver != "integrator" && solver != "auto")
    throw UsageError("--solver",
                     "a run-up is always integrated: --runup takes only --solver integrator "
                     "(or auto)");
  if (action == Action::kTime && solver != "integrator" && solver != "auto" && solver != "exact")
    throw UsageError("--solver",
                     "a time history is integrated (--solver integrator or auto) or, for a "
                     "linear model, in closed form (--solver exact)");
  if (action == Action::kTime && solver == "exact" && model.physics() != NetworkPhysics::kLinear)
    throw UsageError("--solver",
                     "the closed-form time history (--solver exact) needs a linear model; this "
                     "one has coupling laws: --solver integrator");
  if (action == Action::kTime && solver == "exact" &&
      model.FindFreeParts(setup.parameters.data()).count > 0)
    throw UsageError("--solver", ExactOnFreeNetwork());
  const bool integrates = (action == Action::kTime && solver != "exact") ||
                          action == Action::kRunUp ||
                          ((action == Action::kEvaluate || action == Action::kSweep) &&
                           ReadsIntegratorTolerance(setup.protocol, setup.solver, model.physics()));
  if (cli.count("--tolerance") && !integrates)
    throw UsageError("--tolerance",
                     "is the integrator's tolerance: it acts only when the model is integrated "
                     "(--solver integrator, --time, or auto on tanh or LuGre friction, whose "
                     "periodic orbits are integrated too)");
}

int Run(Action action, const SimFlags& f, const Analysis& setup) {
  if (action != Action::kModes && action != Action::kEvaluate)
    app::ClaimResultsFolder(OutDir(f.out, setup), *setup.model);
  const Linearization at =
      f.linearize == "first-stage" ? Linearization::kFirstStage : Linearization::kOperatingPoint;
  switch (action) {
    case Action::kModes:
      return app::Modes(
          setup,
          setup.ModesSpeed(f.modes_rpm > 0 ? std::optional<double>(f.modes_rpm) : std::nullopt,
                           "--speed"),
          at, f.json);
    case Action::kCampbell:
      setup.Require(AnalysisNeeds::Campbell(), "--campbell");
      return app::CampbellDiagram(setup, f.orders, at, f.json, f.out);
    case Action::kRunUp:
      setup.Require(AnalysisNeeds::TimeHistory(), "--runup");
      return app::RunUp(setup, f.runup, f.orders, f.out);
    case Action::kSweep:
      setup.Require(AnalysisNeeds::Sweep(), "--sweep");
      if (f.continuation)
        return app::FrequencyResponseView(setup, f.orders, f.descending, f.json,
                                          OutDir(f.out, setup));
      if (!f.orders.empty()) app::WriteOrderResponse(setup, f.orders, OutDir(f.out, setup));
      return Sweep(setup, f.descending, f.json, f.out);
    case Action::kLaw: return Law(setup, f.law, f.out);
    case Action::kTime: {
      setup.Require(AnalysisNeeds::TimeHistory(), "--time");
      const double end = setup.HistoryEnd(
          f.time_end > 0 ? std::optional<double>(f.time_end) : std::nullopt, "--end");
      if (end / f.time_step > 2e7)
        throw UsageError("--step", "more than 2e7 samples: raise --step or lower --end");
      return Time(setup, f.time_rpm, end, f.time_step, f.model.solver == "exact", f.out);
    }
    case Action::kExcitation:
      return app::ExcitationView(
          setup, f.modes_rpm > 0 ? std::optional<double>(f.modes_rpm) : std::nullopt,
          OutDir(f.out, setup));
    case Action::kEvaluate: break;
  }
  setup.Require(AnalysisNeeds::Evaluation(), kEvaluationName);
  return Evaluate(setup, f.json);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"torsion-sim: evaluate one design of a torsional network model"};
  SimFlags f;
  AddFlags(cli, f);
  app::RemoveTemporariesOnSignal();
  return app::Main(cli, argc, argv, [&]() {
    if (f.schema) {
      std::cout << ModelSchemaJson();
      return 0;
    }
    if (f.model.model_path.empty())
      throw UsageError("MODEL", "a model file is required (or --schema)");
    const Action action = ChooseAction(cli).action;
    // Time histories are sampled finely: a tighter default than the evaluations' 1e-8.
    if ((action == Action::kTime || action == Action::kRunUp) && !cli.count("--tolerance"))
      f.model.tolerance = app::kTimeHistoryTolerance;
    // A sweep down: the grid TO…FROM run from FROM, each speed from the one above it.
    if (action == Action::kSweep && !f.model.speeds.empty()) {
      const SpeedGrid grid = app::ParseSpeeds(f.model.speeds);
      if (grid.from_rpm > grid.to_rpm) {
        f.descending = true;
        f.model.speeds = f.model.speeds.substr(f.model.speeds.find(':') + 1);
        f.model.speeds = f.model.speeds.substr(0, f.model.speeds.rfind(':')) + ":" +
                         ShortestText(grid.from_rpm) + ":" + std::to_string(grid.points);
      }
    }
    const Analysis setup = app::LoadAnalysis(f.model);
    CheckSolver(cli, action, f, setup);
    app::PrintWarnings(*setup.model);
    return Run(action, f, setup);
  });
}
