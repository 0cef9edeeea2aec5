// torsion-sim's modal views: --modes (frequencies, damping ratios, shapes) and --campbell (the
// Campbell diagram with its crossings and where each mode's energy lives).
#pragma once

#include <string>

#include "app_support.hpp"

namespace torsion::app {

// `speed_rpm`: where a model with centrifugal pendulums is linearized (others ignore it).
int Modes(const Setup& setup, double speed_rpm, bool json);
// orders: "" (the model's torque orders), a list "2,4,6" or a range "FROM:TO:STEP".
int CampbellDiagram(const Setup& setup, const std::string& orders, bool json,
                    const std::string& out);

}  // namespace torsion::app
