#include "torsion/time_history.hpp"

#include <stdexcept>
#include <utility>

#include "solvers/linear/exact_history.hpp"
#include "solvers/nonlinear/nonlinear_integrator.hpp"
#include "torsion/error.hpp"

namespace torsion {

TimeHistory SimulateAnyNetwork(const Network& net, double speed_rpm, double end_s, double step_s,
                               double tolerance, bool exact,
                               const std::function<void(double)>& progress) {
  if (exact) {
    if (auto history = ExactTimeHistory(net, speed_rpm, end_s, step_s)) return *std::move(history);
    throw std::invalid_argument(
        "no closed-form time history for this network (coupling laws, a free part, or "
        "ill-conditioned eigenvectors): integrate it (--solver integrator)");
  }
  if (net.IsLinear())
    return SimulateTimeHistory(net, speed_rpm, end_s, step_s, tolerance, progress);
  NonlinearHistory nonlinear =
      SimulateNonlinear(net, speed_rpm, end_s, step_s, tolerance, progress);
  if (!nonlinear.ok)
    throw std::runtime_error(
        "the integration failed at t = " +
        ShortestText(nonlinear.time_s.empty() ? 0.0 : nonlinear.time_s.back()) +
        " s (step size collapse or more than 2e6 events)");
  return TimeHistory{std::move(nonlinear.time_s), std::move(nonlinear.outputs)};
}

}  // namespace torsion
