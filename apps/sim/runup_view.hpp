// torsion-sim --runup FROM:TO:SECONDS: the time history of a linear speed ramp, its order cuts
// (each engine order's amplitude against speed, beside the steady state's) and a waterfall
// (amplitude over speed and frequency) of every coupling torque; CSV and PNG.
#pragma once

#include <string>

#include "app_support.hpp"

namespace torsion::app {

// `ramp` is FROM:TO:SECONDS; `orders` as ParseOrders.
int RunUp(const Analysis& setup, const std::string& ramp, const std::string& orders,
          const std::string& out);

}  // namespace torsion::app
