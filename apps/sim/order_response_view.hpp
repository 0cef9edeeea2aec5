// torsion-sim --sweep --orders LIST: per speed, signal and order, the steady-state amplitude and
// phase of that engine order (orders.csv: speed_rpm, signal, order, amplitude, phase and, with
// coupling laws, each speed's orbit — what order tracking on a test bench measures), and a plot
// of the coupling torques' orders against speed.
#pragma once

#include <string>

#include "app_support.hpp"

namespace torsion::app {

// Refuses (UsageError at --orders) an order no torque excites,
// before any work; then writes DIR/orders.csv and orders.png.
void WriteOrderResponse(const Analysis& setup, const std::string& orders, const std::string& dir);

}  // namespace torsion::app
