/// @file
/// ModelSpec: a model file as plain data, with the source mark of every entry so that later
/// stages (compilation, --set, assembly) can still point at the line a problem comes from.
/// Built by LoadModelSpec (model_io.hpp) or directly in code (tests, optimizers).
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

/// A number, or the name of a parameter whose value is used (e.g. `stiffness: k_ps`), or, where
/// a value may follow the engine speed (a torque's mean, a harmonic's amplitude and phase), a
/// table against the speed.
struct ValueSpec {
  double number = 0.0;    ///< the value when no parameter or table is given
  std::string parameter;  ///< empty: the value is `number` (or `table`)
  SpeedTable table;       ///< non-empty: `{table: [[rpm, value], …]}`
  SourceMark mark;        ///< where it stands in the model file (for messages)
  std::string key_path;   ///< e.g. "couplings.ps.stiffness"

  /// A literal number.
  static ValueSpec Number(double value) { return ValueSpec{value, "", {}, {}, ""}; }
  /// The value of the parameter `name`.
  static ValueSpec Parameter(std::string name) {
    return ValueSpec{0.0, std::move(name), {}, {}, ""};
  }
};

/// A named fixed value (scenario quantities such as T_m, a_e).
struct ParameterSpec {
  std::string name;    ///< its name in the model file
  double value = 0.0;  ///< its value
  SourceMark mark;     ///< where it stands in the model file (for messages)
};

/// A parameter that optimizers and sensitivity methods may vary.
struct DesignParameterSpec {
  std::string name;      ///< its name in the model file
  double nominal = 0.0;  ///< its value where a study starts and a single evaluation is made
  double lower = 0.0;    ///< the lower bound of the search
  double upper = 0.0;    ///< the upper bound of the search
  SourceMark mark;       ///< where it stands in the model file (for messages)
};

/// An inertia (free degree of freedom) or a shaft (prescribed motion at the engine's mean
/// speed: ground in the rotating frame).
struct NodeSpec {
  std::string name;       ///< its name in the model file
  bool is_shaft = false;  ///< `shaft: engine`: prescribed motion, not an inertia
  ValueSpec inertia;      ///< kg·m², inertia nodes only; a literal 0: massless (condensed out)
  SourceMark mark;        ///< where it stands in the model file (for messages)
};

/// A spring characteristic with stages (`spring:` of a coupling, or its `coast:` side).
struct StagesSpec {
  std::vector<ValueSpec> breaks;     ///< x_1 < x_2 < … [rad], positive
  std::vector<ValueSpec> stiffness;  ///< one more than breaks [N·m/rad]
  SourceMark mark;                   ///< where it stands in the model file (for messages)
};

/// `friction:` of a coupling: its law (friction_law.hpp) and the law's values, in its order.
struct FrictionSpec {
  const FrictionLaw* law = nullptr;  ///< nullptr: no friction
  std::vector<ValueSpec> values;     ///< the law's values, in the law's order
  std::vector<bool> given;           ///< per value: in the block (an optional one may be left out)
  SourceMark mark;                   ///< where it stands in the model file (for messages)
};

/// A coupling given by its geometry: a uniform (hollow) circular shaft, stiffness G·J_p/L and its
/// own inertia ρ·J_p·L (J_p = π(D⁴ − d⁴)/32), split into `elements` finite elements with internal
/// nodes "<coupling>.1" … and per element the consistent inertia ρJ_pL_e/6·[[2, 1], [1, 2]]
/// (openTorsion's) or half to each end (`mass: lumped`).
struct ShaftSpec {
  ValueSpec length;                                   ///< L [m]
  ValueSpec outer_diameter;                           ///< D [m]
  ValueSpec inner_diameter = ValueSpec::Number(0.0);  ///< d [m], 0 for a solid shaft
  ValueSpec shear_modulus;                            ///< G [Pa]
  ValueSpec density;                                  ///< ρ [kg/m³]
  int elements = 1;                                   ///< finite elements, 1 … 200
  bool lumped = false;  ///< `mass: lumped`: half of each element's inertia at each end
  SourceMark mark;      ///< where it stands in the model file (for messages)
};

/// A coupling between two nodes: torque from `from` to `to`. Linear, T = k·x + c·ẋ with
/// x = θ_from − θ_to (paper eq. 2 and 6), unless it has stages, a backlash gap or friction
/// (coupling_law.hpp).
struct CouplingSpec {
  std::string name;           ///< its name in the model file
  std::string from;           ///< the node the torque acts from (`between[0]`)
  std::string to;             ///< the node it acts on (`between[1]`)
  SourceMark from_mark;       ///< where `between[0]` stands in the model file
  SourceMark to_mark;         ///< where `between[1]` stands in the model file
  ValueSpec stiffness;        ///< N·m/rad (when not staged)
  bool staged = false;        ///< `spring:` instead of `stiffness:`
  StagesSpec spring;          ///< drive side (x > 0), and coast side unless `coast` is given
  bool has_coast = false;     ///< `spring.coast` is given
  StagesSpec coast;           ///< the coast side's stages (x < 0), if has_coast
  ValueSpec damping;          ///< N·m·s/rad; none given: undamped (0)
  bool has_backlash = false;  ///< `backlash` is given (even 0)
  ValueSpec backlash = ValueSpec::Number(0.0);  ///< total gap [rad]
  FrictionSpec friction;                        ///< its friction law and values (law nullptr: none)
  bool has_shaft = false;                       ///< `shaft:` instead of `stiffness:` (linear)
  ShaftSpec shaft;                              ///< the geometry, if has_shaft
  SourceMark mark;  ///< where it stands in the model file (for messages)

  /// Anything beyond a linear spring–damper (even with values that make it linear).
  bool HasLaw() const { return staged || has_backlash || friction.law != nullptr; }
};

/// A rigid gear stage (as Modelica's IdealGear): θ_from = ratio·θ_to and T_to = ratio·T_from;
/// `to` turns at the mean speed of `from` divided by the ratio.
struct GearSpec {
  std::string name;       ///< its name in the model file
  std::string from;       ///< the input node, θ_from = ratio·θ_to
  std::string to;         ///< the output node
  SourceMark from_mark;   ///< where `between[0]` stands in the model file
  SourceMark to_mark;     ///< where `between[1]` stands in the model file
  ValueSpec ratio;        ///< a constant or a fixed parameter (scenarios select the gear)
  bool reverses = false;  ///< `to` turns against `from` (an idler-less external mesh)
  SourceMark mark;        ///< where it stands in the model file (for messages)
};

/// A centrifugal pendulum absorber on an inertia node (as in a DMF's secondary wheel): a mass m on
/// a pivot at radius R from the axis, swinging on a length r. Linearized about its rotating
/// equilibrium, its swing φ (relative to the radial line) adds a degree of freedom with inertia
/// m·r², coupled to the node by m·r·(R + r), and a stiffness m·R·r·Ω² at the node's mean speed Ω:
/// it is tuned to the engine order n = √(R/r) (times the node's speed factor behind gears).
/// Identical pendulums on one node act as one of their total mass.
struct PendulumSpec {
  std::string name;                            ///< its name in the model file
  std::string node;                            ///< the inertia node that carries it
  SourceMark node_mark;                        ///< where its `node` stands in the model file
  ValueSpec mass;                              ///< kg
  ValueSpec radius;                            ///< R, axis to pivot [m]
  ValueSpec length;                            ///< r, pivot to centre of mass [m]
  ValueSpec damping = ValueSpec::Number(0.0);  ///< viscous, on the swing φ [N·m·s/rad]
  SourceMark mark;                             ///< where it stands in the model file (for messages)
};

/// amplitude·sin(order·ω·t + phase), ω the engine's mean speed [rad/s] (paper eq. 5).
struct HarmonicSpec {
  double order = 0.0;   ///< q: its frequency is q times the engine speed
  ValueSpec amplitude;  ///< N·m
  ValueSpec phase;      ///< rad
  SourceMark mark;      ///< where it stands in the model file (for messages)
};

/// A torque source on a node: mean + Σ amplitude·sin(order·ω·t + phase), plus a profile in time.
struct TorqueSpec {
  std::string name;      ///< its name in the model file
  std::string node;      ///< the inertia node it acts on
  SourceMark node_mark;  ///< where its `node` stands in the model file
  ValueSpec mean;        ///< N·m
  /// `mean: balance`: the mean is what balances the free part the torque acts on (Network::
  /// BalanceMeanTorque); `mean` then only marks where it stands.
  bool balance = false;
  std::vector<HarmonicSpec> harmonics;  ///< the periodic part
  TimeProfile profile;                  ///< added in time histories and run-ups only; empty: none
  SourceMark profile_mark;              ///< where its `profile` stands in the model file
  SourceMark mark;                      ///< where it stands in the model file (for messages)
};

/// An engine's cylinders as a torque source (crank_train.hpp): each cylinder's gas torque from a
/// pressure trace over its cycle (or tabled tangential-pressure harmonics) and its oscillating
/// mass's, on its throw, shifted by its firing angle.
struct EngineSpec {
  std::string name;                     ///< its name in the model file
  std::vector<std::string> throws;      ///< nodes in cylinder order; one node: a rigid crank
  std::vector<SourceMark> throw_marks;  ///< where each throw stands in the model file
  SourceMark throws_mark;               ///< where its `throws` stands in the model file
  std::vector<int> firing_order;        ///< cylinder numbers 1 … N in firing sequence
  SourceMark firing_order_mark;         ///< where its `firing_order` stands in the model file
  std::vector<double> firing_angles;    ///< [°] per cylinder in cylinder order; empty: even firing
  SourceMark firing_angles_mark;        ///< where its `firing_angles` stands in the model file
  EngineCycle cycle = EngineCycle::kFourStroke;           ///< the cycle: 720° (4-stroke) or 360°
  ValueSpec bore;                                         ///< cylinder bore [m]
  ValueSpec stroke;                                       ///< piston stroke [m]
  ValueSpec conrod;                                       ///< connecting-rod length [m]
  ValueSpec reciprocating_mass = ValueSpec::Number(0.0);  ///< kg per cylinder
  ValueSpec load = ValueSpec::Number(1.0);                ///< scales the gas torque
  double max_order = 12.0;  ///< the highest order of a pressure trace's harmonics kept
  /// One of: a pressure trace over the crankcase [°, bar] from firing TDC over one cycle …
  std::vector<double> pressure_degrees;  ///< crank angles [°], 0 … the cycle
  std::vector<double> pressure_bar;      ///< pressures [bar] at those angles
  /// … or the tangential pressure's harmonics [bar]: p_t = Σ s·sin(qφ) + c·cos(qφ).
  std::vector<double> tangential_orders;
  std::vector<std::array<double, 2>> tangential_coefficients;  ///< [sin, cos]
  SourceMark source_mark;                                      ///< the pressure or tangential key
  SourceMark mark;  ///< where it stands in the model file (for messages)
};

/// Named overrides of fixed parameters (`--scenario`).
struct ScenarioSpec {
  std::string name;                   ///< its name in the model file
  std::vector<ParameterSpec> values;  ///< overrides of parameters
  SourceMark mark;                    ///< where it stands in the model file (for messages)
};

/// A quantity studies minimize: the std of a signal over the speeds, or a sum of parameters.
struct ObjectiveSpec {
  std::string name;                     ///< its name in the model file
  const ObjectiveKind* kind = nullptr;  ///< objective_kind.hpp: std_of, sum_of, …
  std::string signal;      ///< a kind on a signal: "<coupling>.torque", "<node>.angle|speed"
  SourceMark signal_mark;  ///< where its `signal` stands in the model file
  std::vector<std::string> parameters;           ///< a kind on parameters: their names
  std::vector<SourceMark> parameter_marks;       ///< where each parameter stands in the model file
  ValueSpec divide_by = ValueSpec::Number(1.0);  ///< its value is divided by this
  SourceMark mark;  ///< where it stands in the model file (for messages)
};

/// The analyses a model file sets up: which plugin, and its options (defaults and limits are
/// those of the options structs).
struct StudySpec {
  /// A sensitivity analysis (torsion-gsa, torsion-opt): its method plugin and options.
  struct Sensitivity {
    std::string method = "mdrm";  ///< the plugin's name
    SourceMark method_mark;       ///< checked against the program's plugins (torsion/study.hpp)
    SensitivityOptions options;   ///< the method's options
  } sensitivity;                  ///< `study.sensitivity`
  /// A Pareto search (torsion-opt): its method plugin, objectives and options.
  struct Pareto {
    std::string method = "nsga2";  ///< the plugin's name
    SourceMark method_mark;        ///< where its `method` stands in the model file
    std::vector<std::string> objectives = {"F1", "F2"};  ///< the objectives of the front, by name
    std::vector<SourceMark> objective_marks;  ///< none when the file has no study.pareto.objectives
    ParetoOptions options;  ///< options.reference empty: 1.5 × the nominal design's objectives
  } pareto;                 ///< `study.pareto`
  /// The refinement of the front: its method plugin, whether it runs, its options.
  struct Refine {
    std::string method = "slsqp";  ///< the plugin's name
    SourceMark method_mark;        ///< where its `method` stands in the model file
    bool enabled = true;           ///< whether torsion-opt refines the front
    RefineOptions options;         ///< max_iterations, anchor and gap_points from the file
  } refine;                        ///< `study.refine`
  /// A calibration (torsion-fit): what it fits, to which data; flags override each key.
  struct Fit {
    std::vector<std::string> parameters;      ///< design parameters
    std::vector<SourceMark> parameter_marks;  ///< where each parameter stands in the model file
    std::vector<std::string> data;            ///< order-data CSV files, relative to the model file
    std::vector<SourceMark> data_marks;       ///< where each data file stands in the model file
    FitOptions options;  ///< the fit's options (starts, iterations, loss, Jacobian)
  } fit;                 ///< `study.fit`
  /// How torsion-opt draws this model beside others (data of the comparison, not of the program).
  struct Report {
    std::string colour;    ///< gnuplot colour of its curves, "#rrggbb" or a name; "": the palette
    std::string baseline;  ///< model file (relative to this one) whose nominal design the sweep
                           ///< and time plots show beside the best design; "": this model's own
    SourceMark baseline_mark;  ///< where its `baseline` stands in the model file
  } report;                    ///< `study.report`
  SourceMark mark;             ///< where it stands in the model file (for messages)
};

/// Damping known only as modal ratios: C = M·Φ·diag(2ζ_k ω_k)·Φᵀ·M over the undamped,
/// mass-normalized elastic modes Φ (added to the couplings' dampers).
struct ModalDampingSpec {
  bool given = false;             ///< the file has `damping:`
  std::vector<ValueSpec> ratios;  ///< one for every elastic mode, or a list, lowest mode first
  bool per_mode = false;          ///< given as a list: exactly one ratio per elastic mode
  SourceMark mark;                ///< where it stands in the model file (for messages)
};

/// A model file as plain data: every block of docs/reference/model.md.
struct ModelSpec {
  std::string file;                         ///< where it was read from ("" if built in code)
  int format = 1;                           ///< the format's version (1)
  std::string name;                         ///< its name in the model file
  std::string description;                  ///< free text
  std::vector<ParameterSpec> parameters;    ///< fixed named values
  std::vector<NodeSpec> nodes;              ///< inertias and shafts, in file order
  std::vector<CouplingSpec> couplings;      ///< springs, dampers and their laws, in file order
  std::vector<GearSpec> gears;              ///< rigid gear stages
  std::vector<PendulumSpec> pendulums;      ///< centrifugal pendulum absorbers
  ModalDampingSpec damping;                 ///< modal damping, if given
  std::vector<TorqueSpec> torques;          ///< torque sources
  std::vector<EngineSpec> engines;          ///< engines (cylinders as torque sources)
  std::vector<DesignParameterSpec> design;  ///< design parameters, in file order
  std::vector<ScenarioSpec> scenarios;      ///< scenarios, in file order
  /// torques, speeds, protocol and objectives are needed only by the analyses that use them (a
  /// model for its modes has none); speeds and protocol have defaults, so *_given says whether
  /// the file gives them (a spec built in code has them).
  SpeedGrid speeds;
  SourceMark speeds_mark;                 ///< where its `speeds` stands in the model file
  bool speeds_given = true;               ///< the file gives `speeds`
  Protocol protocol;                      ///< how a speed's response is computed
  SourceMark protocol_mark;               ///< where its `protocol` stands in the model file
  bool protocol_given = true;             ///< the file gives `protocol`
  std::vector<ObjectiveSpec> objectives;  ///< the quantities studies minimize
  StudySpec study;                        ///< the programs' study settings
};

}  // namespace torsion
