/// @file
/// Model: a ModelSpec compiled and checked — names resolved to indices, topology verified
/// (every inertia grounded through couplings), physical constraints recorded per parameter.
/// Immutable and shared by threads; Assemble() turns a parameter vector into a Network.
#pragma once

#include <complex>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "torsion/crank_train.hpp"
#include "torsion/model_spec.hpp"
#include "torsion/network.hpp"

namespace torsion {

/// The design parameters optimizers and sensitivity methods may vary, in file order.
struct DesignSpace {
  std::vector<std::string> names;  ///< their names
  std::vector<double> lower;       ///< lower bounds
  std::vector<double> upper;       ///< upper bounds
  std::vector<double> nominal;     ///< nominal values
  /// The number of design parameters.
  int size() const { return static_cast<int>(names.size()); }
};

/// A number or a parameter index, resolved at compile time.
struct ValueRef {
  int parameter = -1;     ///< -1: constant
  double constant = 0.0;  ///< the value when `parameter` is -1
  /// The value at these parameter values.
  double Get(const double* params) const { return parameter < 0 ? constant : params[parameter]; }
};

/// A compiled model (see the file's description): what the analyses, evaluators and studies ask.
class Model {
 public:
  /// An objective, resolved: its kind, the signal or parameters it takes, its divisor.
  struct Objective {
    std::string name;                     ///< its name in the model file
    const ObjectiveKind* kind = nullptr;  ///< its kind (objective_kind.hpp)
    int signal = -1;                      ///< a kind on a signal: index into signal_names()
    std::vector<int> parameters;          ///< a kind on parameters
    ValueRef divide_by;                   ///< its value is divided by this
  };

  /// Throws ModelError naming the file, line, column and key of the first problem found.
  /// (Reading a file and compiling it: LoadModel in model_io.hpp.)
  static std::shared_ptr<const Model> Compile(ModelSpec spec);

  /// The model file's contents, as read.
  const ModelSpec& spec() const { return spec_; }
  /// The model's name.
  const std::string& name() const { return spec_.name; }
  /// The design parameters optimizers and sensitivity methods vary.
  const DesignSpace& design_space() const { return design_; }
  /// The speed grid of sweeps and objectives.
  const SpeedGrid& speeds() const { return spec_.speeds; }
  /// How a speed's response is computed.
  const Protocol& protocol() const { return spec_.protocol; }
  /// Non-fatal remarks found while compiling (a nominal outside its bounds, ...).
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Parameters: design parameters first (same order as design_space()), then fixed ones.
  int parameter_count() const { return static_cast<int>(parameter_names_.size()); }
  /// Every parameter's name, design parameters first.
  const std::vector<std::string>& parameter_names() const { return parameter_names_; }
  int FindParameter(const std::string& name) const;  ///< -1 if absent
  /// Every parameter at its nominal (or fixed) value.
  std::vector<double> NominalParameters() const;
  /// The scenarios' names, in file order.
  std::vector<std::string> ScenarioNames() const;
  /// Nominal values with the scenario's overrides; "" means none. Throws for an unknown name.
  std::vector<double> ScenarioParameters(const std::string& scenario) const;
  /// A --set NAME=VALUE; throws ModelError (unknown name, physically impossible value).
  void Override(std::vector<double>& params, const std::string& name, double value) const;
  /// Throws ModelError if some element gets an impossible value (non-positive inertia, breaks
  /// of a spring out of order, a static friction torque below the sliding one, ...).
  void CheckPhysical(const std::vector<double>& params) const;
  /// Why the design parameters' values in `params` are impossible (not finite, a negative
  /// inertia, …), as --set would say it; "" if they are not.
  std::string DesignProblem(const double* params) const;
  /// What CheckPhysical says across values (breaks in order, T_s ≥ T_c), without throwing: an
  /// optimizer's design may violate it, and is then infeasible. "" if none.
  std::string LawViolation(const double* params, const ValueSpec** where = nullptr) const;

  /// What the couplings need of a solver (the same for every design).
  NetworkPhysics physics() const { return physics_; }
  /// Centrifugal pendulums or torques tabled against the speed: the network, and so every
  /// response, depends on the engine speed (Network::AtSpeed; solvers prepare each speed on its
  /// own).
  bool speed_dependent() const {
    return !pendulums_.empty() || tabled_torques_ || oscillating_masses_;
  }
  /// Centrifugal pendulums: the modes themselves change with the speed.
  bool has_pendulums() const { return !pendulums_.empty(); }

  /// Signals: "<coupling>.torque" for every coupling, "<node>.angle|speed" for every inertia.
  const std::vector<std::string>& signal_names() const { return signal_names_; }
  int FindSignal(const std::string& name) const;  ///< -1 if absent
  /// The objectives, in file order.
  const std::vector<Objective>& objectives() const { return objectives_; }
  int FindObjective(const std::string& name) const;  ///< -1 if absent
  /// Why objective m is not affine in the design (a refinement keeps such an objective on a
  /// level a·x + b = S); "" if it is: a sum of parameters, at least one of them of the design,
  /// over a number or a fixed parameter.
  std::string WhyNotAffine(int m) const;
  /// Names of the inertia nodes (massless ones included), in the order of Network::node_map.
  const std::vector<std::string>& dof_names() const { return dof_names_; }

  /// The parts of the network with no spring path to a shaft at these values (gears count as
  /// rigid): each turns freely, a rigid-body mode at 0 Hz. Held by dampers: every such node
  /// reaches a shaft through dampers (a propeller in water).
  struct FreeParts {
    int count = 0;                   ///< how many free parts
    std::vector<std::string> nodes;  ///< their nodes
    bool held_by_dampers = false;    ///< every free node reaches a shaft through dampers
  };
  /// The free parts at these values (see FreeParts).
  FreeParts FindFreeParts(const double* params) const;
  /// Why forced responses (objectives, sweeps, time histories) cannot be computed for these
  /// values; "" if they can. Modes and Campbell diagrams need no grounding.
  std::string ForcedAnalysisProblem(const double* params) const;

  /// Per inertia node (0 for a massless one), and per coupling its stiffness (a law's first
  /// slope from rest), at these parameter values.
  std::vector<double> CouplingStiffnesses(const double* params) const;
  /// The inertia matrix over the inertia nodes (shafts' own inertia included) and, for a shape
  /// given per node, Σ k·x² over each coupling's springs (a shaft's elements summed).
  Eigen::MatrixXd NodeInertiaMatrix(const double* params) const;
  /// Per coupling, Σ k·x² of the shape's twists over its springs; a law's k is its first slope
  /// or, given `slopes` (Network::Slopes, the laws in the couplings' order), the one there.
  std::vector<double> CouplingStrain(const double* params, const Eigen::VectorXd& shape,
                                     const LawSlopes* slopes = nullptr) const;
  /// Per pendulum, m·R·r·Ω²·φ² of the shape's swing at this engine speed.
  std::vector<double> PendulumStrain(const double* params, const Eigen::VectorXd& shape,
                                     double speed_rpm) const;

  /// Each engine's excitation at these values (torsion-sim --excitation): its cylinders' throws
  /// and firing angles, one cylinder's harmonics (gas scaled by the load; the oscillating mass's
  /// per ω²) and the inertia its reciprocating mass adds to each throw (m·r²/2 per cylinder).
  struct EngineExcitation {
    std::string name;                  ///< the engine's name
    std::vector<std::string> sources;  ///< per cylinder: its throw, or cylinder<k> on a rigid crank
    std::vector<double> firing;        ///< per cylinder: its firing angle [rad of crank angle]
    CrankTrain crank;                  ///< its crank train
    EngineCycle cycle = EngineCycle::kFourStroke;  ///< its cycle
    double mass = 0.0;                             ///< reciprocating mass per cylinder [kg]
    double load = 1.0;                             ///< the factor on its pressure
    CylinderHarmonics one;                         ///< one cylinder's torque harmonics
    std::vector<double> pressure_pa;  ///< over the cycle (kCycleSamples); empty: tangential data
    double added_inertia = 0.0;       ///< per cylinder [kg·m²]
  };
  /// Every engine's excitation at these values (see EngineExcitation).
  std::vector<EngineExcitation> EngineExcitations(const double* params) const;

  /// The linear network of one parameter vector, with the given signals as outputs.
  Network Assemble(const double* params, const std::vector<int>& signals) const;
  /// M·σ in the network's coordinates: the torque per unit engine acceleration that the frames,
  /// each turning at its node's mean speed (σ × the engine's), need (run-ups). A pendulum's
  /// swing does not turn with its frame (σ = 0 there).
  Eigen::VectorXd FrameInertia(const double* params) const;

 protected:
  /// @cond INTERNAL
  // The compiled parts (not part of the API): ModelCompiler's passes write them, nothing
  // changes them after.
  /// What a parameter may be, from where it is used ("inertia of node 'p'" must be > 0).
  struct Constraint {
    bool positive = false;
    bool non_negative = false;
    std::string used_as;
  };
  struct Coupling {
    int from = -1, to = -1;  ///< dof indices; -1: ground (a shaft)
    ValueRef stiffness, damping;
    /// A coupling law (CouplingSpec::HasLaw): stages (`stiffness` is then unused), gap, friction.
    bool has_law = false;
    std::vector<ValueRef> breaks, stages, coast_breaks, coast_stages;  ///< coast empty: as drive
    ValueRef backlash;
    const FrictionLaw* friction = nullptr;  ///< none: no friction
    std::vector<ValueRef> friction_values;  ///< in the law's order
    /// A shaft from geometry (ShaftSpec): `stiffness` unused; its element chain from → to.
    bool has_shaft = false;
    ValueRef length, outer_diameter, inner_diameter, shear_modulus, density;
    bool lumped = false;
    /// The element ends, `from` first and `to` last: [from, to], with a shaft's internal nodes
    /// between them.
    std::vector<int> chain;
  };
  struct Gear {
    int from = -1, to = -1;  ///< node indices; −1: a shaft
    ValueRef ratio;
    bool reverses = false;
    /// θ_from = i·θ_to with i negative where the stage reverses the direction.
    double SignedRatio(const double* params) const {
      return reverses ? -ratio.Get(params) : ratio.Get(params);
    }
  };
  /// How the inertia nodes map to the network's degrees of freedom when there are gears or
  /// massless nodes (otherwise each node is one). Gears tie nodes into rigid clusters, one
  /// degree of freedom each (the angle of its first node, in that node's frame), none for a
  /// cluster tied to a shaft; a cluster of massless nodes only is condensed out statically.
  struct Clusters {
    std::vector<int> of_node;  ///< cluster of each node, −1: tied to a shaft
    std::vector<int> root;     ///< first node of each cluster
    std::vector<bool> massless;
    /// Gears in an order where one end's scale is known: (gear, true if `from` is that end).
    std::vector<std::pair<int, bool>> order;
  };
  struct Pendulum {
    int node = -1, dof = -1;  ///< the carrier's dof and the swing's
    ValueRef mass, radius, length, damping;
  };
  /// A torque's values; a table (non-empty) instead of the ValueRef where it follows the speed.
  struct MeanTorque {
    int dof;
    ValueRef value;
    SpeedTable table;
    bool balance = false;  ///< `mean: balance`: value and table unused
  };
  struct Harmonic {
    int dof;
    double order;
    ValueRef amplitude, phase;
    SpeedTable amplitude_table, phase_table;
  };
  struct Signal {
    enum class Kind { kCouplingTorque, kAngle, kSpeed } kind;
    int index;
  };
  /// An engine (EngineSpec): per cylinder its throw's dof and firing angle; the trace or the
  /// tangential harmonics (c − i·s [bar] per order).
  struct Engine {
    std::vector<int> dofs;
    std::vector<std::string> sources;
    std::vector<double> firing;
    ValueRef bore, stroke, conrod, mass, load;
    std::vector<double> orders;
    std::vector<double> pressure_pa;
    std::vector<std::complex<double>> tangential;
    /// With the geometry literal: one cylinder's harmonics at load 1 and unit mass.
    std::optional<CylinderHarmonics> unit;
  };

  Model() = default;  ///< made by ModelCompiler (model/model_compiler.hpp)
  void AddModalDamping(const double* params, Network& net) const;
  /// A coupling's stiffness (a shaft's G·J_p/L as a whole); its elements into a node network.
  static double ShaftStiffness(const Coupling& coupling, const double* params);
  static void StampShaft(const Coupling& coupling, const double* params, Network& net);
  /// The network over the inertia nodes, before gears and condensation.
  Network AssembleNodes(const double* params, const std::vector<int>& signals) const;
  /// m·R·r·σ² per pendulum: its stiffness per (rad/s)² of engine speed (σ: its node's factor).
  std::vector<double> PendulumStiffnessPerSpeed(const double* params) const;
  void StampPendulums(const double* params, Network& net) const;
  void StampEngines(const double* params, Network& net) const;
  /// One cylinder of engine `e` at these values (gas scaled by the load, the oscillating mass's
  /// part per ω²).
  CylinderHarmonics CylinderOf(const Engine& e, EngineCycle cycle, const double* params) const;
  static CouplingLaw MakeLaw(const Coupling& coupling, const double* params);
  /// The mean-speed factor of every node (1 at the shafts, divided by each gear ratio on the
  /// way): a coupling joining nodes of different mean speeds would wind up. "" if none does.
  /// `factors`, if given, receives the factor of every dof.
  std::string SpeedConflict(const double* params, SourceMark* mark, std::string* key_path,
                            std::vector<double>* factors = nullptr) const;
  /// Node angles = map·q; empty when every inertia node is a degree of freedom.
  Eigen::MatrixXd NodeMap(const double* params, const Eigen::MatrixXd& node_stiffness) const;

  void CheckValue(int parameter, double value, const SourceMark& mark,
                  const std::string& key_path) const;
  std::string ValueProblem(int parameter, double value) const;  ///< "" if possible

  ModelSpec spec_;
  DesignSpace design_;
  std::vector<std::string> parameter_names_;
  std::vector<SourceMark> parameter_marks_;
  std::vector<double> nominal_;
  std::vector<Constraint> constraints_;
  std::vector<std::string> dof_names_;
  std::vector<ValueRef> inertia_;
  std::vector<Coupling> couplings_;
  std::vector<Gear> gears_;
  std::vector<Pendulum> pendulums_;
  std::vector<ValueRef> modal_damping_;  ///< `damping: {modal: …}`
  std::vector<bool> massless_;           ///< per node: `inertia: 0`
  Clusters clusters_;
  bool reduced_ = false;  ///< gears or massless nodes: NodeMap() is not the identity
  NetworkPhysics physics_ = NetworkPhysics::kLinear;
  std::vector<MeanTorque> mean_torques_;
  std::vector<std::pair<int, TimeProfile>> profiles_;  ///< per torque with a profile: its dof
  std::vector<Harmonic> harmonics_;
  bool tabled_torques_ = false;  ///< a torque value given as a table against the speed
  std::vector<Engine> engines_;
  bool oscillating_masses_ = false;  ///< an engine's reciprocating mass is not a literal 0
  std::vector<std::string> signal_names_;
  std::vector<Signal> signals_;
  std::vector<Objective> objectives_;
  std::vector<std::string> warnings_;
  /// @endcond
};

}  // namespace torsion
