/// @file
/// The Campbell diagram: natural frequencies against engine speed, the engine-order lines
/// f = order·n/60, and where they cross inside the speed range — each crossing a speed at which
/// that order drives that mode into resonance. With each mode, where its energy lives: the
/// shares of its kinetic energy per inertia node and of its strain energy per coupling, so an
/// engineer sees which part of the driveline a resonance shakes.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "torsion/model.hpp"
#include "torsion/modes.hpp"

namespace torsion {

/// The energy shares of a mode shape over the nodes and the couplings.
struct ModeEnergy {
  std::vector<double> kinetic;  ///< per inertia node (Model::dof_names), summing to 1
  /// per coupling (the model's order), then per pendulum (its centrifugal stiffness), summing
  /// to 1
  std::vector<double> strain;
  /// φᵀMφ and Σ k x² before normalizing: their ratio is the mode's ω² (Rayleigh).
  double inertia_sum = 0.0;    ///< φᵀMφ before normalizing
  double stiffness_sum = 0.0;  ///< Σ k x² before normalizing; over inertia_sum: ω² (Rayleigh)
};

/// Energy shares of an undamped mode shape given per inertia node (Mode::shape): ½φ_i(Mφ)_i and
/// ½Σk·x² over each coupling's springs in the shape (laws at `slopes`, those the modes were
/// taken with: Network::Slopes; none: at their first slopes), and over each pendulum's swing
/// with its stiffness at `speed_rpm`.
ModeEnergy ModalEnergy(const Model& model, const double* params, const Eigen::VectorXd& shape,
                       double speed_rpm = 0.0, const LawSlopes* slopes = nullptr);

/// Where an engine order's line meets a mode's frequency.
struct CampbellCrossing {
  double order;            ///< the engine order
  int mode;                ///< index into the modes (sorted by frequency at every speed)
  double speed_rpm;        ///< where they meet [rpm]
  double frequency_hz;     ///< the frequency there [Hz]
  Eigen::VectorXd shape;   ///< the mode's shape at the grid speed nearest the crossing,
  double shape_speed_rpm;  ///< that speed
};

/// A Campbell diagram: the modes over the speeds, the order lines and their crossings.
struct Campbell {
  std::vector<double> speeds_rpm;  ///< the speeds [rpm]
  std::vector<double> orders;      ///< the engine orders drawn
  bool speed_dependent = false;    ///< centrifugal pendulums: the modes change with the speed
  std::vector<Mode> modes;         ///< at the first speed (at every speed if not speed_dependent)
  std::vector<std::vector<double>> frequencies_hz;  ///< [mode][speed]
  std::vector<CampbellCrossing> crossings;          ///< by speed
};

/// The modes at every speed of the grid (once, when the network does not depend on the speed),
/// a network with laws linearized `at` each speed's operating point or first contact, and the
/// crossings of every order line with every elastic mode, located between grid speeds
/// by linear interpolation of f_mode(n) − order·n/60 (exact for constant f). With pendulums the
/// modes are sorted by frequency at each speed: where two would cross they veer apart instead.
Campbell ComputeCampbell(const Network& net, const std::vector<double>& speeds_rpm,
                         const std::vector<double>& orders,
                         Linearization at = Linearization::kOperatingPoint);

}  // namespace torsion
