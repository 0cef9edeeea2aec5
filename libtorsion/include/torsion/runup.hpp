/// @file
/// Run-ups and run-downs: the engine speed ramps linearly from one speed to another, the frame
/// each angle is measured in turns with it (its angular acceleration α acts on every inertia as
/// −M·σ·α, σ the node's mean-speed factor), the harmonic torques' phases integrate the speed
/// (order·φ_e(t), φ_e = ∫ω dt) and every speed-dependent value (pendulum stiffness, tabled
/// torques, an engine's oscillating masses) follows ω(t). Linear networks are time stepped by
/// Dormand–Prince with error control; networks with coupling laws by CVODES with event location
/// (as their time histories), from the motion settled at the start speed.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "torsion/network.hpp"

namespace torsion {

/// A linear speed ramp and how finely it is sampled.
struct RunUpSpec {
  static constexpr double kMaxSamples = 2e7;  ///< what a run-up's history keeps, per output
  double from_rpm = 600.0;                    ///< the start speed [rpm], > 0
  double to_rpm = 2000.0;    ///< the end speed [rpm], > 0, not from_rpm (below it: a run-down)
  double duration_s = 10.0;  ///< > 0
  int samples_per_revolution = 64;  ///< of the engine: orders up to half of it
  /// "" if valid, else what is wrong (a ramp of more than kMaxSamples samples included).
  std::string Problem() const;
  double Acceleration() const;                   ///< α [rad/s²]
  double SpeedAt(double time_s) const;           ///< ω(t) [rpm]
  double EngineAngleAt(double time_s) const;     ///< φ_e(t) = ∫ω dt [rad]
  double TimeAtEngineAngle(double angle) const;  ///< its inverse
};

/// A run-up's time history: time, speed and engine angle per sample, and the outputs.
struct RunUpHistory {
  /// One sample every 1/samples_per_revolution of an engine revolution.
  std::vector<double> time_s;                ///< the sample times [s]
  std::vector<double> speed_rpm;             ///< the engine speed there [rpm]
  std::vector<double> engine_angle_rad;      ///< the engine angle there [rad]
  std::vector<std::vector<double>> outputs;  ///< [output][sample]
  /// A network without a shaft: per free part, the torque [N·m per rad/s²] added to the engine's
  /// (where its harmonic torques act) that accelerates the part along the ramp.
  std::vector<double> engine_torque_per_acceleration;
  /// With coupling laws: the forcing periods marched at the start speed before the ramp, and
  /// the elastic state's relative change over the last of them (≤ 1e-8: settled; more: the
  /// motion there does not repeat — it rattles, or settles slower than 3000 periods).
  int settle_periods = 0;      ///< (coupling laws) periods marched at the start speed
  double settle_change = 0.0;  ///< (coupling laws) the change over the last of them
};

/// From the periodic steady state at from_rpm (under the ramp's constant acceleration load), so
/// what follows is the run-up itself, not a start-up. `frame_inertia` is M·σ in the network's
/// coordinates (Model::FrameInertia). A free part (no shaft: a vehicle driveline) is accelerated
/// along the ramp by its engine torque, which grows by what that takes. Throws
/// std::invalid_argument for coupling laws together with centrifugal pendulums, or free parts
/// whose mean torques do not balance or that no harmonic torque drives; std::runtime_error when
/// the integration of a network with laws fails. `progress`, if given, is called at every
/// sample with the fraction of the ramp done.
RunUpHistory SimulateRunUp(const Network& net, const Eigen::VectorXd& frame_inertia,
                           const RunUpSpec& spec, double tolerance = 1e-9,
                           const std::function<void(double done)>& progress = {});

}  // namespace torsion
