/// @file
/// The time history of any network, as torsion-sim --time and the Python module give it: the
/// linear integrator (integrator.hpp), or CVODES with events when the network has coupling laws
/// (nonlinear_integrator.hpp), or for linear networks the closed form (exact_history.hpp).
#pragma once

#include <functional>

#include "torsion/integrator.hpp"

namespace torsion {

/// Outputs sampled every `step_s` over [0, end_s], from zero relative state. Throws
/// std::runtime_error naming the time where an integration with coupling laws failed. `exact`:
/// the closed form instead (exact_history.hpp); std::invalid_argument where it does not apply.
/// `progress` (integrations only) as SimulateTimeHistory's.
TimeHistory SimulateAnyNetwork(const Network& net, double speed_rpm, double end_s, double step_s,
                               double tolerance, bool exact = false,
                               const std::function<void(double done)>& progress = {});

}  // namespace torsion
