// End-to-end: the torsion-sim command-line contract (docs/guide/programs.md, "torsion-sim").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "run_command.hpp"
#include "temp_dir.hpp"
#include "test_models.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

using torsion::testing::CommandResult;

CommandResult Sim(const std::string& args) {
  return torsion::testing::RunCommand(std::string(TORSION_SIM) + " " + args);
}

std::string Model(const std::string& name) {
  return std::string(TORSION_MODELS_DIR) + "/" + name + ".yaml";
}

// The fields of a CSV line (no quoting in the programs' tables).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

TEST(TorsionSim, JsonEvaluationWithSet) {
  const CommandResult run =
      Sim(Model("psptsTMF") + " --scenario high --set J_p=1.44 --set J_s=0.11 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["model"], "psptsTMF");
  EXPECT_EQ(json["scenario"], "high");
  EXPECT_EQ(json["protocol"], "transient");
  EXPECT_EQ(json["design"]["J_p"], 1.44);
  EXPECT_NEAR(json["objectives"]["F2"].get<double>(), (1.44 + 0.11 + 0.3) / 4.05, 1e-12);
  // F1 is the library's, to the last bit (JSON numbers round-trip).
  const auto model = torsion::testing::ShippedModel("psptsTMF");
  std::vector<double> params = model->ScenarioParameters("high");
  model->Override(params, "J_p", 1.44);
  model->Override(params, "J_s", 0.11);
  const torsion::Evaluator evaluator(model, params, model->protocol(), model->speeds());
  std::vector<double> f(evaluator.objective_count());
  ASSERT_EQ(evaluator.Evaluate(params.data(), f.data()), torsion::EvalStatus::kOk);
  EXPECT_EQ(json["objectives"]["F1"].get<double>(), f[model->FindObjective("F1")]);
}

// A model for its modes alone: nodes and couplings, no damping, torques, speeds, protocol or
// objectives. --modes works (undamped: every ζ prints as 0.0000, never −0.0000); each analysis
// that needs more stops before any work and names what the model lacks.
TEST(TorsionSim, AModalOnlyModelGivesModesAndEachOtherAnalysisNamesWhatItNeeds) {
  const fs::path dir = fs::temp_directory_path() / ("modal_only_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string model = (dir / "chain.yaml").string();
  std::ofstream(model) << "format: 1\nname: chain\n"
                          "nodes: {a: {inertia: 0.3}, b: {inertia: 0.05}, c: {inertia: 0.7}}\n"
                          "couplings:\n"
                          "  ab: {between: [a, b], stiffness: 4000}\n"
                          "  bc: {between: [b, c], stiffness: 9000}\n";
  const CommandResult modes = Sim(model + " --modes");
  ASSERT_EQ(modes.status, 0) << modes.err;
  EXPECT_THAT(modes.out, HasSubstr("0.0000"));
  EXPECT_THAT(modes.out, ::testing::Not(HasSubstr("-0.0000")));
  const CommandResult json = Sim(model + " --modes --json");
  ASSERT_EQ(json.status, 0) << json.err;
  const auto doc = nlohmann::json::parse(json.out);
  ASSERT_EQ(doc["modes"].size(), 3u);
  EXPECT_TRUE(doc["modes"][0]["rigid_body"].get<bool>());  // free: nothing holds the chain
  struct Refusal {
    std::string args, says;
  };
  for (const Refusal& r : std::vector<Refusal>{
           {"",
            "torques: an evaluation (no --modes, --campbell, --sweep, --law, --runup, --time or "
            "--excitation) needs torques that drive the network (or engines), and the model has "
            "no 'torques'"},
           {"--sweep", "torques: --sweep needs torques that drive the network"},
           {"--time 1000 --end 1", "torques: --time needs torques"},
           {"--runup 800:2000:20", "torques: --runup needs torques"},
           {"--campbell --orders 2",
            "speeds: --campbell needs a speed grid (the model's, or "
            "--speeds), and the model has no 'speeds'"}}) {
    const CommandResult run = Sim(model + " " + r.args);
    EXPECT_EQ(run.status, 2) << r.args;
    EXPECT_EQ(run.err.rfind("error: " + model + ": ", 0), 0u) << run.err;
    EXPECT_THAT(run.err, HasSubstr(r.says)) << r.args;
  }
  const CommandResult campbell =
      Sim(model + " --campbell --orders 2 --speeds 600:3000:5 --json --out " + dir.string());
  EXPECT_EQ(campbell.status, 0) << campbell.err;
  fs::remove_all(dir);
}

TEST(TorsionSim, ProtocolDurationAndSpeedsOptions) {
  const CommandResult transient = Sim(Model("DMF") + " --json --speeds 800:1600:9 --duration 5");
  const CommandResult steady = Sim(Model("DMF") + " --json --speeds 800:1600:9 --protocol steady");
  ASSERT_EQ(transient.status, 0) << transient.err;
  ASSERT_EQ(steady.status, 0) << steady.err;
  const auto a = nlohmann::json::parse(transient.out), b = nlohmann::json::parse(steady.out);
  EXPECT_EQ(a["speeds"][2], 9);
  EXPECT_EQ(a["window_s"][1], 5.0);
  EXPECT_EQ(b["protocol"], "steady");
  EXPECT_LT(b["objectives"]["F1"].get<double>(), a["objectives"]["F1"].get<double>());
}

TEST(TorsionSim, ModesJson) {
  const CommandResult run = Sim(Model("DMF") + " --modes --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_EQ(json["modes"].size(), 2u);
  EXPECT_GT(json["modes"][1]["frequency_hz"].get<double>(),
            json["modes"][0]["frequency_hz"].get<double>());
  EXPECT_TRUE(json["modes"][0]["shape"].contains("p"));
}

// The truck driveline (free, two gears, massless nodes): a rigid-body mode at exactly 0 Hz, and
// every crossing where f_mode = order·n/60, inside the speed range, with the mode's energy.
// psptsTMF's damping is not proportional to M and K: its first damped frequency, 12.530 Hz,
// lies above the undamped 12.397 Hz. --modes says so and why; DMF's single mode does not.
TEST(TorsionSim, ModesSayWhereADampedFrequencyLiesAboveTheUndamped) {
  const CommandResult pspts = Sim(Model("psptsTMF") + " --modes");
  ASSERT_EQ(pspts.status, 0) << pspts.err;
  EXPECT_THAT(pspts.out, HasSubstr("12.397     12.530   0.1194"));
  EXPECT_THAT(pspts.out, HasSubstr("(f_d > f_n: see below)"));
  EXPECT_THAT(pspts.out, HasSubstr("the damping is not proportional to M and K"));
  const CommandResult dmf = Sim(Model("DMF") + " --modes");
  ASSERT_EQ(dmf.status, 0) << dmf.err;
  EXPECT_THAT(dmf.out, Not(HasSubstr("f_d > f_n")));
}

TEST(TorsionSim, CampbellDiagramOfTheTruckDriveline) {
  const fs::path dir = fs::temp_directory_path() / "torsion_sim_campbell";
  fs::remove_all(dir);
  const CommandResult run = Sim(Model("truck_driveline") + " --campbell --orders 1.5:6:1.5 " +
                                "--speeds 400:3000:27 --json --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["orders"].size(), 4u);
  EXPECT_TRUE(json["modes"][0]["rigid_body"].get<bool>());
  EXPECT_EQ(json["modes"][0]["frequency_hz"].get<double>(), 0.0);
  // The rigid-body mode strains no spring (its shares were rounding spread to 0.63 / 0.33 …).
  for (const auto& [spring, share] : json["modes"][0]["strain_energy"].items())
    EXPECT_EQ(share.get<double>(), 0.0) << spring;
  ASSERT_FALSE(json["crossings"].empty());
  for (const auto& x : json["crossings"]) {
    const double f = json["modes"][x["mode"].get<int>() - 1]["frequency_hz"].get<double>();
    const double n = x["speed_rpm"].get<double>(), q = x["order"].get<double>();
    EXPECT_NEAR(n, 60.0 * f / q, 1e-9 * n);
    EXPECT_GE(n, 400.0);
    EXPECT_LE(n, 3000.0);
  }
  double kinetic = 0.0;
  for (const auto& [node, share] : json["modes"][3]["kinetic_energy"].items())
    kinetic += share.get<double>();
  EXPECT_NEAR(kinetic, 1.0, 1e-12);
  for (const char* file :
       {"campbell_first.csv", "campbell_crossings_first.csv", "campbell_first.gp"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  // Orders that are not positive numbers, or --orders without --campbell, are refused.
  const CommandResult zero = Sim(Model("truck_driveline") + " --campbell --orders 0,3");
  EXPECT_EQ(zero.status, 2);
  EXPECT_THAT(zero.err, HasSubstr("--orders: '0' is not a positive order"));
  EXPECT_EQ(Sim(Model("truck_driveline") + " --modes --orders 3").status, 2);
  // The free driveline is forced where the road takes the engine's mean torque; without the
  // road load, torsion-sim says what is missing.
  const CommandResult forced = Sim(Model("truck_driveline") + " --json");
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_THAT(forced.out, HasSubstr("\"status\": \"ok\""));
  const CommandResult unbalanced = Sim(Model("truck_driveline") + " --set T_road=0");
  EXPECT_EQ(unbalanced.status, 2);
  EXPECT_THAT(unbalanced.err, HasSubstr("no spring path to a shaft (they turn freely) and the "
                                        "mean torques on them do not balance (net 1500 N·m"));
}

TEST(TorsionSim, SweepAndTimeWriteCsvAndPlotScripts) {
  const fs::path dir =
      fs::temp_directory_path() / ("torsion_sim_out_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(Sim(Model("ptsTMF") + " --sweep --speeds 600:2000:15 --out " + dir.string()).status, 0);
  ASSERT_EQ(Sim(Model("ptsTMF") + " --time 1200 --end 0.5 --out " + dir.string()).status, 0);
  EXPECT_TRUE(fs::exists(dir / "sweep_low.csv"));
  EXPECT_TRUE(fs::exists(dir / "sweep_low.gp"));
  EXPECT_TRUE(fs::exists(dir / "time_1200rpm_low.csv"));
  std::ifstream sweep(dir / "sweep_low.csv");
  std::string header;
  std::getline(sweep, header);
  EXPECT_THAT(header, HasSubstr("g.torque_std"));
  int rows = 0;
  for (std::string line; std::getline(sweep, line);) ++rows;
  EXPECT_EQ(rows, 15);
  // A linear model's sweep has no orbit columns.
  EXPECT_THAT(header, ::testing::Not(HasSubstr("orbit")));
  fs::remove_all(dir);
}

// --speeds FROM:TO:POINTS with FROM > TO sweeps down: a hardening spring's lower branch from
// 1020 rpm down to its lower fold (980.64 rpm), where it jumps up (the up-sweep stays on the
// upper branch to 992 rpm and jumps down at 996). Only a sweep runs down.
TEST(TorsionSim, ASweepDownFollowsTheOtherSideOfTheHysteresis) {
  const torsion::testing::TempDir tmp("torsion_sim_down");
  fs::create_directories(tmp.path);
  const fs::path model = tmp.path / "hardening.yaml";
  std::ofstream(model) << torsion::testing::kHardeningTwoStageYaml;
  std::map<std::string, std::vector<std::pair<double, std::string>>> sweeps;
  for (const std::string speeds : {"940:1020:21", "1020:940:21"}) {
    const std::string out = (tmp.path / speeds).string();
    const CommandResult run = Sim(model.string() + " --sweep --speeds " + speeds + " --out " + out);
    ASSERT_EQ(run.status, 0) << run.err;
    std::ifstream csv(fs::path(out) / "sweep_nominal.csv");
    std::string line;
    std::getline(csv, line);
    const std::vector<std::string> names = Fields(line);
    const auto jump = std::find(names.begin(), names.end(), "jump") - names.begin();
    while (std::getline(csv, line)) {
      const std::vector<std::string> f = Fields(line);
      sweeps[speeds].emplace_back(std::stod(f[0]), f[jump]);
    }
  }
  const auto& down = sweeps["1020:940:21"];
  ASSERT_EQ(down.size(), 21u);
  EXPECT_EQ(down.front().first, 1020);
  EXPECT_EQ(down.back().first, 940);
  for (const auto& [rpm, jump] : down) EXPECT_EQ(jump, rpm == 980 ? "1" : "0") << rpm;
  for (const auto& [rpm, jump] : sweeps["940:1020:21"])
    EXPECT_EQ(jump, rpm == 996 ? "1" : "0") << rpm;
  // --json: the same on stdout.
  const CommandResult json =
      Sim(model.string() + " --sweep --json --out " + (tmp.path / "json").string());
  ASSERT_EQ(json.status, 0) << json.err;
  const auto parsed = nlohmann::json::parse(json.out);
  ASSERT_EQ(parsed["speeds_rpm"].size(), 21u);
  EXPECT_EQ(parsed["speeds_rpm"][14], 996);
  EXPECT_EQ(parsed["orbits"]["jump"][14], true);
  EXPECT_EQ(parsed["orbits"]["orbit"][14], "periodic");
  EXPECT_NEAR(parsed["signals"]["g.torque"]["std"][14].get<double>(), 779.3395476, 1e-6);
  const CommandResult evaluation = Sim(model.string() + " --speeds 1020:940:21");
  EXPECT_EQ(evaluation.status, 2);
  EXPECT_THAT(evaluation.err, HasSubstr("to > from"));
}

// The steady protocol on a network with coupling laws: per speed, how its orbit was found.
TEST(TorsionSim, SteadySweepOfCouplingLawsNamesEachSpeedsOrbit) {
  const fs::path dir =
      fs::temp_directory_path() / ("torsion_sim_orbit_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CommandResult run = Sim(
      Model("DMF_arc") + " --protocol steady --sweep --speeds 600:2000:15 --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("steady state: "));
  std::ifstream sweep(dir / "sweep_low.csv");
  std::string header;
  std::getline(sweep, header);
  EXPECT_THAT(header, HasSubstr(",orbit,floquet_max,newton_iterations,jump,settle_periods,"
                                "window_periods,window_tolerance"));
  const std::vector<std::string> names = Fields(header);
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  int rows = 0;
  for (std::string line; std::getline(sweep, line); ++rows) {
    // Per speed: the orbit's kind, max |μ| (stable: ≤ 1; empty if aperiodic), the Newton
    // iterations, whether it jumped from the previous speed's branch, the periods marched to
    // settle; an aperiodic speed's window and how nearly its halves agree.
    const std::vector<std::string> f = Fields(line);
    ASSERT_EQ(f.size(), names.size()) << line;
    const std::string kind = f[column("orbit")];
    EXPECT_TRUE(kind == "periodic" || kind.rfind("subharmonic:", 0) == 0 || kind == "aperiodic")
        << line;
    if (kind != "aperiodic") EXPECT_LE(std::stod(f[column("floquet_max")]), 1.0 + 1e-6) << line;
    EXPECT_GE(std::stoi(f[column("newton_iterations")]), 0) << line;
    EXPECT_TRUE(f[column("jump")] == "0" || f[column("jump")] == "1") << line;
    if (rows == 0) EXPECT_EQ(f[column("jump")], "0") << "the first speed has no neighbour";
    const int window = std::stoi(f[column("window_periods")]);
    if (kind == "aperiodic") {
      EXPECT_GE(window, 200) << line;  // PeriodicOrbitSolver::kAperiodicPeriods
      EXPECT_GE(std::stod(f[column("window_tolerance")]), 0.0) << line;
    } else {
      EXPECT_EQ(window, 0) << line;
    }
  }
  EXPECT_EQ(rows, 15);
  // The evaluation's JSON counts the speeds of each kind.
  const CommandResult json =
      Sim(Model("DMF_arc") + " --protocol steady --speeds 600:2000:15 --json");
  ASSERT_EQ(json.status, 0) << json.err;
  const auto orbits = nlohmann::json::parse(json.out)["orbits"];
  EXPECT_EQ(orbits["periodic"].get<int>() + orbits["subharmonic"].get<int>() +
                orbits["aperiodic"].get<int>(),
            15);
  EXPECT_FALSE(nlohmann::json::parse(Sim(Model("DMF") + " --protocol steady --json").out)
                   .contains("orbits"));
  fs::remove_all(dir);
}

// --continuation: the frequency response through the folds, its CSV columns and plot; what it
// cannot follow refused by name before any work.
TEST(TorsionSim, ContinuationWritesTheFrequencyResponse) {
  const fs::path dir =
      fs::temp_directory_path() / ("torsion_sim_continuation_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string model = Model("hardening_spring");
  const CommandResult run = Sim(model + " --sweep --continuation --json --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("2 fold(s) at 1585.21354"));
  std::ifstream csv(dir / "frequency_response.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "speed_rpm,g.torque_std,g.torque_mean,m.angle_std,m.angle_mean,m.speed_std,"
            "m.speed_mean,stable,fold,period_doubling,floquet_max,newton_iterations,"
            "neimark_sacker,bifurcation,mu1_abs,mu1_arg,mu2_abs,mu2_arg,mu3_abs,mu3_arg,"
            "start_m.angle,start_m.speed");
  const std::vector<std::string> names = Fields(header);
  int rows = 0, folds = 0, unstable = 0;
  std::vector<double> located;
  for (std::string line; std::getline(csv, line); ++rows) {
    const std::vector<std::string> f = Fields(line);
    ASSERT_EQ(f.size(), names.size()) << line;
    unstable += f[7] == "0";
    folds += f[8] == "1";
    // A located fold's own row, at the speed to full precision.
    if (f[13] == "fold") located.push_back(std::stod(f[0]));
  }
  ASSERT_EQ(located.size(), 2u);
  // --json: the bifurcations as objects, the same speeds.
  const auto bifurcations = nlohmann::json::parse(run.out)["bifurcations"];
  ASSERT_EQ(bifurcations.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(bifurcations[k]["kind"], "fold");
    EXPECT_EQ(bifurcations[k]["speed_rpm"].get<double>(), located[k]);
  }
  // The folds as a second, independent method located them (the values of issue 40's
  // acceptance), to 1e-7.
  EXPECT_NEAR(located[0], 1585.2135479, 1e-7 * 1585.2135479);
  EXPECT_NEAR(located[1], 1000.5221064, 1e-7 * 1000.5221064);
  EXPECT_GT(rows, 100);
  EXPECT_EQ(folds, 2);
  EXPECT_GT(unstable, 0);
  EXPECT_TRUE(fs::exists(dir / "frequency_response.gp"));
  // Needs --sweep and the steady protocol.
  EXPECT_EQ(Sim(model + " --continuation").status, 2);
  const CommandResult transient =
      Sim(model + " --sweep --continuation --protocol transient --out " + dir.string());
  EXPECT_EQ(transient.status, 2);
  EXPECT_THAT(transient.err, HasSubstr("--continuation"));
  // Pendulums change the network with the speed: followed, the network taken at each speed.
  EXPECT_EQ(Sim(Model("DMF_CPVA") + " --sweep --continuation --protocol steady --out " +
                (dir / "cpva").string())
                .status,
            0)
      << "pendulums";
  fs::remove_all(dir);
}

// a run-up writes its time history, order cuts and waterfalls; bad ramps are refused.
TEST(TorsionSim, RunUpWritesOrderCutsAndWaterfalls) {
  const fs::path dir =
      fs::temp_directory_path() / ("torsion_sim_runup_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CommandResult run = Sim(Model("DMF_CPVA") + " --runup 600:2000:3 --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string label = "600-2000rpm_3s_low";
  for (const std::string& file :
       {"runup_" + label + ".csv", "runup_orders_" + label + ".csv",
        "runup_modes_" + label + ".csv", "runup_waterfall_g.torque_" + label + ".csv",
        "runup_waterfall_ps.torque_" + label + ".gp"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  std::ifstream orders(dir / ("runup_orders_" + label + ".csv"));
  std::string header;
  std::getline(orders, header);
  EXPECT_THAT(header, HasSubstr("g.torque_order_3,g.torque_order_3_steady"));
  EXPECT_THAT(header, HasSubstr("cpva.angle_order_3"));
  // Progress on stderr; each curve its own legend entry; the natural frequencies named.
  EXPECT_THAT(run.err, HasSubstr("DMF_CPVA run-up: 100%"));
  const std::string cuts = torsion::testing::ReadFile(dir / ("runup_orders_" + label + ".gp"));
  EXPECT_THAT(cuts, HasSubstr("(low): order cuts"));
  EXPECT_THAT(cuts, HasSubstr("title 'g.torque order 3, run-up'"));
  EXPECT_THAT(cuts, HasSubstr("title 'g.torque order 3, steady state'"));
  const std::string waterfall =
      torsion::testing::ReadFile(dir / ("runup_waterfall_g.torque_" + label + ".gp"));
  ASSERT_NE(waterfall.find("set label 'mode 1, "), std::string::npos);
  EXPECT_LT(waterfall.find("set label 'mode 1, "), waterfall.find("splot"));
  // The folder is DMF_CPVA's: another model's files would take the same names.
  const CommandResult other = Sim(Model("DMF") + " --runup 600:2000:3 --out " + dir.string());
  EXPECT_EQ(other.status, 2);
  EXPECT_THAT(other.err, HasSubstr("--out: " + dir.string() +
                                   " holds the results of the model 'DMF_CPVA'; give the model "
                                   "'DMF' a folder of its own"));
  fs::remove_all(dir);
  // A ramp too long to keep is refused with the longest that fits, before any work.
  const CommandResult long_ramp = Sim(Model("DMF") + " --runup 800:20000:10000");
  EXPECT_EQ(long_ramp.status, 2);
  EXPECT_THAT(long_ramp.err, HasSubstr("more than the 2e7 a run-up keeps: a shorter ramp (at "
                                       "most 1802 s here)"));
  for (const char* args :
       {" --runup 600:600:3", " --runup 600:2000", " --runup fast", " --runup 600:700:0.5",
        " --runup 600:2000:3 --speeds 600:2000:5", " --runup 600:2000:3 --json"}) {
    const CommandResult bad = Sim(Model("DMF") + args);
    EXPECT_EQ(bad.status, 2) << args;
    EXPECT_THAT(bad.err, HasSubstr("--")) << args;
  }
  const CommandResult exact = Sim(Model("DMF_arc") + " --time 1200 --end 0.1 --solver exact");
  EXPECT_EQ(exact.status, 2);
  EXPECT_THAT(exact.err, HasSubstr("needs a linear model"));
  // With coupling laws: integrated with event location, from the settled start.
  const CommandResult law =
      Sim(Model("DMF_arc") + " --runup 600:2000:3 --out " + (dir / "arc").string());
  EXPECT_EQ(law.status, 0) << law.err;
  EXPECT_TRUE(fs::exists(dir / "arc" / "runup_orders_600-2000rpm_3s_low.csv"));
  fs::remove_all(dir);
}

// A pendulum swinging beyond its linearization's stated accuracy is warned of at its key, with
// the swing and the speed; stiffer, it swings less and nothing is said.
TEST(TorsionSim, ASwingBeyondTheLinearizationIsWarnedOf) {
  const torsion::testing::TempDir tmp{"torsion_sim_swing"};
  const CommandResult wide = Sim(Model("DMF_CPVA") + " --sweep --out " + tmp.path.string());
  ASSERT_EQ(wide.status, 0) << wide.err;
  EXPECT_THAT(wide.err, HasSubstr("DMF_CPVA.yaml:37:3: pendulums.cpva: the pendulum swings 0.44 "
                                  "rad (std 0.31 rad) at 600 rpm, beyond the 0.3 rad"));
  const CommandResult small =
      Sim(Model("DMF_CPVA") + " --sweep --speeds 1200:2000:9 --out " + tmp.path.string());
  ASSERT_EQ(small.status, 0) << small.err;
  EXPECT_THAT(small.err, Not(HasSubstr("pendulums.cpva")));
}

// A ramp too fast for a steady-state reading of its order cuts is warned of, with the ramp that
// would do; a slow one is not.
TEST(TorsionSim, AnOrderCutFarFromItsSteadyStateIsWarnedOf) {
  const torsion::testing::TempDir tmp{"torsion_sim_fast_ramp"};
  const CommandResult fast = Sim(Model("DMF") + " --runup 800:2000:3 --out " + tmp.path.string());
  ASSERT_EQ(fast.status, 0) << fast.err;
  EXPECT_THAT(fast.err, HasSubstr("warning: the run-up's order 3 of ps.torque departs from its "
                                  "steady state by 25% of its peak at 1145 rpm"));
  EXPECT_THAT(fast.err, HasSubstr("(about 16 s of ramp for 5%)"));
  const CommandResult slow = Sim(Model("DMF") + " --runup 800:2000:60 --out " + tmp.path.string());
  ASSERT_EQ(slow.status, 0) << slow.err;
  EXPECT_THAT(slow.err, Not(HasSubstr("departs from its steady state")));
}

// --sweep --orders: orders.csv in its columns; with one excited order and the steady protocol
// each signal's std is its order amplitude over √2 (the sweep's own file, to 1e-12); orders no
// torque excites, models with coupling laws and --continuation are refused by name.
TEST(TorsionSim, SweepOrdersWritesOrderResponses) {
  const torsion::testing::TempDir tmp{"torsion_sim_orders"};
  const CommandResult run =
      Sim(Model("DMF") + " --sweep --orders 3 --protocol steady --out " + tmp.path.string());
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream orders(tmp.path / "orders.csv"), sweep(tmp.path / "sweep_low.csv");
  std::string header, sweep_header;
  std::getline(orders, header);
  EXPECT_EQ(header, "speed_rpm,signal,order,amplitude,phase");
  std::getline(sweep, sweep_header);
  std::vector<std::string> columns;
  std::stringstream names(sweep_header);
  for (std::string c; std::getline(names, c, ',');) columns.push_back(c);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(sweep, line);) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) row.push_back(std::stod(c));
    rows.push_back(row);
  }
  int checked = 0;
  double worst = 0;
  for (std::string line; std::getline(orders, line);) {
    std::stringstream cells(line);
    std::string speed, signal, order, amplitude;
    std::getline(cells, speed, ','), std::getline(cells, signal, ',');
    std::getline(cells, order, ','), std::getline(cells, amplitude, ',');
    const auto column = std::find(columns.begin(), columns.end(), signal + "_std");
    ASSERT_NE(column, columns.end()) << signal;
    for (const auto& row : rows)
      if (row[0] == std::stod(speed)) {
        const double std_dev = row[column - columns.begin()];
        worst = std::max(worst, std::abs(std::stod(amplitude) / std::sqrt(2.0) - std_dev) /
                                    std::max(std_dev, 1e-300));
        ++checked;
      }
  }
  EXPECT_EQ(checked, 141 * static_cast<int>(columns.size() - 1) / 2);
  EXPECT_LT(worst, 1e-12);
  const CommandResult idle = Sim(Model("DMF") + " --sweep --orders 4.5 --out " + tmp.path.string());
  EXPECT_EQ(idle.status, 2);
  EXPECT_THAT(idle.err, HasSubstr("--orders: no torque of the model excites order 4.5 (its "
                                  "orders: 3)"));
  // With coupling laws, the periodic orbits' coefficients and each speed's orbit.
  const fs::path arc = tmp.path / "arc";
  const CommandResult laws =
      Sim(Model("DMF_arc") + " --sweep --orders 3 --scenario high --out " + arc.string());
  ASSERT_EQ(laws.status, 0) << laws.err;
  std::ifstream in(arc / "orders.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "speed_rpm,signal,order,amplitude,phase,orbit");
  int lines = 0, periodic = 0;
  for (; std::getline(in, line); ++lines)
    periodic += line.size() > 9 && line.compare(line.size() - 9, 9, ",periodic") == 0;
  EXPECT_EQ(periodic, lines);
  EXPECT_EQ(lines % 141, 0);
  EXPECT_GT(lines, 0);
  // With --continuation, each point's parts, a superharmonic's too (hardening_spring: order 2).
  const fs::path branch = tmp.path / "branch";
  const CommandResult both =
      Sim(Model("hardening_spring") +
          " --sweep --continuation --orders 2,6 --speeds 980:990:2 --out " + branch.string());
  ASSERT_EQ(both.status, 0) << both.err;
  std::ifstream response(branch / "frequency_response.csv");
  std::getline(response, line);
  EXPECT_THAT(line, HasSubstr(",g.torque_order_2_amplitude,g.torque_order_2_phase,"
                              "g.torque_order_6_amplitude,g.torque_order_6_phase,"));
  const CommandResult odd =
      Sim(Model("hardening_spring") + " --sweep --continuation --orders 3 --speeds 980:990:2");
  EXPECT_EQ(odd.status, 2);
  EXPECT_THAT(odd.err, HasSubstr("order 3 is not a whole multiple of the forcing's base order 2"));
}

// A model file in the temp folder, removed with the object.
struct TempModel {
  explicit TempModel(const std::string& text)
      : path(fs::temp_directory_path() / ("sim_model_" + std::to_string(::getpid()) + ".yaml")) {
    std::ofstream(path) << text;
  }
  ~TempModel() { fs::remove(path); }
  fs::path path;
};

// stream formatting leaked from the mode table into the crossing lines
// ("order 3.0000", and order 1.5 printed as "order 2").
TEST(TorsionSim, ModesNamesEveryEngineOrderExactly) {
  const TempModel model(
      "format: 1\nname: two_orders\nnodes: {p: {inertia: 0.5}, v: {shaft: engine}}\n"
      "couplings: {g: {between: [p, v], stiffness: 1.0e4, damping: 1}}\n"
      "torques: {e: {on: p, mean: 10, harmonics: [{order: 3, amplitude: 5}, {order: 1.5, "
      "amplitude: 2}]}}\n"
      "speeds: {from: 600, to: 2000, points: 3}\nprotocol: {kind: steady}\n"
      "objectives: {F: {std_of: g.torque, over: speeds}}\n");
  const CommandResult run = Sim(model.path.string() + " --modes");
  ASSERT_EQ(run.status, 0) << run.err;
  // f_n = √(k/J)/2π = 22.508 Hz: order 3 meets it at 450 rpm, order 1.5 at 900 rpm.
  EXPECT_THAT(run.out, HasSubstr("order 3 meets mode 1 at 450 rpm"));
  EXPECT_THAT(run.out, HasSubstr("order 1.5 meets mode 1 at 900 rpm"));
}

// --time ignored --tolerance. Every option acts, or is refused.
TEST(TorsionSim, TimeHistoryUsesTheTolerance) {
  const fs::path dir =
      fs::temp_directory_path() / ("torsion_sim_tol_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string csv = (dir / "time_1200rpm_low.csv").string();
  ASSERT_EQ(Sim(Model("DMF") +
                " --time 1200 --end 0.2 --tolerance 1e-3 --solver integrator --out " + dir.string())
                .status,
            0);
  const std::string coarse = torsion::testing::ReadFile(csv);
  ASSERT_EQ(
      Sim(Model("DMF") + " --time 1200 --end 0.2 --tolerance 1e-12 --solver integrator --out " +
          dir.string())
          .status,
      0);
  const std::string fine = torsion::testing::ReadFile(csv);
  EXPECT_FALSE(coarse.empty());
  EXPECT_NE(coarse, fine);
  fs::remove_all(dir);
}

TEST(TorsionSim, OptionsThatWouldNotActAreRefused) {
  const CommandResult tolerance = Sim(Model("DMF") + " --tolerance 1e-6");
  EXPECT_EQ(tolerance.status, 2);
  EXPECT_THAT(tolerance.err, HasSubstr("--tolerance"));
  for (const char* args : {" --modes --speeds 600:2000:5", " --modes --solver vanloan",
                           " --time 1200 --solver vanloan", " --time 1200 --speeds 600:2000:5",
                           " --end 1", " --json --law ps"})
    EXPECT_EQ(Sim(Model("DMF") + args).status, 2) << args;
  // One action per run; each refusal names the flag and the action.
  EXPECT_THAT(Sim(Model("DMF") + " --modes --sweep").err,
              HasSubstr("--sweep: choose one action: --modes and --sweep were both given"));
  EXPECT_THAT(Sim(Model("DMF") + " --continuation").err,
              HasSubstr("--continuation: has no effect with an evaluation (no --modes"));
  EXPECT_THAT(Sim(Model("DMF") + " --modes --orders 2").err,
              HasSubstr("--orders: has no effect with --modes"));
  // The steady state of a linear model is solved, not integrated: no tolerance acts on it.
  EXPECT_THAT(Sim(Model("DMF") + " --protocol steady --solver integrator --tolerance 1e-6").err,
              HasSubstr("--tolerance: is the integrator's tolerance"));
}

// the loops of a time history and the static characteristic of a coupling law.
TEST(TorsionSim, CouplingLawsGetHysteresisLoopsAndTheirCharacteristic) {
  const fs::path dir =
      fs::temp_directory_path() / ("torsion_sim_law_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(Sim(Model("DMF_arc") + " --time 1200 --end 0.2 --out " + dir.string()).status, 0);
  std::ifstream loops(dir / "hysteresis_1200rpm_low.csv");
  std::string header;
  std::getline(loops, header);
  EXPECT_EQ(header, "time_s,ps.twist_rad,ps.torque_Nm,g.twist_rad,g.torque_Nm");
  int rows = 0;
  for (std::string line; std::getline(loops, line);) ++rows;
  EXPECT_EQ(rows, 201);

  const CommandResult law = Sim(Model("DMF_arc") + " --law ps --out " + dir.string());
  ASSERT_EQ(law.status, 0) << law.err;
  std::ifstream csv(dir / "law_ps_low.csv");
  std::getline(csv, header);
  EXPECT_EQ(header, "twist_rad,torque_Nm,sliding_up_Nm,sliding_down_Nm");
  // The arc spring of DMF_arc: 12732 N·m/rad up to 0.12 rad, 38000 beyond; odd; friction 30.
  std::vector<std::array<double, 4>> points;
  for (std::string line; std::getline(csv, line);) {
    std::array<double, 4> p{};
    std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &p[0], &p[1], &p[2], &p[3]);
    points.push_back(p);
  }
  ASSERT_GT(points.size(), 100u);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double x = 0.5 * (points[i][0] + points[i - 1][0]);
    const double slope = (points[i][1] - points[i - 1][1]) / (points[i][0] - points[i - 1][0]);
    if (std::abs(std::abs(x) - 0.12) > 1e-3) {
      EXPECT_NEAR(slope, std::abs(x) < 0.12 ? 12732 : 38000, 1e-6 * 38000) << "at " << x;
    }
    EXPECT_NEAR(points[i][2] - points[i][1], 30.0, 1e-9);
    EXPECT_NEAR(points[i][1], -points[points.size() - 1 - i][1], 1e-9);
  }
  EXPECT_EQ(Sim(Model("DMF_arc") + " --law pz").status, 2);
  EXPECT_EQ(Sim(Model("DMF_arc") + " --law ps --json").status, 2);
  EXPECT_EQ(Sim(Model("DMF_arc") + " --tolerance 1e-6").status, 2)
      << "the event-driven solver has no tolerance";
  EXPECT_EQ(Sim(Model("DMF_arc") + " --protocol steady").status, 0) << "the periodic orbit";
  EXPECT_EQ(Sim(Model("DMF_arc") + " --solver vanloan").status, 2);
  fs::remove_all(dir);
}

TEST(TorsionSim, BadInputExitsWithStatusTwoAndALocation) {
  const fs::path file = fs::temp_directory_path() / ("bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file)
      << "format: 1\nname: bad\nnodes:\n  p: {inertia: -1}\n  v: {shaft: engine}\n"
         "couplings: {g: {between: [p, v], stiffness: 1e4, damping: 1}}\n"
         "torques: {e: {on: p, mean: 10}}\nspeeds: {from: 600, to: 2000, points: 3}\n"
         "protocol: {kind: steady}\nobjectives: {F: {std_of: g.torque, over: speeds}}\n";
  const CommandResult run = Sim(file.string());
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr(file.string() + ":4:"));
  fs::remove(file);
  // Bad values; one speed, or a range of zero width, has no integral over speeds (bug 3).
  for (const char* args :
       {" --set J_q=1", " --set J_p=-1", " --set J_p=abc", " --scenario nope",
        " --speeds 2000:600:3", " --speeds 1200:1200:5", " --duration 0", " --bogus-option"})
    EXPECT_EQ(Sim(Model("DMF") + args).status, 2) << args;
  const CommandResult one_point = Sim(Model("DMF") + " --speeds 600:2000:1");
  EXPECT_EQ(one_point.status, 2);
  EXPECT_THAT(one_point.err, HasSubstr("--speeds: must satisfy 2 <= points"));
  EXPECT_EQ(Sim("/nonexistent.yaml").status, 2);
}

}  // namespace

// --excitation: every cylinder's torque and their sum per order; on the six-cylinder crankshaft
// the orders 3, 6, 9, 12 carry six cylinders' torque, the others none; the oscillating masses'
// part grows with the speed's square (order 2 of one cylinder, where the gas torque is small
// beside it at high speed, changes); a model without engines is refused.
TEST(TorsionSim, ExcitationWritesEachCylinderAndTheirSum) {
  torsion::testing::TempDir tmp("sim_excitation");
  auto rows_at = [&](const std::string& rpm) {
    const fs::path dir = tmp.path / rpm;
    const CommandResult run =
        Sim(Model("crankshaft_6cyl") + " --excitation --speed " + rpm + " --out " + dir.string());
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_THAT(run.out, HasSubstr("adding 0.0059145"));
    EXPECT_THAT(run.out, HasSubstr(" kg·m² per cylinder to its throw"));
    EXPECT_TRUE(fs::exists(dir / "excitation_orders.gp"));
    EXPECT_TRUE(fs::exists(dir / "excitation_cycle.csv"));
    std::ifstream in(dir / "excitation.csv");
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "order,source,amplitude,phase");
    std::map<std::pair<double, std::string>, double> amplitude;
    while (std::getline(in, line)) {
      std::stringstream cells(line);
      std::string order, source, value;
      std::getline(cells, order, ',');
      std::getline(cells, source, ',');
      std::getline(cells, value, ',');
      amplitude[{std::stod(order), source}] = std::stod(value);
    }
    return amplitude;
  };
  const auto low = rows_at("1000"), high = rows_at("2500");
  EXPECT_EQ(low.size(), 24u * 7u);  // 24 orders × (6 cylinders + sum)
  for (double q : {3.0, 6.0, 9.0, 12.0})
    EXPECT_NEAR(low.at({q, "sum"}), 6 * low.at({q, "c1"}), 1e-9 * low.at({q, "sum"})) << q;
  for (double q : {0.5, 1.0, 4.5, 7.5})
    EXPECT_LT(low.at({q, "sum"}), 1e-9 * low.at({q, "c1"})) << q;
  EXPECT_NE(low.at({2.0, "c1"}), high.at({2.0, "c1"}));
  const CommandResult none =
      Sim(Model("DMF") + " --excitation --out " + (tmp.path / "dmf").string());
  EXPECT_EQ(none.status, 2);
  EXPECT_THAT(none.err, HasSubstr("--excitation: 'DMF' has no engines"));
  const CommandResult stray = Sim(Model("crankshaft_6cyl") + " --excitation --orders 3");
  EXPECT_EQ(stray.status, 2);
  EXPECT_THAT(stray.err, HasSubstr("--orders: has no effect with --excitation"));
}
