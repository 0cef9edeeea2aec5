// CouplingLaw: the torque of a coupling that is not k·x + c·ẋ — a staged (piecewise-linear)
// spring, a backlash gap, friction. x = θ_from − θ_to is the twist, v = ẋ its rate; the torque
// acts from `from` to `to` (it tends to reduce x), as a linear coupling's does. Over a
// network's degrees of freedom q the twist is a row, x = twist·q (e_from − e_to, with gear
// scales where nodes are tied by gears).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "torsion/enum_names.hpp"
namespace torsion {

// A spring characteristic: slope k_1 for 0 ≤ d ≤ x_1, k_2 for x_1 < d ≤ x_2, …, continuous.
struct SpringStages {
  std::vector<double> breaks;     // x_1 < x_2 < … (> 0) [rad]
  std::vector<double> stiffness;  // breaks.size() + 1 slopes [N·m/rad]
};

// The spring and the damper, with stages, a coast side of their own and a gap: piecewise affine
// in x. In region r (edges[r−1] < x ≤ edges[r]) the torque is slope[r]·x + offset[r] +
// damping[r]·v. Edges between identical regions are merged away, so a law that is linear in
// fact (equal stages, no gap) has one region and no events.
struct ElasticLaw {
  std::vector<double> edges;  // increasing; edges.size() + 1 regions
  std::vector<double> slope, offset, damping;

  // The characteristic S(d) on the drive side (x > 0), `coast` for x < 0 (odd: S(−d) = −S(d)
  // when coast equals drive), the damper c acting in contact only, and a total gap b ≥ 0:
  // zero torque for |x| ≤ b/2, S(x ∓ b/2) + c·v beyond.
  static ElasticLaw Make(const SpringStages& drive, const SpringStages& coast, double c,
                         double gap);

  int regions() const { return static_cast<int>(slope.size()); }
  int Region(double x) const;  // the region x lies in
  double Torque(int region, double x, double v) const {
    return slope[region] * x + offset[region] + damping[region] * v;
  }
  double Torque(double x, double v) const { return Torque(Region(x), x, v); }
  // Slope and damping of the first region from x = 0 towards the drive side whose slope is not
  // zero: the spring in contact, first stage.
  std::pair<double, double> FirstContact() const {
    for (int r = Region(0.0); r < regions(); ++r)
      if (slope[r] != 0.0) return {slope[r], damping[r]};
    return {0.0, 0.0};
  }
  // The energy in the spring at twist x: ∫₀ˣ (slope·u + offset) du.
  double Energy(double x) const;
};

enum class FrictionLaw { kNone, kCoulomb, kTanh, kLuGre };

// A friction torque T_f in parallel with the elastic part.
struct Friction {
  FrictionLaw law = FrictionLaw::kNone;
  double coulomb = 0.0;         // T_c: sliding torque [N·m] (coulomb, tanh, lugre)
  double static_torque = 0.0;   // T_s ≥ T_c: the most a stuck coupling holds (coulomb, lugre)
  double speed = 0.0;           // ε of tanh: T_f = T_c·tanh(v/ε) [rad/s]
  double sigma0 = 0.0;          // LuGre bristle stiffness [N·m/rad]
  double sigma1 = 0.0;          // LuGre bristle damping [N·m·s/rad]
  double sigma2 = 0.0;          // LuGre viscous friction [N·m·s/rad]
  double stribeck_speed = 0.0;  // LuGre v_s [rad/s]

  // tanh: torque and ∂T/∂v.
  double TanhTorque(double v) const { return coulomb * std::tanh(v / speed); }
  double TanhSlope(double v) const {
    const double c = std::cosh(v / speed);
    return coulomb / (speed * c * c);
  }
  // LuGre: g(v) = T_c + (T_s − T_c)·exp(−(v/v_s)²), ż = v − σ0·|v|·z/g(v),
  // T_f = σ0·z + σ1·ż + σ2·v, and the partial derivatives of ż.
  struct LuGreRates {
    double z_rate, torque;
    double dz_rate_dz, dz_rate_dv;
  };
  LuGreRates LuGre(double v, double z) const;
};

struct CouplingLaw {
  Eigen::RowVectorXd twist;  // x = twist·q
  ElasticLaw elastic;
  Friction friction;

  // Piecewise linear (stages, gap, Coulomb friction): the event-driven exact solver's domain.
  bool IsPiecewiseLinear() const {
    return friction.law == FrictionLaw::kNone || friction.law == FrictionLaw::kCoulomb;
  }
};

template <>
struct EnumNames<FrictionLaw> {
  static constexpr std::pair<FrictionLaw, const char*> kTable[] = {
      {FrictionLaw::kCoulomb, "coulomb"},
      {FrictionLaw::kTanh, "tanh"},
      {FrictionLaw::kLuGre, "lugre"}};
};

}  // namespace torsion
