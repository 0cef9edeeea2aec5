// LuGre friction (Canudas de Wit et al., 1995): bristles of deflection z,
// g(v) = T_c + (T_s − T_c)·exp(−(v/v_s)²), ż = v − σ0·|v|·z/g(v), T_f = σ0·z + σ1·ż + σ2·v.
#include <cmath>

#include "laws/friction_laws.hpp"

namespace torsion::internal {
namespace {

enum { kSigma0, kSigma1, kSigma2, kCoulomb, kStatic, kStribeckSpeed };

FrictionRates LuGreRates(const double* p, double v, double z) {
  const double vs = p[kStribeckSpeed];
  const double e = std::exp(-(v / vs) * (v / vs));
  const double g = p[kCoulomb] + (p[kStatic] - p[kCoulomb]) * e;
  const double dg_dv = (p[kStatic] - p[kCoulomb]) * e * (-2.0 * v / (vs * vs));
  const double abs_v = std::abs(v), sgn_v = v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0;
  FrictionRates r;
  r.z_rate = v - p[kSigma0] * abs_v * z / g;
  r.torque = p[kSigma0] * z + p[kSigma1] * r.z_rate + p[kSigma2] * v;
  r.dz_rate_dz = -p[kSigma0] * abs_v / g;
  r.dz_rate_dv = 1.0 - p[kSigma0] * z * (sgn_v / g - abs_v * dg_dv / (g * g));
  r.dtorque_dv = p[kSigma1] * r.dz_rate_dv + p[kSigma2];
  r.dtorque_dz = p[kSigma0] + p[kSigma1] * r.dz_rate_dz;
  return r;
}

}  // namespace

const FrictionLaw& LuGreFriction() {
  static const FrictionLaw law = {
      "lugre",
      "LuGre friction: bristles of stiffness sigma0 and damping sigma1, viscous sigma2, "
      "Stribeck curve from static to coulomb over stribeck_speed",
      {{"sigma0", "bristle stiffness sigma0", "N·m/rad", true},
       {"sigma1", "bristle damping sigma1", "N·m·s/rad", false},
       {"sigma2", "viscous friction sigma2", "N·m·s/rad", false},
       {"coulomb", "friction torque", "N·m", false},
       {"static", "static friction torque", "N·m", false},
       {"stribeck_speed", "Stribeck speed", "rad/s", true}},
      /*sliding=*/kCoulomb,
      /*holding=*/kStatic,
      /*sticks=*/false,
      LuGreRates,
      /*states=*/1,
      /*kink_at_rest=*/true,
  };
  return law;
}

}  // namespace torsion::internal
