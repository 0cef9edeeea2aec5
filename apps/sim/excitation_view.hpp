// torsion-sim --excitation [--speed RPM]: each engine's excitation per order — every cylinder's
// torque on its throw and their phase-summed torque (the vector sum that makes the major orders)
// — as excitation.csv (order, source, amplitude, phase), a bar plot of the orders, and one
// cylinder's gas and oscillating-mass torque over its cycle (excitation_cycle.csv and plot).
#pragma once

#include <optional>
#include <string>

#include "app_support.hpp"

namespace torsion::app {

// `rpm`: the speed of the oscillating masses' torque (∝ ω²; default the grid's lowest). Throws
// UsageError at --excitation for a model without engines.
int ExcitationView(const Analysis& setup, std::optional<double> rpm, const std::string& dir);

}  // namespace torsion::app
