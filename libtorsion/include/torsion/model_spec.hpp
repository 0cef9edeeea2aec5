// ModelSpec: a model file as plain data, with the source mark of every entry so that later
// stages (compilation, --set, assembly) can still point at the line a problem comes from.
// Built by LoadModelSpec (model_io.hpp) or directly in code (tests, optimizers).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "torsion/coupling_law.hpp"
#include "torsion/crank_train.hpp"
#include "torsion/error.hpp"
#include "torsion/friction_law.hpp"
#include "torsion/objective_kind.hpp"
#include "torsion/protocol.hpp"
#include "torsion/speed_grid.hpp"
#include "torsion/speed_table.hpp"
#include "torsion/study_options.hpp"
#include "torsion/time_profile.hpp"

namespace torsion {

// A number, or the name of a parameter whose value is used (e.g. `stiffness: k_ps`), or, where
// a value may follow the engine speed (a torque's mean, a harmonic's amplitude and phase), a
// table against the speed.
struct ValueSpec {
  double number = 0.0;
  std::string parameter;  // empty: the value is `number` (or `table`)
  SpeedTable table;       // non-empty: `{table: [[rpm, value], …]}`
  SourceMark mark;
  std::string key_path;  // e.g. "couplings.ps.stiffness"

  static ValueSpec Number(double value) { return ValueSpec{value, "", {}, {}, ""}; }
  static ValueSpec Parameter(std::string name) {
    return ValueSpec{0.0, std::move(name), {}, {}, ""};
  }
};

// A named fixed value (scenario quantities such as T_m, a_e).
struct ParameterSpec {
  std::string name;
  double value = 0.0;
  SourceMark mark;
};

// A parameter that optimizers and sensitivity methods may vary.
struct DesignParameterSpec {
  std::string name;
  double nominal = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  SourceMark mark;
};

// An inertia (free degree of freedom) or a shaft (prescribed motion at the engine's mean
// speed: ground in the rotating frame).
struct NodeSpec {
  std::string name;
  bool is_shaft = false;
  ValueSpec inertia;  // kg·m², inertia nodes only; a literal 0: massless (condensed out)
  SourceMark mark;
};

// A spring characteristic with stages (`spring:` of a coupling, or its `coast:` side).
struct StagesSpec {
  std::vector<ValueSpec> breaks;     // x_1 < x_2 < … [rad], positive
  std::vector<ValueSpec> stiffness;  // one more than breaks [N·m/rad]
  SourceMark mark;
};

// `friction:` of a coupling: its law (friction_law.hpp) and the law's values, in its order.
struct FrictionSpec {
  const FrictionLaw* law = nullptr;  // nullptr: no friction
  std::vector<ValueSpec> values;
  std::vector<bool> given;  // per value: in the block (an optional one may be left out)
  SourceMark mark;
};

// A coupling given by its geometry: a uniform (hollow) circular shaft, stiffness G·J_p/L and its
// own inertia ρ·J_p·L (J_p = π(D⁴ − d⁴)/32), split into `elements` finite elements with internal
// nodes "<coupling>.1" … and per element the consistent inertia ρJ_pL_e/6·[[2, 1], [1, 2]]
// (openTorsion's) or half to each end (`mass: lumped`).
struct ShaftSpec {
  ValueSpec length, outer_diameter, inner_diameter = ValueSpec::Number(0.0), shear_modulus, density;
  int elements = 1;
  bool lumped = false;
  SourceMark mark;
};

// A coupling between two nodes: torque from `from` to `to`. Linear, T = k·x + c·ẋ with
// x = θ_from − θ_to (paper eq. 2 and 6), unless it has stages, a backlash gap or friction
// (coupling_law.hpp).
struct CouplingSpec {
  std::string name;
  std::string from, to;
  SourceMark from_mark, to_mark;
  ValueSpec stiffness;  // N·m/rad (when not staged)
  bool staged = false;  // `spring:` instead of `stiffness:`
  StagesSpec spring;    // drive side (x > 0), and coast side unless `coast` is given
  bool has_coast = false;
  StagesSpec coast;
  ValueSpec damping;  // N·m·s/rad; none given: undamped (0)
  bool has_backlash = false;
  ValueSpec backlash = ValueSpec::Number(0.0);  // total gap [rad]
  FrictionSpec friction;
  bool has_shaft = false;  // `shaft:` instead of `stiffness:` (linear)
  ShaftSpec shaft;
  SourceMark mark;

  // Anything beyond a linear spring–damper (even with values that make it linear).
  bool HasLaw() const { return staged || has_backlash || friction.law != nullptr; }
};

// A rigid gear stage (as Modelica's IdealGear): θ_from = ratio·θ_to and T_to = ratio·T_from;
// `to` turns at the mean speed of `from` divided by the ratio.
struct GearSpec {
  std::string name;
  std::string from, to;
  SourceMark from_mark, to_mark;
  ValueSpec ratio;        // a constant or a fixed parameter (scenarios select the gear)
  bool reverses = false;  // `to` turns against `from` (an idler-less external mesh)
  SourceMark mark;
};

// A centrifugal pendulum absorber on an inertia node (as in a DMF's secondary wheel): a mass m on
// a pivot at radius R from the axis, swinging on a length r. Linearized about its rotating
// equilibrium, its swing φ (relative to the radial line) adds a degree of freedom with inertia
// m·r², coupled to the node by m·r·(R + r), and a stiffness m·R·r·Ω² at the node's mean speed Ω:
// it is tuned to the engine order n = √(R/r) (times the node's speed factor behind gears).
// Identical pendulums on one node act as one of their total mass.
struct PendulumSpec {
  std::string name;
  std::string node;
  SourceMark node_mark;
  ValueSpec mass;                              // kg
  ValueSpec radius;                            // R, axis to pivot [m]
  ValueSpec length;                            // r, pivot to centre of mass [m]
  ValueSpec damping = ValueSpec::Number(0.0);  // viscous, on the swing φ [N·m·s/rad]
  SourceMark mark;
};

// amplitude·sin(order·ω·t + phase), ω the engine's mean speed [rad/s] (paper eq. 5).
struct HarmonicSpec {
  double order = 0.0;
  ValueSpec amplitude;  // N·m
  ValueSpec phase;      // rad
  SourceMark mark;
};

struct TorqueSpec {
  std::string name;
  std::string node;
  SourceMark node_mark;
  ValueSpec mean;  // N·m
  std::vector<HarmonicSpec> harmonics;
  TimeProfile profile;  // added in time histories and run-ups only; empty: none
  SourceMark profile_mark;
  SourceMark mark;
};

// An engine's cylinders as a torque source (crank_train.hpp): each cylinder's gas torque from a
// pressure trace over its cycle (or tabled tangential-pressure harmonics) and its oscillating
// mass's, on its throw, shifted by its firing angle.
struct EngineSpec {
  std::string name;
  std::vector<std::string> throws;  // nodes in cylinder order; one node: a rigid crank
  std::vector<SourceMark> throw_marks;
  SourceMark throws_mark;
  std::vector<int> firing_order;  // cylinder numbers 1 … N in firing sequence
  SourceMark firing_order_mark;
  std::vector<double> firing_angles;  // [°] per cylinder in cylinder order; empty: even firing
  SourceMark firing_angles_mark;
  EngineCycle cycle = EngineCycle::kFourStroke;
  ValueSpec bore, stroke, conrod;                         // m
  ValueSpec reciprocating_mass = ValueSpec::Number(0.0);  // kg per cylinder
  ValueSpec load = ValueSpec::Number(1.0);                // scales the gas torque
  double max_order = 12.0;
  // One of: a pressure trace over the crankcase [°, bar] from firing TDC over one cycle …
  std::vector<double> pressure_degrees, pressure_bar;
  // … or the tangential pressure's harmonics [bar]: p_t = Σ s·sin(qφ) + c·cos(qφ).
  std::vector<double> tangential_orders;
  std::vector<std::array<double, 2>> tangential_coefficients;  // [sin, cos]
  SourceMark source_mark;                                      // the pressure or tangential key
  SourceMark mark;
};

struct ScenarioSpec {
  std::string name;
  std::vector<ParameterSpec> values;  // overrides of parameters
  SourceMark mark;
};

struct ObjectiveSpec {
  std::string name;
  const ObjectiveKind* kind = nullptr;  // objective_kind.hpp: std_of, sum_of, …
  std::string signal;  // a kind on a signal: "<coupling>.torque", "<node>.angle|speed"
  SourceMark signal_mark;
  std::vector<std::string> parameters;  // a kind on parameters: their names
  std::vector<SourceMark> parameter_marks;
  ValueSpec divide_by = ValueSpec::Number(1.0);
  SourceMark mark;
};

// The analyses a model file sets up: which plugin, and its options (defaults and limits are
// those of the options structs).
struct StudySpec {
  struct Sensitivity {
    std::string method = "mdrm";
    SourceMark method_mark;  // checked against the program's plugins (torsion/study.hpp)
    SensitivityOptions options;
  } sensitivity;
  struct Pareto {
    std::string method = "nsga2";
    SourceMark method_mark;
    std::vector<std::string> objectives = {"F1", "F2"};
    std::vector<SourceMark> objective_marks;  // none when the file has no study.pareto.objectives
    ParetoOptions options;  // options.reference empty: 1.5 × the nominal design's objectives
  } pareto;
  struct Refine {
    std::string method = "slsqp";
    SourceMark method_mark;
    bool enabled = true;
    RefineOptions options;  // max_iterations, anchor and gap_points from the file
  } refine;
  // A calibration (torsion-fit): what it fits, to which data; flags override each key.
  struct Fit {
    std::vector<std::string> parameters;  // design parameters
    std::vector<SourceMark> parameter_marks;
    std::vector<std::string> data;  // order-data CSV files, relative to the model file
    std::vector<SourceMark> data_marks;
    FitOptions options;
  } fit;
  // How torsion-opt draws this model beside others (data of the comparison, not of the program).
  struct Report {
    std::string colour;    // gnuplot colour of its curves, "#rrggbb" or a name; "": the palette
    std::string baseline;  // model file (relative to this one) whose nominal design the sweep
                           // and time plots show beside the best design; "": this model's own
    SourceMark baseline_mark;
  } report;
  SourceMark mark;
};

// Damping known only as modal ratios: C = M·Φ·diag(2ζ_k ω_k)·Φᵀ·M over the undamped,
// mass-normalized elastic modes Φ (added to the couplings' dampers).
struct ModalDampingSpec {
  bool given = false;
  std::vector<ValueSpec> ratios;  // one for every elastic mode, or a list, lowest mode first
  bool per_mode = false;          // given as a list: exactly one ratio per elastic mode
  SourceMark mark;
};

struct ModelSpec {
  std::string file;  // where it was read from ("" if built in code)
  int format = 1;
  std::string name;
  std::string description;
  std::vector<ParameterSpec> parameters;
  std::vector<NodeSpec> nodes;
  std::vector<CouplingSpec> couplings;
  std::vector<GearSpec> gears;
  std::vector<PendulumSpec> pendulums;
  ModalDampingSpec damping;
  std::vector<TorqueSpec> torques;
  std::vector<EngineSpec> engines;
  std::vector<DesignParameterSpec> design;
  std::vector<ScenarioSpec> scenarios;
  // torques, speeds, protocol and objectives are needed only by the analyses that use them (a
  // model for its modes has none); speeds and protocol have defaults, so *_given says whether
  // the file gives them (a spec built in code has them).
  SpeedGrid speeds;
  SourceMark speeds_mark;
  bool speeds_given = true;
  Protocol protocol;
  SourceMark protocol_mark;
  bool protocol_given = true;
  std::vector<ObjectiveSpec> objectives;
  StudySpec study;
};

}  // namespace torsion
