// HybridSystem (internal): a network with coupling laws as a switched smooth system. In a
// regime — every law's elastic region and every Coulomb coupling's slip state fixed — the
// motion obeys a smooth ODE ẏ = f(t, y), y = [θ; θ̇; z] (z: the friction laws' states, LuGre's
// bristles), with its Jacobian; root functions mark where the regime ends, and Switch() moves to
// the next one. Stuck Coulomb couplings are constraints (twist rate zero): the accelerations are a
// = M⁻¹(f − Gᵀλ) with the friction torques λ solved so that G·a = 0.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <optional>
#include <vector>

#include "torsion/network.hpp"

namespace torsion::internal {

// A linear speed ramp as the solvers see it (a run-up's): ω(t) = ω₀ + α·t, φ(t) = ∫ω dt.
struct SpeedRamp {
  double omega0 = 0.0;  // [rad/s]
  double alpha = 0.0;   // [rad/s²]
  double Omega(double t) const { return omega0 + alpha * t; }
  double Angle(double t) const { return omega0 * t + 0.5 * alpha * t * t; }
  double Rpm(double t) const { return Omega(t) * 60.0 / (2.0 * 3.14159265358979323846); }
};

class HybridSystem {
 public:
  static constexpr int kRootsPerLaw = 4;

  explicit HybridSystem(const Network& net);

  int dofs() const { return n_; }
  int size() const { return 2 * n_ + state_count_; }
  int roots() const { return kRootsPerLaw * static_cast<int>(net_.laws.size()); }
  int outputs() const { return static_cast<int>(net_.outputs.size()); }
  // The largest step that cannot hide two crossings of a switching surface: an eighth of the
  // shortest forcing period and of the shortest free period at the stiffest stages.
  double MaxStep(double speed_rpm) const;

  void SetSpeed(double speed_rpm);
  // A run-up instead of one speed: the harmonics turn with the ramp's engine angle, the torques
  // per ω² and the tabled ones follow its speed, and the frame's acceleration loads the nodes
  // (−α·frame_load). The network keeps its speed-dependent torques (not AtSpeed); no K_speed.
  void SetRamp(const SpeedRamp& ramp, const Eigen::VectorXd& frame_load);
  // Time histories: the network's time torques (profiles) act too; the protocols leave them out.
  void UseProfiles() { profiles_ = true; }
  // The regime of the state y at time t (the start): regions from the twists (on an edge, the
  // side the twist accelerates to), every Coulomb coupling at zero twist rate stuck that can
  // hold, the others sliding the way they move.
  void StartRegime(double t, double* y);
  // The stuck couplings' projection of the node speeds (identity when none is stuck): what
  // StartRegime() and a stick event do to θ̇.
  const Eigen::MatrixXd& VelocityProjection() const { return Maps().velocity_projection; }

  void Rhs(double t, const double* y, double* dy) const;
  void Jacobian(double t, const double* y, Eigen::Ref<Eigen::MatrixXd> jac) const;
  void Roots(double t, const double* y, double* g) const;
  // Moves to the regime after the events flagged in `found` (a root function's index, as
  // CVODES reports them). May project y's velocities onto a new stick constraint.
  void Switch(double t, double* y, const int* found);
  // The direction in which each root function counts in the current regime (−1 falling, +1
  // rising, 0 both): a slip rate that leaves zero the way it slides, or a crossing back that
  // rounding makes at the start of a regime, is not an event.
  void RootDirections(int* direction) const;

  void Outputs(double t, const double* y, double* out) const;

  // The current regime of a network with piecewise-linear laws only (stages, gaps, Coulomb)
  // as one autonomous linear system: ζ̇ = a·ζ with ζ = [θ; θ̇; 1; cos Ω_h t; sin Ω_h t; …],
  // root functions roots·ζ (those of Roots()) and outputs − reference = outputs·ζ.
  // constraints·y is constant in the regime: the twist and the twist rate (zero) of every
  // stuck coupling, as rows over y = [θ; θ̇].
  struct AffineRegime {
    Eigen::MatrixXd a, roots, outputs, constraints;
  };
  AffineRegime Affine() const;
  int augmented_size() const { return 2 * n_ + 1 + 2 * static_cast<int>(net_.harmonics.size()); }
  // Identifies the regime: every law's region and slip state.
  std::vector<int> RegimeKey() const;
  // d/dt of the engine's work on the relative motion, and of the work dampers and friction
  // absorb (including what LuGre bristles store); friction's share alone.
  void PowerRates(double t, const double* y, double* input, double* absorbed,
                  double* friction) const;
  // Kinetic energy plus the energy in the springs.
  double StoredEnergy(const double* y) const;
  // Outputs at the reference state (static under the mean torque, with every law's spring at
  // its first slope): subtracted before squaring, so variances keep their digits.
  const Eigen::VectorXd& reference() const { return reference_; }
  // That reference state as [θ; θ̇] (θ̇ = 0).
  const Eigen::VectorXd& reference_state() const { return reference_state_; }

 private:
  // Everything a state gives in the current regime.
  struct Forces {
    Eigen::VectorXd f;       // all torques on the nodes except stuck couplings' friction
    Eigen::VectorXd lambda;  // friction torques of the stuck couplings
    Eigen::VectorXd acc;     // θ̈
  };
  double Twist(int law, const double* theta) const;
  void AddTorque(int law, double torque, Eigen::VectorXd& f) const;
  double ElasticTorque(int law, const double* y) const;
  double SlidingFriction(int law, const double* y) const;  // 0 when stuck or frictionless
  void ComputeForces(double t, const double* y, Forces& forces) const;
  // The mean, harmonic and (with UseProfiles) profile torques at time t.
  Eigen::VectorXd ExternalTorque(double t) const;
  void SetStuck(const std::vector<int>& stuck);
  void ResolveStuck(double t, double* y, std::vector<int> candidates,
                    const std::vector<int>& released);
  void ProjectVelocities(double* y) const;

  const Network& net_;
  int n_;
  Eigen::MatrixXd m_inv_;
  std::vector<int> state_of_;  // law → index of its friction state z in y, −1 if none
  int state_count_ = 0;
  std::vector<double> big_omega_;
  std::optional<SpeedRamp> ramp_;
  Eigen::VectorXd frame_load_;
  bool profiles_ = false;
  Eigen::VectorXd reference_, reference_state_;
  // The regime.
  std::vector<int> region_;
  std::vector<int> slip_;  // Coulomb: +1/−1 sliding, 0 stuck
  std::vector<int> stuck_;
  // What G θ̈ = 0 for the stuck couplings' twists G gives, per stuck set met (SetStuck).
  struct StuckMaps {
    Eigen::MatrixXd acc;     // θ̈ = acc·f
    Eigen::MatrixXd lambda;  // λ = lambda·f, the stuck couplings' holding torques
    Eigen::MatrixXd velocity_projection;
  };
  std::vector<StuckMaps> stuck_maps_;
  std::map<std::vector<int>, int> stuck_index_;
  int maps_ = -1;
  const StuckMaps& Maps() const { return stuck_maps_[maps_]; }
  mutable Forces scratch_;
};

}  // namespace torsion::internal
