// Friction smoothed through zero slip: T_f = T_c·tanh(v/ε).
#include <cmath>

#include "laws/friction_laws.hpp"

namespace torsion::internal {
namespace {

enum { kTorque, kSpeed };

FrictionRates TanhRates(const double* values, double v, double) {
  const double c = std::cosh(v / values[kSpeed]);
  FrictionRates r;
  r.torque = values[kTorque] * std::tanh(v / values[kSpeed]);
  r.dtorque_dv = values[kTorque] / (values[kSpeed] * c * c);
  return r;
}

}  // namespace

const FrictionLaw& TanhFriction() {
  static const FrictionLaw law = {
      "tanh",
      "smooth friction: torque·tanh(v/speed)",
      {{"torque", "friction torque", "N·m", false}, {"speed", "tanh speed ε", "rad/s", true}},
      /*sliding=*/kTorque,
      /*holding=*/-1,
      /*sticks=*/false,
      TanhRates,
  };
  return law;
}

}  // namespace torsion::internal
