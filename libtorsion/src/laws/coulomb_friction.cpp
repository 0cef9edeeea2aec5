// Coulomb friction with stiction: ±T_c while sliding; stuck, a constraint holds the twist rate
// at zero with a torque of up to ±T_s (T_s ≥ T_c, `static`, T_c unless given).
#include "laws/friction_laws.hpp"

namespace torsion::internal {

const FrictionLaw& CoulombFriction() {
  static const FrictionLaw law = {
      "coulomb",
      "Coulomb friction: ±torque while sliding, up to ±static while stuck",
      {{"torque", "friction torque", "N·m", false},
       {"static", "static friction torque", "N·m", false, 0}},
      /*sliding=*/0,
      /*holding=*/1,
      /*sticks=*/true,
  };
  return law;
}

}  // namespace torsion::internal
