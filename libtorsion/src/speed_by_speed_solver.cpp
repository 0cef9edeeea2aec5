#include "speed_by_speed_solver.hpp"

#include <limits>

namespace torsion::internal {

bool SpeedBySpeedSolver::Prepare(const Network& net) {
  net_ = &net;
  if (!net.SpeedDependent()) return inner_->Prepare(net);
  return net.M.allFinite() && net.C.allFinite() && net.K.allFinite() &&
         (net.K_speed.size() == 0 || net.K_speed.allFinite());
}

void SpeedBySpeedSolver::Compute(double speed_rpm, SignalStats* stats) {
  if (!net_->SpeedDependent()) return inner_->Compute(speed_rpm, stats);
  at_speed_ = net_->AtSpeed(speed_rpm);
  // (A tabled mean torque can unbalance a free part at some speeds only.)
  if (at_speed_.MeanTorqueBalanced() && inner_->Prepare(at_speed_))
    return inner_->Compute(speed_rpm, stats);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t o = 0; o < net_->outputs.size(); ++o) stats[o] = {nan, nan};
}

void SpeedBySpeedSolver::ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) {
  if (!net_->SpeedDependent()) return inner_->ComputeGrid(speeds_rpm, stats);
  ComputeSpeedBySpeed(*this, static_cast<int>(net_->outputs.size()), speeds_rpm, stats);
}

}  // namespace torsion::internal
