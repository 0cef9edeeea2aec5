// Strict loading: every malformed model is a ModelError with file:line:col and the key path.
#include "torsion/model_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_models.hpp"

namespace torsion {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

const std::string kGood = R"(format: 1
name: tiny
parameters: {T_m: 300, a_e: 500}
nodes:
  p: {inertia: J_p}
  s: {inertia: 0.5}
  v: {shaft: engine}
couplings:
  ps: {between: [p, s], stiffness: k_ps, damping: 10}
  g: {between: [s, v], stiffness: 1.0e5, damping: 0.1}
torques:
  engine: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: a_e}]}
design:
  J_p: {nominal: 1.0, bounds: [0.2, 2.0]}
  k_ps: {nominal: 5000, bounds: [2000, 12000]}
scenarios:
  low: {T_m: 300, a_e: 500}
speeds: {from: 600, to: 2000, points: 15}
protocol: {kind: transient, duration: 9.3}
objectives:
  F1: {std_of: g.torque, over: speeds, divide_by: T_m}
  F2: {sum_of: [J_p], divide_by: 4.05}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

// kGood with a pendulum `cp: BLOCK` (line 12) on its own lines before the torques.
std::string WithPendulum(const std::string& block) {
  return Replace(kGood, "torques:\n", "pendulums:\n  cp: " + block + "\ntorques:\n");
}

// kGood with `profile: BLOCK` on its engine torque (line 12).
std::string WithProfile(const std::string& block) {
  return Replace(kGood, "amplitude: a_e}]}", "amplitude: a_e}], profile: " + block + "}");
}

TEST(ModelIo, GoodModelLoads) {
  const auto model = testing::ModelFromText(kGood);
  EXPECT_EQ(model->name(), "tiny");
  EXPECT_EQ(model->design_space().size(), 2);
  EXPECT_EQ(model->dof_names().size(), 2u);
  EXPECT_TRUE(model->warnings().empty());
}

TEST(ModelIo, ACouplingWithoutDampingIsAnUndampedSpring) {
  const auto without = testing::ModelFromText(Replace(kGood, ", damping: 0.1}", "}"));
  const auto with_zero = testing::ModelFromText(Replace(kGood, "damping: 0.1}", "damping: 0}"));
  const auto params = without->NominalParameters();
  const Network a = without->Assemble(params.data(), {}),
                b = with_zero->Assemble(params.data(), {});
  EXPECT_EQ(a.C, b.C);
  EXPECT_EQ(a.C(1, 1), 10.0);  // only the damper of ps is left on s
}

struct BadCase {
  const char* name;
  std::string yaml;
  const char* location;  // "line:col" the message must name
  const char* says;      // a phrase the message must contain
};

std::vector<BadCase> BadCases() {
  return {
      {"unknown_top_key", kGood + "colour: red\n", "23:1", "unknown key"},
      {"misspelled_key", Replace(kGood, "stiffness: k_ps", "stifness: k_ps"), "9:25",
       "did you mean 'stiffness'"},
      {"missing_key", Replace(kGood, "{between: [p, s], ", "{"), "9:7", "missing key 'between'"},
      {"wrong_type", Replace(kGood, "points: 15", "points: many"), "18:39",
       "expected a finite number"},
      {"fractional_count", Replace(kGood, "points: 15", "points: 1.5"), "18:39", "whole number"},
      {"unknown_node", Replace(kGood, "[p, s]", "[p, q]"), "9:21", "unknown node 'q'"},
      {"duplicate_node",
       Replace(kGood, "  s: {inertia: 0.5}\n", "  s: {inertia: 0.5}\n  s: {inertia: 1}\n"), "7:3",
       "duplicate name"},
      {"duplicate_parameter",
       Replace(kGood, "{T_m: 300, a_e: 500}\nnodes", "{T_m: 300, a_e: 500, J_p: 1}\nnodes"), "3:34",
       "defined twice"},
      // A literal 0 is a massless node; its couplings may not damp.
      {"massless_node_with_damper", Replace(kGood, "inertia: 0.5", "inertia: 0"), "9:51",
       "a damper at massless node 's'"},
      {"massless_node_with_torque",
       Replace(Replace(kGood, "s: {inertia: 0.5}", "s: {inertia: 0.5}\n  m: {inertia: 0}"),
               "torques:\n", "torques:\n  t: {on: m, mean: 1}\n"),
       "13:11", "a torque on massless node 'm'"},
      {"massless_node_with_law",
       Replace(Replace(kGood, "s: {inertia: 0.5}", "s: {inertia: 0.5}\n  m: {inertia: 0}"),
               "couplings:\n",
               "couplings:\n  b: {between: [s, m], stiffness: 1, damping: 0, "
               "backlash: 0.1}\n"),
       "10:3", "a coupling law (stages, backlash, friction) at massless node 'm'"},
      {"zero_parameter_inertia", Replace(kGood, "J_p: {nominal: 1.0", "J_p: {nominal: 0.0"), "14:3",
       "must be positive"},
      {"shaft_and_stiffness",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, shaft: {length: 1, outer_diameter: 0.05, shear_modulus: 8e10, "
               "density: 7800}, damping: 10}"),
       "9:49", "give one of 'stiffness'"},
      {"shaft_with_backlash",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "shaft: {length: 1, outer_diameter: 0.05, shear_modulus: 8e10, density: 7800}, "
               "damping: 10, backlash: 0.01}"),
       "9:32", "a shaft from geometry is linear"},
      {"shaft_hollow_beyond_its_wall",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "shaft: {length: 1, outer_diameter: 0.05, inner_diameter: 0.06, shear_modulus: "
               "8e10, density: 7800}, damping: 10}"),
       "9:82", "inner diameter 0.06 of a shaft must be below its outer diameter 0.05"},
      {"shaft_no_elements",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "shaft: {length: 1, outer_diameter: 0.05, shear_modulus: 8e10, density: 7800, "
               "elements: 0}, damping: 10}"),
       "9:112", "1 to 200 elements"},
      {"shaft_missing_density",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "shaft: {length: 1, outer_diameter: 0.05, shear_modulus: 8e10}, damping: 10}"),
       "9:32", "missing key 'density'"},
      {"modal_damping_list_of_the_wrong_length", kGood + "damping: {modal: [0.02, 0.03, 0.04]}\n",
       "23:10", "the network has 2 elastic modes, the list 3 ratios"},
      // at its '---'
      {"second_document", kGood + "---\nname: other\n", "23:1", "a second YAML document"},
      {"modal_damping_list_of_one_for_two_modes", kGood + "damping: {modal: [0.02]}\n", "23:10",
       "the network has 2 elastic modes, the list 1 ratios"},
      {"modal_damping_negative", kGood + "damping: {modal: -0.02}\n", "23:18",
       "must not be negative"},
      {"gear_ratio_missing", kGood + "gears: {i: {between: [p, s]}}\n", "23:12",
       "missing key 'ratio'"},
      {"gear_ratio_zero", kGood + "gears: {i: {between: [p, s], ratio: 0}}\n", "23:37",
       "must be positive"},
      {"gear_unknown_node", kGood + "gears: {i: {between: [p, x], ratio: 2}}\n", "23:26",
       "unknown node 'x'"},
      {"gear_ratio_design_parameter", kGood + "gears: {i: {between: [p, s], ratio: k_ps}}\n",
       "23:37", "cannot be a design parameter"},
      {"gear_loop",
       kGood + "gears: {i: {between: [p, s], ratio: 2}, j: {between: [s, p], ratio: 0.5}}\n",
       "23:41", "closes a loop of rigid gears"},
      {"gear_winds_a_coupling_up", kGood + "gears: {i: {between: [s, v], ratio: 2}}\n", "23:9",
       "turn at 0.5 × the engine's mean speed, but another path turns it at 1 ×"},
      {"negative_stiffness", Replace(kGood, "stiffness: 1.0e5", "stiffness: -1.0e5"), "10:35",
       "must not be negative"},
      {"negative_damping_bound",
       Replace(kGood, "J_p: {nominal: 1.0, bounds: [0.2, 2.0]}",
               "J_p: {nominal: 1.0, bounds: [-0.2, 2.0]}"),
       "14:3", "must be positive"},
      {"bounds_reversed", Replace(kGood, "bounds: [2000, 12000]", "bounds: [12000, 2000]"), "15:33",
       "lower bound exceeds upper bound"},
      {"unknown_parameter", Replace(kGood, "stiffness: k_ps", "stiffness: k_pss"), "9:36",
       "did you mean 'k_ps'"},
      {"invalid_yaml", Replace(kGood, "nodes:\n", "nodes: [\n"), "", "invalid YAML"},
      {"empty_file", "", "1:1", "file is empty"},
      {"only_comments", "# a model\n\n  # to come\n", "1:1", "file is empty"},
      // yaml-cpp reads no document from a line starting with ',' (and its LoadAll never ended)
      {"unreadable_start", "# a model\n ,ormat: 1\nname: x\n", "2:2",
       "no model can be read from here"},
      {"unknown_signal", Replace(kGood, "std_of: g.torque", "std_of: g.torq"), "21:16",
       "unknown signal"},
      {"bad_protocol", Replace(kGood, "kind: transient", "kind: periodic"), "19:18",
       "expected 'transient' or 'steady'"},
      {"not_a_mapping", Replace(kGood, "p: {inertia: J_p}", "p: [J_p]"), "5:6",
       "expected a mapping"},
      {"scenario_unknown_parameter", Replace(kGood, "low: {T_m: 300", "low: {T_M: 300"), "17:9",
       "unknown parameter 'T_M'"},
      {"torque_on_shaft", Replace(kGood, "{on: p,", "{on: v,"), "12:16", "no effect"},
      {"infinite_value", Replace(kGood, "damping: 10}", "damping: .inf}"), "9:51",
       "expected a number"},
      {"huge_value", Replace(kGood, "damping: 10}", "damping: 1e300}"), "9:51", "supported range"},
      {"absurd_speed", Replace(kGood, "to: 2000", "to: 2e9"), "18:25", "0 < to <= 100000"},
      {"zero_divisor", Replace(kGood, "divide_by: 4.05", "divide_by: 0"), "22:34",
       "must be positive"},
      // every limit of a model file is checked at load, at its key.
      {"odd_population", kGood + "study:\n  pareto: {population: 5}\n", "24:24",
       "study.pareto.population: must satisfy population even"},
      {"too_many_generations",
       kGood + "study:\n  pareto: {population: 100000, generations: 100000}\n", "24:45",
       "1e9 evaluations"},
      {"elite_count_above_population",
       kGood + "study:\n  pareto: {population: 10, elite_count: 11}\n", "24:41",
       "elite_count <= population"},
      {"negative_seed", kGood + "study:\n  pareto: {seed: -1}\n", "24:18", "seed"},
      {"sensitivity_points", kGood + "study:\n  sensitivity: {points: 0}\n", "24:25",
       "study.sensitivity.points: must satisfy 1 <= points <= 64"},
      {"sensitivity_cov", kGood + "study:\n  sensitivity: {cov: 1.5}\n", "24:22", "0 < cov < 1"},
      {"refine_iterations", kGood + "study:\n  refine: {method: cobyla, max_iterations: 0}\n",
       "24:44", "study.refine.max_iterations: must satisfy 1 <= max_iterations <= 100000"},
      {"refine_gap_points", kGood + "study:\n  refine: {gap_points: 2000}\n", "24:24",
       "0 <= gap_points <= 1000"},
      {"fit_starts", kGood + "study:\n  fit: {starts: 0}\n", "24:17",
       "study.fit.starts: must satisfy 1 <= starts <= 10000"},
      {"fit_unknown_key", kGood + "study:\n  fit: {stars: 3}\n", "24:9",
       "study.fit.stars: unknown key (did you mean 'starts'?)"},
      {"fit_unknown_loss", kGood + "study:\n  fit: {loss: {tukey: 1}}\n", "24:16",
       "study.fit.loss: expected none, {huber: δ} or {cauchy: δ}"},
      {"fit_loss_scale", kGood + "study:\n  fit: {loss: {huber: -1}}\n", "24:23",
       "study.fit.loss.huber: the loss's scale δ is > 0"},
      {"fit_no_parameters", kGood + "study:\n  fit: {parameters: []}\n", "24:21",
       "study.fit.parameters: expected a list of names"},
      {"fit_no_data", kGood + "study:\n  fit: {data: []}\n", "24:15",
       "study.fit.data: expected a list of data files"},
      {"long_window", Replace(kGood, "duration: 9.3", "duration: 2e5"), "19:39",
       "0 < duration <= 100000"},
      // a grid of one speed, or of zero width, has no integral over speeds.
      {"one_speed_point", Replace(kGood, "points: 15", "points: 1"), "18:39", "2 <= points"},
      {"zero_width_speeds", Replace(kGood, "to: 2000", "to: 600"), "18:25", "to > from"},
      // coupling laws — stages, backlash, friction.
      {"breaks_not_increasing",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "spring: {breaks: [0.05, 0.02], stiffness: [k_ps, 2e4, 4e4]}, damping: 10}"),
       "9:49", "breaks of a spring must increase"},
      {"break_not_positive",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "spring: {breaks: [0], stiffness: [k_ps, 2e4]}, damping: 10}"),
       "9:43", "spring break of coupling 'ps' must be positive"},
      {"stiffness_count",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "spring: {breaks: [0.05], stiffness: [k_ps]}, damping: 10}"),
       "9:61", "expected 2 stiffnesses"},
      {"negative_stage",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "spring: {breaks: [0.05], stiffness: [k_ps, -2e4]}, damping: 10}"),
       "9:68", "stage stiffness of coupling 'ps' must not be negative"},
      {"stiffness_and_spring",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, spring: {breaks: [0.05], stiffness: [1, 2]}, damping: 10}"),
       "9:50", "give one of 'stiffness'"},
      {"neither_stiffness_nor_spring",
       Replace(kGood, "stiffness: k_ps, damping: 10}", "damping: 10}"), "9:7",
       "missing key 'stiffness'"},
      {"coast_stiffness_count",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "spring: {breaks: [0.05], stiffness: [k_ps, 2e4], coast: {breaks: [0.1], stiffness: "
               "[1]}}, damping: 10}"),
       "9:108", "expected 2 stiffnesses"},
      {"negative_gap",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, damping: 10, backlash: -0.01}"),
       "9:65", "backlash of coupling 'ps' must not be negative"},
      {"two_objective_kinds",
       Replace(kGood, "F2: {sum_of: [J_p], divide_by: 4.05}",
               "F2: {sum_of: [J_p], std_of: g.torque, over: speeds}"),
       "22:7", "give exactly one of 'std_of' (a signal) or 'sum_of' (parameters)"},
      {"over_on_a_sum",
       Replace(kGood, "F2: {sum_of: [J_p], divide_by: 4.05}", "F2: {sum_of: [J_p], over: speeds}"),
       "22:29", "objectives.F2.over: 'over' belongs to 'std_of'"},
      {"std_without_over",
       Replace(kGood, "F1: {std_of: g.torque, over: speeds, divide_by: T_m}",
               "F1: {std_of: g.torque, divide_by: T_m}"),
       "21:7", "missing key 'over'"},
      {"unknown_law",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, damping: 10, friction: {law: viscous, torque: 5}}"),
       "9:71", "expected 'coulomb', 'tanh' or 'lugre'"},
      {"missing_law",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, damping: 10, friction: {torque: 5}}"),
       "9:65", "missing key 'law'"},
      {"missing_law_parameter",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, damping: 10, friction: {law: tanh, torque: 5}}"),
       "9:65", "missing key 'speed'"},
      {"key_of_another_law",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, damping: 10, friction: {law: coulomb, torque: 5, speed: 1}}"),
       "9:91", "friction.speed: unknown key; allowed here: law, torque, static"},
      {"lugre_sigma0",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, damping: 10, friction: {law: lugre, sigma0: 0, sigma1: 1, sigma2: "
               "0, coulomb: 5, static: 6, stribeck_speed: 0.1}}"),
       "9:86", "sigma0 of coupling 'ps' must be positive"},
      {"static_below_sliding",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, damping: 10, friction: {law: coulomb, torque: 5, static: 4}}"),
       "9:99", "static friction torque 4 is below the sliding one 5"},
      {"negative_friction",
       Replace(kGood, "stiffness: k_ps, damping: 10}",
               "stiffness: k_ps, damping: 10, friction: {law: coulomb, torque: -5}}"),
       "9:88", "friction torque of coupling 'ps' must not be negative"},
      {"pendulum_on_a_shaft", WithPendulum("{on: v, mass: 1, radius: 0.1, length: 0.01}"), "12:12",
       "a pendulum on shaft 'v' is never excited"},
      {"pendulum_unknown_node", WithPendulum("{on: q, mass: 1, radius: 0.1, length: 0.01}"),
       "12:12", "unknown node 'q'"},
      {"pendulum_negative_mass", WithPendulum("{on: s, mass: -1, radius: 0.1, length: 0.01}"),
       "12:21", "the mass of pendulum 'cp' must be positive"},
      {"pendulum_zero_length", WithPendulum("{on: s, mass: 1, radius: 0.1, length: 0}"), "12:45",
       "the length of pendulum 'cp' must be positive"},
      {"pendulum_missing_length", WithPendulum("{on: s, mass: 1, radius: 0.1}"), "12:7",
       "missing key 'length'"},
      {"pendulum_misspelled_key", WithPendulum("{on: s, mass: 1, radus: 0.1, length: 0.01}"),
       "12:24", "did you mean 'radius'"},
      {"pendulum_negative_damping",
       WithPendulum("{on: s, mass: 1, radius: 0.1, length: 0.01, damping: -1}"), "12:60",
       "the damping of pendulum 'cp' must not be negative"},
      {"pendulum_named_like_a_coupling",
       Replace(WithPendulum("{on: s, mass: 1, radius: 0.1, length: 0.01}"), "  cp: {", "  ps: {"),
       "12:3", "a pendulum needs a name of its own"},
      {"pendulum_with_modal_damping",
       WithPendulum("{on: s, mass: 1, radius: 0.1, length: 0.01}") + "damping: {modal: 0.05}\n",
       "25:10", "modal damping and centrifugal pendulums do not mix"},
      {"table_not_increasing",
       Replace(kGood, "amplitude: a_e}", "amplitude: {table: [[800, 100], [700, 200]]}}"), "12:86",
       "the speeds of a table must increase row by row"},
      {"table_of_one_row", Replace(kGood, "amplitude: a_e}", "amplitude: {table: [[800, 100]]}}"),
       "12:72", "a table needs at least two rows"},
      {"table_row_of_three",
       Replace(kGood, "amplitude: a_e}", "amplitude: {table: [[800, 100, 3], [900, 1]]}}"), "12:73",
       "expected a row [rpm, value]"},
      {"table_misspelled",
       Replace(kGood, "amplitude: a_e}", "amplitude: {tabel: [[800, 100], [900, 1]]}}"), "12:65",
       "did you mean 'table'"},
      {"table_where_no_speed_value_goes",
       Replace(kGood, "stiffness: k_ps,", "stiffness: {table: [[800, 1], [900, 2]]},"), "9:36",
       "expected a number or a parameter name"},
      {"profile_of_two_kinds",
       WithProfile("{step: {at: 1, value: 2}, ramp: {start: 0, end: 1, value: 3}}"), "12:80",
       "give one of 'step', 'ramp' or 'table'"},
      {"profile_ramp_backwards", WithProfile("{ramp: {start: 2, end: 1, value: 3}}"), "12:103",
       "must come after 'start'"},
      {"profile_table_backwards", WithProfile("{table: [[0, 0], [0.5, 1], [0.2, 2]]}"), "12:108",
       "the times of a profile must not decrease"},
      {"profile_step_before_zero", WithProfile("{step: {at: -1, value: 2}}"), "12:92",
       "must not be negative"},
      {"profile_misspelled", WithProfile("{step: {at: 1, valu: 2}}"), "12:95",
       "did you mean 'value'"},
  };
}

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadModel : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadModel, NamesFileLineColumnAndKey) {
  const BadCase& c = GetParam();
  const std::string message = testing::ModelErrorOf(c.yaml);
  ASSERT_FALSE(message.empty()) << "no error for " << c.name;
  EXPECT_THAT(message, HasSubstr("test.yaml")) << message;
  EXPECT_THAT(message, HasSubstr(c.says)) << message;
  if (std::string(c.location).empty()) {
    EXPECT_THAT(message, MatchesRegex("test\\.yaml(:[0-9]+:[0-9]+)?: .*")) << message;
  } else {
    EXPECT_THAT(message, HasSubstr(std::string("test.yaml:") + c.location + ":")) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadModel, ::testing::ValuesIn(BadCases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ModelIo, UnreadableFileIsAnError) {
  try {
    LoadModelSpec("/nonexistent/model.yaml");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("/nonexistent/model.yaml"));
  }
}

TEST(ModelIo, OversizedFileIsRefusedBeforeParsing) {
  const std::string huge = kGood + "# " + std::string(kMaxModelFileBytes, 'x') + "\n";
  try {
    ParseModelSpec(huge, "big.yaml");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("larger than"));
  }
}

TEST(ModelIo, NominalOutsideBoundsIsOnlyAWarning) {
  const auto model = testing::ShippedModel("psptsTMF");
  ASSERT_EQ(model->warnings().size(), 1u);
  EXPECT_THAT(model->warnings()[0], HasSubstr("k_ps"));
  EXPECT_THAT(model->warnings()[0], HasSubstr("outside the bounds"));
}

}  // namespace
}  // namespace torsion
