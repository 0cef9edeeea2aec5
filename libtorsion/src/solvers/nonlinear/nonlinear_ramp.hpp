// A run-up of a network with coupling laws (internal): CVODES with event location on the
// HybridSystem in ramp mode (hybrid_system.hpp), from the motion settled at the start speed
// under the ramp's constant acceleration load — the laws' counterpart of the linear run-up's
// start from the periodic steady state.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "solvers/nonlinear/hybrid_system.hpp"
#include "torsion/network.hpp"

namespace torsion::internal {

struct RampMarch {
  bool ok = false;
  std::string failure;         // why not, when !ok
  int settle_periods = 0;      // forcing periods marched at the start speed before the ramp
  double settle_change = 0.0;  // the elastic state's relative change over the last of them
};

// The outputs at `times` (increasing, in [0, duration_s]) of the ramp into outputs[o][k]. `net`
// keeps its speed-dependent torques (not AtSpeed) and has no K_speed; `frame_load` is the
// frame's inertia load per unit α (with what SimulateRunUp puts on the engine for a free part).
RampMarch MarchRampWithLaws(const Network& net, const Eigen::VectorXd& frame_load,
                            const SpeedRamp& ramp, double duration_s,
                            const std::vector<double>& times, double tolerance,
                            std::vector<std::vector<double>>& outputs,
                            const std::function<void(double)>& progress);

}  // namespace torsion::internal
