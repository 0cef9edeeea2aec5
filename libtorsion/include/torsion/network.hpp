/// @file
/// Network: one design of a model, assembled. Coordinates q are the angles of the inertia nodes,
/// each relative to a frame turning at its node's mean speed (shaft nodes are ground there;
/// nodes tied by rigid gears share one coordinate, massless nodes are condensed out):
///   M θ̈ + C θ̇ + K θ + Σ_l g_l T_l = f_mean + Σ_h Re(f_h · e^{i·order_h·ω·t})   (paper eq. 1–6),
/// K and C from the linear couplings, T_l the torque of each coupling law (stages, backlash,
/// friction), g_l = e_from − e_to. Solvers of linear networks take only networks without laws.
/// Centrifugal pendulums make K depend on the engine speed ω: K(ω) = K + ω²·K_speed, and torques
/// given as tables against the speed make f_mean and f_h depend on it. Such a network is solved
/// at one speed at a time (AtSpeed).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "torsion/coupling_law.hpp"
#include "torsion/signal_stats.hpp"
#include "torsion/speed_table.hpp"
#include "torsion/time_profile.hpp"

namespace torsion {

/// Adds a coupling's stiffness or damping `value` between dofs a and b (−1: ground) to m.
inline void StampCoupling(Eigen::MatrixXd& m, int a, int b, double value) {
  if (a >= 0) m(a, a) += value;
  if (b >= 0) m(b, b) += value;
  if (a >= 0 && b >= 0) m(a, b) -= value, m(b, a) -= value;
}

/// Adds value·gᵀg to m: the stiffness or damping `value` on the twist x = g·q.
inline void StampTwist(Eigen::MatrixXd& m, const Eigen::RowVectorXd& g, double value) {
  m.noalias() += value * g.transpose() * g;
}

/// What the couplings of a network need of a solver.
enum class NetworkPhysics {
  kLinear,           ///< no coupling law: the exact, Van Loan and steady-state solvers
  kPiecewiseLinear,  ///< stages, backlash, Coulomb friction: linear between events
  kSmooth,           ///< tanh or LuGre friction: only an integrator
};

/// Where a network with laws is linearized for its modes: at the operating point (the static
/// state under the mean torque, each law on the slope it sits on there) or with every law at
/// its first contact slope (the soft first stage of a DMF, gaps closed).
enum class Linearization { kOperatingPoint, kFirstStage };

/// Per law: the spring's slope and the damper it is linearized with, its twist there, and
/// whether that twist lies in a gap (no mean torque through the coupling: its first contact
/// slope is taken instead of none).
struct LawSlopes {
  std::vector<double> stiffness;  ///< per law, the slope its spring is linearized with [N·m/rad]
  std::vector<double> damping;    ///< per law, its damper there [N·m·s/rad]
  std::vector<double> twist;      ///< per law, its twist there [rad] (the operating point only)
  std::vector<bool> in_gap;       ///< per law, whether that twist lies in its gap
};

/// One design of a model, assembled (see the file's description).
struct Network {
  /// A harmonic torque of one engine order.
  struct Harmonic {
    double order = 0.0;       ///< multiple of the engine's mean speed
    Eigen::VectorXcd torque;  ///< complex amplitude per inertia node [N·m]
    /// Per (rad/s)² of engine speed [N·m·s²], added by AtSpeed: the oscillating masses of an
    /// engine's cylinders. Empty if none.
    Eigen::VectorXcd torque_speed;
  };
  /// An output signal y = angle·θ + speed·θ̇ (a coupling torque, an angle, a speed), plus the
  /// torque of law `law` when it is one (angle and speed are then zero).
  struct Output {
    std::string name;          ///< the signal's name ("ps.torque")
    Eigen::RowVectorXd angle;  ///< its row over θ
    Eigen::RowVectorXd speed;  ///< its row over θ̇
    int law = -1;              ///< the law whose torque it adds; −1: none
  };

  /// A torque that follows the engine speed (`{table: …}` in a model), added by AtSpeed.
  struct SpeedTorque {
    int harmonic = -1;          ///< index into `harmonics`; −1: a mean torque
    Eigen::VectorXd direction;  ///< per coordinate: its node (ChangeCoordinates maps it)
    SpeedTable amplitude;       ///< against the speed [N·m]; one row: a constant
    SpeedTable phase;           ///< against the speed [rad]
  };

  /// A torque against time (`profile:` of a torque). Time histories and run-ups add it; the
  /// protocols' statistics (steady state, transient window) leave it out.
  struct TimeTorque {
    Eigen::VectorXd direction;  ///< per coordinate, as SpeedTorque
    TimeProfile profile;        ///< the torque against time
  };

  Eigen::MatrixXd M;  ///< n×n inertia [kg·m²]
  Eigen::MatrixXd C;  ///< n×n damping [N·m·s/rad]
  Eigen::MatrixXd K;  ///< n×n stiffness [N·m/rad]
  /// n×n stiffness per (rad/s)² of engine speed [N·m·s²/rad]: centrifugal pendulums; empty if none.
  Eigen::MatrixXd K_speed;
  Eigen::VectorXd mean_torque;             ///< n [N·m]
  std::vector<Harmonic> harmonics;         ///< the harmonic torques
  std::vector<SpeedTorque> speed_torques;  ///< the torques tabled against the speed
  std::vector<TimeTorque> time_torques;    ///< the torques against time
  std::vector<Output> outputs;             ///< the output signals
  std::vector<CouplingLaw> laws;           ///< the coupling laws (stages, backlash, friction)
  /// The torques whose mean balances the free parts (`mean: balance`): each one's direction
  /// over the degrees of freedom, and the mean it was given [N·m] (BalanceMeanTorque).
  std::vector<Eigen::VectorXd> balance_directions;
  std::vector<double> balanced_means;  ///< per balancing torque, its mean [N·m]
  /// Angles of the inertia nodes = node_map·q, when gears tie nodes together or massless nodes
  /// are condensed out; empty when the degrees of freedom are the nodes themselves.
  Eigen::MatrixXd node_map;
  /// Rigid-body modes: the parts of the network with no spring path to a shaft (free, or held
  /// only by dampers), each a null direction of K.
  int rigid_modes = 0;

  /// No coupling laws: the linear solvers' domain.
  bool IsLinear() const { return laws.empty(); }
  /// Does K or a torque depend on the engine speed (pendulums, tables)?
  bool SpeedDependent() const {
    return K_speed.size() > 0 || !speed_torques.empty() ||
           std::any_of(harmonics.begin(), harmonics.end(),
                       [](const Harmonic& h) { return h.torque_speed.size() > 0; });
  }
  /// The network at one engine speed: K(ω) folded into K and the tabled torques into the
  /// torques, no K_speed or speed_torques left.
  Network AtSpeed(double speed_rpm) const;
  /// What the laws need of a solver.
  NetworkPhysics Physics() const;
  /// The harmonics' base order as a fraction {g, q}: g/q is the largest order of which every
  /// harmonic's is a whole multiple, for the smallest denominator q ≤ 120 (half orders: q = 2).
  /// {0, 1} with no harmonics, or none such.
  std::pair<long, long> BaseOrder() const;

  /// Gives the balancing torques the means that make Φᵀ f_mean = 0 along every rigid mode Φ (in
  /// the least-squares sense when they cannot: MeanTorqueBalanced then says so). Model::
  /// Assemble and AtSpeed (after adding tabled means) call it.
  void BalanceMeanTorque();
  /// The number of degrees of freedom n.
  int dofs() const { return static_cast<int>(M.rows()); }
  /// From the current coordinates to q with θ = map·q (gears, static condensation): matrices
  /// mapᵀ·X·map, torques mapᵀ·f, output and twist rows ·map; node_map becomes map.
  void ChangeCoordinates(const Eigen::MatrixXd& map);
  /// The number of states, 2n.
  int states() const { return 2 * dofs(); }

  /// First-order form ẋ = A x + B u with x = [θ; θ̇].
  Eigen::MatrixXd StateMatrix() const;
  /// B·torque = [0; M⁻¹ torque].
  Eigen::VectorXcd StateInput(const Eigen::VectorXcd& torque) const;
  /// Output row over x = [θ; θ̇].
  Eigen::RowVectorXd OutputRow(int output) const;
  /// Static response to the mean torque: θ_s = K⁻¹ f_mean; with rigid modes, the solution
  /// M-orthogonal to them (StaticSolve).
  Eigen::VectorXd StaticAngles() const;
  /// The rigid-body modes as M-orthonormal columns (n × rigid_modes), and how much of the mean
  /// torque drives each (Φᵀ f_mean: zero when the mean torques on every free part balance).
  Eigen::MatrixXd RigidModes() const;
  /// Φᵀ f_mean per rigid-body mode.
  Eigen::VectorXd RigidMeanTorque() const;
  /// Do the mean torques balance on every free part (to 1e-9 of the torques' own size)? A part
  /// whose do not would accelerate away from the frame turning at the engine's mean speed.
  bool MeanTorqueBalanced() const;
  /// K with every law's spring at its first non-zero slope on the drive side from x = 0: the
  /// stiffness near the static state, for the grounding check and the reference point of the
  /// statistics of nonlinear networks.
  Eigen::MatrixXd ReferenceStiffness() const;
  /// The static state of the network with its laws under the mean torque: K θ + Σ twistᵀ·S(x)
  /// = f_mean (friction carrying none of it), M-orthogonal to the rigid modes of a free
  /// network. Call it on a network at one speed (no K_speed).
  Eigen::VectorXd OperatingAngles() const;
  /// The slope and damping each law is linearized with, at the operating point or at first
  /// contact.
  LawSlopes Slopes(Linearization at) const;
  /// The linear network with each law's spring and damper at `slopes`, friction left out (as if
  /// sliding, or as if absent). What modes of a network with laws mean: the small vibrations
  /// about a state. A network with no laws is returned as it is.
  Network Linearized(const LawSlopes& slopes) const;
  /// The linear network with the slopes `at` gives (Slopes, then Linearized).
  Network Linearized(Linearization at) const { return Linearized(Slopes(at)); }
  /// Every output row over x (outputs × states), and every output at the static response.
  Eigen::MatrixXd OutputRows() const;
  /// Every output at the static response.
  Eigen::VectorXd StaticOutputs() const;
};

/// K θ = f for a stiffness with `rigid` null directions (rigid-body modes): with rigid = 0 by
/// LDLᵀ, else from the generalized eigenvectors of (K, M) without the rigid ones — the solution
/// M-orthogonal to the rigid modes (f's share along them is dropped: check it balances first).
Eigen::VectorXd StaticSolve(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m,
                            const Eigen::VectorXd& f, int rigid);

/// The stats of y = y_static + z from the window means of z and z² (what the transient solvers
/// integrate: z has no large static offset, so the variance keeps its digits). Rounding can
/// make the variance slightly negative: it is clipped at 0.
inline SignalStats StatsFromMoments(double static_value, double mean, double mean_square) {
  return {static_value + mean, std::sqrt(std::max(mean_square - mean * mean, 0.0))};
}

/// ω [rad/s] of an engine speed n [rpm].
inline double AngularSpeed(double speed_rpm) {
  return speed_rpm * (2.0 * 3.14159265358979323846 / 60.0);
}

}  // namespace torsion
