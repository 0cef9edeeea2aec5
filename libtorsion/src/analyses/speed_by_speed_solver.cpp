#include "analyses/speed_by_speed_solver.hpp"

#include <cmath>
#include <limits>

#include "torsion/periodic_orbit.hpp"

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
  const int outputs = static_cast<int>(net_->outputs.size());
  statuses_.clear();
  shoots_ = false;
  for (std::size_t i = 0; i < speeds_rpm.size(); ++i) {
    Compute(speeds_rpm[i], stats + i * outputs);
    const std::vector<OrbitStatus>* inner = inner_->speed_statuses();
    shoots_ = shoots_ || inner;
    // (A speed the inner solver could not take: NaN statistics, and no orbit.)
    const bool solved = std::isfinite(stats[i * outputs].std);
    statuses_.push_back(inner && solved && inner->size() == 1
                            ? inner->front()
                            : OrbitStatus{OrbitStatus::Kind::kAperiodic, 0, std::nan(""), 0});
  }
}

const std::vector<OrbitStatus>* SpeedBySpeedSolver::speed_statuses() const {
  if (!net_ || !net_->SpeedDependent()) return inner_->speed_statuses();
  return shoots_ ? &statuses_ : nullptr;
}

}  // namespace torsion::internal
