// The objective kinds' units, one file each; ObjectiveKinds() lists them.
#pragma once

#include "torsion/objective_kind.hpp"

namespace torsion::internal {

const ObjectiveKind& StdOverSpeeds();    // std_over_speeds.cpp
const ObjectiveKind& SumOfParameters();  // sum_of_parameters.cpp

}  // namespace torsion::internal
