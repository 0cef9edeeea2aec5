/// @file
/// Natural modes of a linear network: undamped frequencies and shapes from the generalized
/// eigenproblem K φ = ω² M φ, and for each the damped frequency and damping ratio of the
/// state-space eigenvalue pair λ = −ζω_n ± iω_n√(1−ζ²) that belongs to it: all pairs are
/// assigned at once, by shape (MAC) and by |λ| ≈ ω_n together.
#pragma once

#include <vector>

#include "torsion/network.hpp"

namespace torsion {

/// A natural mode: frequencies, damping ratio, shape.
struct Mode {
  double frequency_hz = 0.0;         ///< undamped natural frequency
  double damped_frequency_hz = 0.0;  ///< Im λ / 2π; 0 if the mode is overdamped
  double damping_ratio = 0.0;  ///< −Re λ/|λ|; overdamped: the modal estimate φᵀCφ/(2ω_n)
  bool overdamped = false;     ///< no oscillating eigenvalue pair belongs to it
  bool rigid_body = false;     ///< a free part turning as one: frequency exactly 0
  Eigen::VectorXd shape;       ///< undamped shape per inertia node (Network::node_map), largest +1
};

/// Modes sorted by undamped frequency; the lowest `rigid_modes` are the rigid-body modes of the
/// network's free parts (Model::FindFreeParts), reported at exactly 0 Hz. A network whose
/// stiffness depends on the speed (centrifugal pendulums) has modes at one speed only: pass
/// net.AtSpeed(rpm) (std::invalid_argument otherwise).
std::vector<Mode> ComputeModes(const Network& net, int rigid_modes = 0);

}  // namespace torsion
