// Inputs a user gets wrong, each refused (or warned about) before any work, with the file, line,
// column and key, or the flag or keyword (issue 26): the model file's physics, the study's
// settings, designs a solver must not be handed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "temp_dir.hpp"
#include "test_models.hpp"
#include "torsion/analysis.hpp"
#include "torsion/error.hpp"

namespace torsion {
namespace {

using ::testing::HasSubstr;

// A small car-like chain: a design inertia and spring, a massless node between two springs.
const std::string kBase = R"(format: 1
name: hostile
parameters: {T_m: 100, a: 50}
nodes:
  p: {inertia: J_p}
  s: {inertia: 0.5}
  m: {inertia: 0}
  v: {shaft: engine}
couplings:
  ps: {between: [p, s], stiffness: k, damping: 2}
  sm: {between: [s, m], stiffness: 5000}
  mv: {between: [m, v], stiffness: 1.0e4}
torques: {e: {on: p, mean: T_m, harmonics: [{order: 2, amplitude: a}]}}
design:
  J_p: {nominal: 0.2, bounds: [0.1, 0.4]}
  k: {nominal: 800, bounds: [400, 1600]}
speeds: {from: 800, to: 6000, points: 27}
protocol: {kind: steady}
objectives:
  F1: {std_of: ps.torque, over: speeds}
  F2: {sum_of: [J_p]}
)";

std::string Warnings(const std::string& yaml) {
  const auto model = testing::ModelFromText(yaml);
  std::string all;
  for (const auto& w : model->warnings()) all += w + "\n";
  return all;
}

TEST(HostileInputs, TheBaseModelLoadsWithoutAWord) {
  EXPECT_EQ(testing::ModelErrorOf(kBase), "");
  EXPECT_EQ(Warnings(kBase), "");
}

// Linearized, a pendulum's swing on a massless carrier moves its mass along the carrier's own
// direction: the mass matrix is singular (the evaluation gave NaN, --modes a 1e11 Hz mode).
TEST(HostileInputs, APendulumOnAMasslessNodeIsRefusedAtItsOn) {
  const std::string message = testing::ModelErrorOf(
      kBase + "pendulums: {cpa: {on: m, mass: 0.5, radius: 0.1, length: 0.02}}\n");
  EXPECT_THAT(message, HasSubstr("test.yaml:22:23: pendulums.cpa.on: a pendulum hangs on a node "
                                 "with inertia of its own; 'm' is massless"));
}

TEST(HostileInputs, AMasslessNodeNoSpringHoldsIsNamedAtItsLine) {
  std::string yaml = kBase;
  yaml.replace(yaml.find("  v: {shaft: engine}"), 0, "  loose: {inertia: 0}\n");
  EXPECT_THAT(testing::ModelErrorOf(yaml),
              HasSubstr("test.yaml:8:3: nodes.loose: the massless node 'loose' is "
                        "held by no spring"));
}

TEST(HostileInputs, AnObjectiveNamedTwiceInTheFrontIsRefusedAtTheSecond) {
  EXPECT_THAT(testing::ModelErrorOf(kBase + "study: {pareto: {objectives: [F1, F1]}}\n"),
              HasSubstr("test.yaml:22:35: study.pareto.objectives: objective 'F1' is named twice"));
}

// Legal values no one means: warned with their key and place, not refused.
TEST(HostileInputs, ImplausibleValuesAreWarnedWithTheirKey) {
  std::string tiny = kBase;
  tiny.replace(tiny.find("{inertia: 0.5}"), 14, "{inertia: 1e-300}");
  EXPECT_THAT(Warnings(tiny), HasSubstr("test.yaml:6:16: nodes.s.inertia: 1e-300: an inertia "
                                        "[kg·m²] no driveline part has"));
  std::string gap = kBase;
  gap.replace(gap.find("stiffness: k, damping: 2}"), 25,
              "stiffness: k, damping: 2, backlash: 1e14}");
  EXPECT_THAT(Warnings(gap), HasSubstr("test.yaml:10:61: couplings.ps.backlash: a backlash of "
                                       "1e+14 rad is more than half a turn"));
  std::string modal = kBase;
  modal.replace(modal.find("damping: 2}"), 11, "damping: 0}");
  modal += "damping: {modal: 1.5}\n";
  EXPECT_THAT(Warnings(modal),
              HasSubstr("test.yaml:22:18: damping.modal: a modal damping ratio of 1.5 overdamps"));
}

// An engine in millimetres is warned at its key; a negative absolute pressure is refused at its
// row.
TEST(HostileInputs, AnEngineInMillimetresOrBelowVacuumIsNamed) {
  std::ifstream in(std::string(TORSION_MODELS_DIR) + "/DMF_engine.yaml");
  const std::string engine((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string bore = engine;
  bore.replace(bore.find("bore: 0.130"), 11, "bore: 79");
  EXPECT_THAT(Warnings(bore), HasSubstr("test.yaml:36:11: engines.truck.bore: 79: a bore [m] no "
                                        "engine has: the crank train's lengths are in metres"));
  std::string vacuum = engine;
  vacuum.replace(vacuum.find("[360, 2.515]"), 12, "[360, -0.5]");
  EXPECT_THAT(testing::ModelErrorOf(vacuum),
              HasSubstr("engines.truck.pressure.table[40]: an absolute cylinder pressure cannot "
                        "be negative: found '-0.5' bar"));
}

// An impossible design is not handed to a solver: its status says so, its objectives are NaN,
// as --set refuses the same value (the Python evaluate() returned OK and F1 = 6.3e17).
TEST(HostileInputs, AnImpossibleDesignIsInfeasibleNotSolved) {
  const auto model = testing::ModelFromText(kBase);
  const Evaluator ev(model, model->NominalParameters(), model->protocol(), model->speeds());
  std::vector<double> f(2);
  const double good[] = {0.2, 800}, negative[] = {-1.0, 800},
               nan[] = {std::numeric_limits<double>::quiet_NaN(), 800};
  EXPECT_EQ(ev.Evaluate(good, f.data()), EvalStatus::kOk);
  EXPECT_GT(f[0], 0.0);
  for (const double* design : {negative, nan}) {
    EXPECT_EQ(ev.Evaluate(design, f.data()), EvalStatus::kInfeasible);
    EXPECT_TRUE(std::isnan(f[0]) && std::isnan(f[1]));
  }
  EXPECT_THAT(model->DesignProblem(negative),
              HasSubstr("J_p = -1 is impossible: it is the inertia of node 'p', which must be "
                        "positive"));
  EXPECT_STREQ(ToString(EvalStatus::kInfeasible), "physically impossible design");
}

// --speed (Python: rpm=) picks the speed of the modes, which only pendulums make depend on it.
TEST(HostileInputs, AModesSpeedThatWouldNotActIsRefused) {
  const Analysis analysis = ResolveAnalysis(testing::ModelFromText(kBase), {}, {});
  EXPECT_DOUBLE_EQ(analysis.ModesSpeed(std::nullopt, "--speed"), 800.0);
  try {
    analysis.ModesSpeed(1000.0, "--speed");
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--speed: has no effect: the modes of this model do not "
                                    "change with the engine speed"));
  }
  const auto run = testing::RunCommand(std::string(TORSION_SIM) + " " + TORSION_MODELS_DIR +
                                       "/DMF.yaml --modes --speed 1000");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("--speed: has no effect"));
  // A torque table changes what drives the modes, not the modes: they need no speed (they were
  // refused for want of a --speed that was itself refused).
  const Analysis tabled = ResolveAnalysis(
      testing::ModelFromText(
          "format: 1\nname: tabled\nnodes: {p: {inertia: 0.2}, v: {shaft: engine}}\n"
          "couplings: {g: {between: [p, v], stiffness: 1.0e4, damping: 2}}\n"
          "torques: {e: {on: p, mean: {table: [[600, 100], [3000, 300]]}}}\n"),
      {}, {});
  EXPECT_NO_THROW(tabled.ModesSpeed(std::nullopt, "--speed"));
}

// Numbers in the model file: one rule with the command line's (a finite decimal number; no hex,
// no octal, no digit separators, no infinity, nothing that overflows, no quoted text).
struct FileCase {
  const char* name;
  const char* from;
  const char* to;
  const char* location;
  const char* says;
};

class BadNumber : public ::testing::TestWithParam<FileCase> {};

TEST_P(BadNumber, IsRefusedAtItsKey) {
  const FileCase& c = GetParam();
  std::string yaml = kBase;
  ASSERT_NE(yaml.find(c.from), std::string::npos) << c.from;
  yaml.replace(yaml.find(c.from), std::string(c.from).size(), c.to);
  const std::string message = testing::ModelErrorOf(yaml);
  EXPECT_THAT(message, HasSubstr(std::string("test.yaml:") + c.location + ": ")) << message;
  EXPECT_THAT(message, HasSubstr(c.says)) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadNumber,
    ::testing::Values(
        FileCase{"hex", "T_m: 100", "T_m: 0x64", "3:19",
                 "parameters.T_m: expected a finite number"},
        FileCase{"octal", "T_m: 100", "T_m: 0o144", "3:19", "expected a finite number"},
        FileCase{"separators", "T_m: 100", "T_m: 1_000", "3:19", "expected a finite number"},
        FileCase{"infinity", "T_m: 100", "T_m: .inf", "3:19", "expected a finite number"},
        FileCase{"overflow", "T_m: 100", "T_m: 1e400", "3:19", "expected a finite number"},
        FileCase{"nan", "T_m: 100", "T_m: .nan", "3:19", "expected a finite number"},
        FileCase{"quoted_parameter", "T_m: 100", "T_m: \"100\"", "3:19",
                 "expected a number, found the string \"100\" (remove the quotes)"},
        FileCase{"quoted_value", "{inertia: 0.5}", "{inertia: '0.5'}", "6:16",
                 "nodes.s.inertia: expected a number, found the string \"0.5\""},
        FileCase{"quoted_bound", "bounds: [0.1, 0.4]", "bounds: [0.1, \"0.4\"]", "15:37",
                 "found the string \"0.4\""},
        FileCase{"quoted_points", "points: 27", "points: \"27\"", "17:39",
                 "speeds.points: expected a number, found the string \"27\""},
        FileCase{"negative_inertia", "{inertia: 0.5}", "{inertia: -0.5}", "6:16",
                 "inertia of node 's' must be positive"},
        FileCase{"negative_stiffness", "stiffness: 5000}", "stiffness: -5000}", "11:36",
                 "stiffness of coupling 'sm' must not be negative"},
        FileCase{"one_speed", "points: 27", "points: 1", "17:39", "2 <= points <= 100000"},
        FileCase{"speeds_backwards", "to: 6000", "to: 700", "17:25", "to > from"},
        FileCase{"speed_zero", "from: 800", "from: 0", "17:16", "0 < from <= 100000"},
        FileCase{"unknown_parameter", "stiffness: k,", "stiffness: kk,", "10:36",
                 "unknown parameter 'kk' (did you mean 'k'?"},
        FileCase{"unknown_signal", "std_of: ps.torque", "std_of: pz.torque", "20:16",
                 "unknown signal 'pz.torque'"},
        FileCase{"unknown_law", "damping: 2}", "damping: 2, friction: {law: viscous}}", "10:67",
                 "expected 'coulomb', 'tanh' or 'lugre'"},
        FileCase{"unknown_protocol", "kind: steady", "kind: stationary", "18:18",
                 "expected 'transient' or 'steady'"}),
    [](const auto& info) { return std::string(info.param.name); });

// The file's other mistakes, each at its key: shapes, names, domains, rules between keys.
INSTANTIATE_TEST_SUITE_P(
    Keys, BadNumber,
    ::testing::Values(
        FileCase{"bounds_reversed", "bounds: [0.1, 0.4]", "bounds: [0.4, 0.1]", "15:31",
                 "design.J_p.bounds: lower bound exceeds upper bound"},
        FileCase{"unknown_key", "{inertia: 0.5}", "{inertia: 0.5, inertya: 1}", "6:21",
                 "nodes.s.inertya: unknown key (did you mean 'inertia'?)"},
        FileCase{"duplicate_parameter", "T_m: 100, a: 50", "T_m: 100, a: 50, T_m: 5", "3:31",
                 "parameters.T_m: duplicate name"},
        FileCase{"order_zero", "order: 2", "order: 0", "13:53",
                 "torques.e.harmonics[0].order: must be positive"},
        FileCase{"divide_by_zero", "F2: {sum_of: [J_p]}", "F2: {sum_of: [J_p], divide_by: 0}",
                 "21:34", "the divisor of objective 'F2' must be positive"},
        FileCase{"both_kinds", "F2: {sum_of: [J_p]}", "F2: {sum_of: [J_p], std_of: ps.torque}",
                 "21:7", "give exactly one of 'std_of' (a signal) or 'sum_of' (parameters)"},
        FileCase{"points_fraction", "points: 27", "points: 27.5", "17:39",
                 "speeds.points: expected a whole number, found '27.5'"},
        FileCase{"speed_too_high", "to: 6000", "to: 1e6", "17:25",
                 "speeds.to: must satisfy 0 < to <= 100000"},
        FileCase{"format_two", "format: 1", "format: 2", "1:9", "the only format is 1"},
        FileCase{"second_document", "F2: {sum_of: [J_p]}\n",
                 "F2: {sum_of: [J_p]}\n---\nformat: 1\n", "22:1",
                 "a second YAML document ('---'): a model file holds one model"},
        FileCase{"self_coupling", "[p, s], stiffness: k", "[p, p], stiffness: k", "10:18",
                 "couplings.ps.between: a coupling needs two different nodes"},
        FileCase{"unknown_node", "[s, m], stiffness: 5000", "[s, q], stiffness: 5000", "11:21",
                 "unknown node 'q' (did you mean 'p'?)"},
        FileCase{"torque_unknown_node", "{e: {on: p,", "{e: {on: pp,", "13:19",
                 "torques.e.on: unknown node 'pp' (did you mean 'p'?)"},
        FileCase{"nominal_nan", "{nominal: 800,", "{nominal: .nan,", "16:16",
                 "design.k.nominal: expected a finite number"},
        FileCase{"spaced_name", "name: hostile", "name: 'my model'", "2:7",
                 "expected a name (letters, digits, _), found 'my model'"},
        FileCase{"negative_damping", "damping: 2}", "damping: -2}", "10:48",
                 "the damping of coupling 'ps' must not be negative"},
        FileCase{"over_time", "over: speeds", "over: time", "20:33",
                 "the only integration domain is 'speeds'"},
        FileCase{"scenario_unknown", "objectives:", "scenarios: {hot: {T_x: 3}}\nobjectives:",
                 "19:19", "scenarios.hot.T_x: unknown parameter 'T_x' (did you mean 'T_m'?)"},
        FileCase{"scenario_design", "objectives:", "scenarios: {hot: {J_p: 3}}\nobjectives:",
                 "19:19", "'J_p' is a design parameter; scenarios set fixed parameters"},
        FileCase{"duration_negative", "protocol: {kind: steady}",
                 "protocol: {kind: transient, duration: -1}", "18:39",
                 "protocol.duration: must satisfy 0 < duration <= 100000"},
        FileCase{"steady_duration", "protocol: {kind: steady}",
                 "protocol: {kind: steady, duration: 2}", "18:11",
                 "a steady protocol takes no 'start' or 'duration'"},
        FileCase{"phase_nan", "amplitude: a}", "amplitude: a, phase: .nan}", "13:77",
                 "torques.e.harmonics[0].phase: expected a number or a parameter name"},
        FileCase{"harmonics_map", "harmonics: [{order: 2, amplitude: a}]",
                 "harmonics: {order: 2, amplitude: a}", "13:44",
                 "torques.e.harmonics: expected a list, found a mapping"},
        FileCase{"study_block_typo", "F2: {sum_of: [J_p]}\n",
                 "F2: {sum_of: [J_p]}\nstudy: {paretto: {population: 10}}\n", "22:9",
                 "study.paretto: unknown key (did you mean 'pareto'?)"},
        FileCase{"population_odd", "F2: {sum_of: [J_p]}\n",
                 "F2: {sum_of: [J_p]}\nstudy: {pareto: {population: 11}}\n", "22:30",
                 "population even and 4 <= population <= 100000, found 11"},
        FileCase{"reference_short", "F2: {sum_of: [J_p]}\n",
                 "F2: {sum_of: [J_p]}\nstudy: {pareto: {reference: [1]}}\n", "22:29",
                 "study.pareto.reference: expected a list of numbers, one per objective"},
        FileCase{"modal_list_short", "F2: {sum_of: [J_p]}\n",
                 "F2: {sum_of: [J_p]}\ndamping: {modal: [0.02]}\n", "22:10",
                 "the network has 2 elastic modes, the list 1 ratios"},
        FileCase{"modal_list_long", "F2: {sum_of: [J_p]}\n",
                 "F2: {sum_of: [J_p]}\ndamping: {modal: [0.02, 0.03, 0.04]}\n", "22:10",
                 "the network has 2 elastic modes, the list 3 ratios"}),
    [](const auto& info) { return std::string(info.param.name); });

// A stage that reverses says so (`reverses: true`); a negative ratio is refused with that hint.
TEST(HostileInputs, ANegativeGearRatioPointsToReverses) {
  std::string yaml = kBase;
  yaml.replace(yaml.find("  v: {shaft: engine}\n"), 0, "  w: {inertia: 0.1}\n");
  yaml.replace(yaml.find("torques:"), 0, "gears: {g: {between: [s, w], ratio: -3}}\n");
  EXPECT_THAT(testing::ModelErrorOf(yaml),
              HasSubstr("gears.g.ratio: a gear ratio is a magnitude and must be positive; a stage "
                        "whose output turns against its input says so with 'reverses: true'"));
  yaml.replace(yaml.find("ratio: -3"), 9, "ratio: 3, reverses: true");
  EXPECT_EQ(testing::ModelErrorOf(yaml), "");
}

// A damper to the engine's shaft behind a gear would drag (its ends turn at different mean
// speeds): refused at the damper, with the way to write a damper to ground there.
TEST(HostileInputs, ADamperToGroundBehindAGearIsNamedWithTheWayToWriteIt) {
  std::string yaml = kBase;
  yaml.replace(yaml.find("  v: {shaft: engine}\n"), 0, "  w: {inertia: 0.1}\n  g: {inertia: 1}\n");
  yaml.replace(yaml.find("torques:"), 0, "gears: {i: {between: [s, w], ratio: 3}}\n");
  yaml.replace(yaml.find("  mv:"), 0, "  wv: {between: [w, v], stiffness: 0, damping: 3}\n");
  EXPECT_THAT(testing::ModelErrorOf(yaml),
              HasSubstr("test.yaml:14:3: couplings.wv: coupling 'wv' is a damper alone between "
                        "nodes turning at 0.333333 and 1 × the engine's mean speed: it would carry "
                        "a mean drag torque"));
  // Written as docs/guide/drivelines.md says: to g, geared from the shaft by the same ratio.
  yaml.replace(yaml.find("wv: {between: [w, v]"), 20, "wv: {between: [w, g]");
  yaml.replace(yaml.find("gears: {i:"), 10, "gears: {ground: {between: [v, g], ratio: 3}, i:");
  EXPECT_EQ(testing::ModelErrorOf(yaml), "");
}

// Two models of one name given to one torsion-opt would share a results folder: refused by name
// (it read "another run is writing into this folder", the run's own lock).
TEST(HostileInputs, TwoModelsOfOneNameAreRefusedBeforeAnyWork) {
  const std::string model = std::string(TORSION_MODELS_DIR) + "/DMF.yaml";
  const auto run = testing::RunCommand(std::string(TORSION_OPT) + " " + model + " " + model +
                                       " --out /nonexistent/never-written");
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, HasSubstr("are both named 'DMF': their results would share a folder"));
}

// A misspelt method is named with its near neighbour, case aside (SLSQP for slsqp).
TEST(HostileInputs, AMethodInCapitalsIsAKnownMethodMisspelt) {
  EXPECT_EQ(DidYouMean("SLSQP", {"ceres", "cobyla", "slsqp"}), " (did you mean 'slsqp'?)");
  EXPECT_EQ(DidYouMean("Sobol2", {"mdrm", "sobol"}), " (did you mean 'sobol'?)");
  EXPECT_EQ(DidYouMean("lbfgs", {"ceres", "cobyla", "slsqp"}), "");
}

// Free networks: a time history takes a net mean torque (from rest, as a step profile); an
// explicit exact solver is refused everywhere it would not be the modal closed form.
TEST(HostileInputs, AFreeNetworkHasOneRuleForMeansAndTheExactSolver) {
  const std::string sim =
      std::string(TORSION_SIM) + " " + TORSION_MODELS_DIR + "/truck_driveline.yaml --set T_road=0 ";
  testing::TempDir tmp{"torsion_free_time"};
  const auto time = testing::RunCommand(sim + "--time 1000 --end 0.2 --out " + tmp.path.string());
  EXPECT_EQ(time.status, 0) << time.err;
  const std::string out = " --out " + tmp.path.string();
  for (const std::string& action :
       {"--time 1000 --end 0.2" + out, "--sweep --protocol transient --duration 2" + out,
        std::string("--protocol transient --duration 2")}) {
    const auto run = testing::RunCommand(std::string(TORSION_SIM) + " " + TORSION_MODELS_DIR +
                                         "/truck_driveline.yaml --solver exact " + action);
    EXPECT_EQ(run.status, 2) << action;
    EXPECT_THAT(run.err, HasSubstr("--solver: the exact solver is the modal closed form, which "
                                   "needs every part of the network held by a spring"))
        << action;
  }
  const auto vanloan = testing::RunCommand(
      std::string(TORSION_SIM) + " " + TORSION_MODELS_DIR +
      "/truck_driveline.yaml --solver vanloan --protocol transient --duration 2 --json");
  EXPECT_EQ(vanloan.status, 0) << vanloan.err;
}

// Flags: every number finite and in its domain, every option one that acts, exit status 2 and
// the flag named, before any work.
struct FlagCase {
  const char* name;
  const char* program;  // torsion-sim, torsion-opt, torsion-gsa
  const char* args;
  const char* says;
};

class BadFlag : public ::testing::TestWithParam<FlagCase> {};

TEST_P(BadFlag, StopsWithExitTwoNamingTheFlag) {
  const FlagCase& c = GetParam();
  const std::string program = std::string(c.program) == "torsion-sim"   ? TORSION_SIM
                              : std::string(c.program) == "torsion-opt" ? TORSION_OPT
                                                                        : TORSION_GSA;
  // A study that got through would write nowhere: its folder cannot be made.
  const std::string out =
      std::string(c.program) == "torsion-sim" ? "" : " --out /nonexistent/never-written";
  const auto run =
      testing::RunCommand(program + " " + TORSION_MODELS_DIR + "/DMF.yaml " + c.args + out);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr(c.says));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadFlag,
    ::testing::Values(
        FlagCase{"time_nan", "torsion-sim", "--time nan", "--time: expected a finite number"},
        FlagCase{"time_inf", "torsion-sim", "--time inf", "--time: expected a finite number"},
        FlagCase{"time_negative", "torsion-sim", "--time -5", "--time"},
        FlagCase{"end_nan", "torsion-sim", "--time 1000 --end nan", "--end: expected a finite"},
        FlagCase{"step_nan", "torsion-sim", "--time 1000 --step nan", "--step: expected a finite"},
        FlagCase{"step_huge", "torsion-sim", "--time 1000 --step 1e9", "--step"},
        FlagCase{"speed_nan", "torsion-sim", "--modes --speed nan", "--speed: expected a finite"},
        FlagCase{"speed_idle", "torsion-sim", "--modes --speed 1000", "--speed: has no effect"},
        FlagCase{"set_nan", "torsion-sim", "--set J_s=nan", "--set J_s: expected a finite"},
        FlagCase{"set_hex", "torsion-sim", "--set k_ps=0x10", "--set k_ps: expected a finite"},
        FlagCase{"set_empty", "torsion-sim", "--set J_s=", "--set J_s"},
        FlagCase{"set_negative", "torsion-sim", "--set J_s=-1", "J_s = -1 is impossible"},
        FlagCase{"set_unknown", "torsion-sim", "--set J_x=1", "did you mean"},
        FlagCase{"speeds_nan", "torsion-sim", "--speeds 600:nan:5", "--speeds: expected a finite"},
        FlagCase{"speeds_one", "torsion-sim", "--speeds 600:2000:1", "--speeds: must satisfy 2 <="},
        FlagCase{"duration_zero", "torsion-sim", "--duration 0", "--duration"},
        FlagCase{"duration_steady", "torsion-sim", "--protocol steady --duration 5",
                 "--duration: has no effect with the steady protocol"},
        FlagCase{"gsa_duration_negative", "torsion-gsa", "--duration -1", "--duration"},
        FlagCase{"gsa_duration_steady", "torsion-gsa", "--protocol steady --duration 5",
                 "--duration: has no effect with the steady protocol"},
        FlagCase{"tolerance_huge", "torsion-sim", "--solver integrator --tolerance 0.5",
                 "--tolerance"},
        FlagCase{"two_actions", "torsion-sim", "--modes --sweep", "choose one action"},
        FlagCase{"orders_idle", "torsion-sim", "--modes --orders 2", "--orders: has no effect"},
        FlagCase{"opt_population_odd", "torsion-opt", "--population 61",
                 "--population: must "
                 "satisfy"},
        FlagCase{"opt_generations_nan", "torsion-opt", "--generations nan", "--generations"},
        FlagCase{"opt_time_rpm_nan", "torsion-opt", "--time-rpm nan",
                 "--time-rpm: expected a "
                 "finite"},
        FlagCase{"opt_seed_negative", "torsion-opt", "--seed -1", "--seed"},
        FlagCase{"gsa_method", "torsion-gsa", "--method sobol2", "sobol2"},
        FlagCase{"gsa_samples_zero", "torsion-gsa", "--method sobol --samples 0", "--samples"},
        FlagCase{"gsa_cov_nan", "torsion-gsa", "--cov nan", "--cov"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace torsion
