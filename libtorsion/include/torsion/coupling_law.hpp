/// @file
/// CouplingLaw: the torque of a coupling that is not k·x + c·ẋ — a staged (piecewise-linear)
/// spring, a backlash gap, friction. x = θ_from − θ_to is the twist, v = ẋ its rate; the torque
/// acts from `from` to `to` (it tends to reduce x), as a linear coupling's does. Over a
/// network's degrees of freedom q the twist is a row, x = twist·q (e_from − e_to, with gear
/// scales where nodes are tied by gears).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

#include "torsion/friction_law.hpp"

namespace torsion {

/// A spring characteristic: slope k_1 for 0 ≤ d ≤ x_1, k_2 for x_1 < d ≤ x_2, …, continuous.
struct SpringStages {
  std::vector<double> breaks;     ///< x_1 < x_2 < … (> 0) [rad]
  std::vector<double> stiffness;  ///< breaks.size() + 1 slopes [N·m/rad]
};

/// The spring and the damper, with stages, a coast side of their own and a gap: piecewise affine
/// in x. In region r (edges[r−1] < x ≤ edges[r]) the torque is slope[r]·x + offset[r] +
/// damping[r]·v. Edges between identical regions are merged away, so a law that is linear in
/// fact (equal stages, no gap) has one region and no events.
struct ElasticLaw {
  std::vector<double> edges;    ///< increasing; edges.size() + 1 regions
  std::vector<double> slope;    ///< per region [N·m/rad]
  std::vector<double> offset;   ///< per region [N·m]
  std::vector<double> damping;  ///< per region [N·m·s/rad]

  /// The characteristic S(d) on the drive side (x > 0), `coast` for x < 0 (odd: S(−d) = −S(d)
  /// when coast equals drive), the damper c acting in contact only, and a total gap b ≥ 0:
  /// zero torque for |x| ≤ b/2, S(x ∓ b/2) + c·v beyond.
  static ElasticLaw Make(const SpringStages& drive, const SpringStages& coast, double c,
                         double gap);

  /// The number of regions.
  int regions() const { return static_cast<int>(slope.size()); }
  int Region(double x) const;  ///< the region x lies in
  /// The torque in `region` at twist x and twist rate v.
  double Torque(int region, double x, double v) const {
    return slope[region] * x + offset[region] + damping[region] * v;
  }
  /// The torque at twist x and twist rate v.
  double Torque(double x, double v) const { return Torque(Region(x), x, v); }
  /// Slope and damping of the first region from x = 0 towards the drive side whose slope is not
  /// zero: the spring in contact, first stage.
  std::pair<double, double> FirstContact() const {
    for (int r = Region(0.0); r < regions(); ++r)
      if (slope[r] != 0.0) return {slope[r], damping[r]};
    return {0.0, 0.0};
  }
  /// The energy in the spring at twist x: ∫₀ˣ (slope·u + offset) du.
  double Energy(double x) const;
};

/// A coupling's law over the network's coordinates: its twist, spring and damper, friction.
struct CouplingLaw {
  Eigen::RowVectorXd twist;  ///< x = twist·q
  ElasticLaw elastic;        ///< the spring and damper, with stages and gap
  Friction friction;         ///< the friction (none: law nullptr)

  /// Piecewise linear (stages, gap, Coulomb friction): the event-driven exact solver's domain.
  bool IsPiecewiseLinear() const { return !friction.smooth(); }
};

}  // namespace torsion
