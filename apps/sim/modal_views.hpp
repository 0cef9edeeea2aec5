// torsion-sim's modal views: --modes (frequencies, damping ratios, shapes) and --campbell (the
// Campbell diagram with its crossings and where each mode's energy lives).
#pragma once

#include <string>
#include <vector>

#include "app_support.hpp"

namespace torsion::app {

// The engine orders of --orders: "" (the orders of the network's torques), a list "2,4,6" or a
// range "FROM:TO:STEP". Throws ModelError naming --orders.
std::vector<double> ParseOrders(const std::string& text, const Network& net);

// `speed_rpm`: where a model with centrifugal pendulums is linearized (others ignore it); `at`:
// where a model with coupling laws is.
int Modes(const Analysis& setup, double speed_rpm, Linearization at, bool json);
// orders: "" (the model's torque orders), a list "2,4,6" or a range "FROM:TO:STEP".
int CampbellDiagram(const Analysis& setup, const std::string& orders, Linearization at, bool json,
                    const std::string& out);

}  // namespace torsion::app
