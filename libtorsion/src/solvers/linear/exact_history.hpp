// The time history of a linear network in closed form, from zero relative state: every input —
// the mean torque, each harmonic, each torque profile (piecewise linear: a sum of steps and
// ramps starting at its rows) — drives each mode of the state matrix with a response that is a
// sum of exponentials, so the outputs at the sample times need no time stepping. Independent of
// the integrators, and exact to rounding.
#pragma once

#include <optional>

#include "torsion/integrator.hpp"

namespace torsion {

// Outputs every `step_s` over [0, end_s] (as SimulateTimeHistory). nullopt where modal sums
// cannot be trusted: coupling laws, free parts (the double zero of a rigid mode), or
// eigenvectors too ill-conditioned (rcond below the exact solver's limit: nearly repeated or
// defective eigenvalues).
std::optional<TimeHistory> ExactTimeHistory(const Network& net, double speed_rpm, double end_s,
                                            double step_s);

}  // namespace torsion
