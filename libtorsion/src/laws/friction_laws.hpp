// The friction laws' units, one file each; FrictionLaws() lists them.
#pragma once

#include "torsion/friction_law.hpp"

namespace torsion::internal {

// Functions, not globals: the loader's key tables read them while statics are initialized.
const FrictionLaw& CoulombFriction();  // coulomb_friction.cpp
const FrictionLaw& TanhFriction();     // tanh_friction.cpp
const FrictionLaw& LuGreFriction();    // lugre_friction.cpp

}  // namespace torsion::internal
