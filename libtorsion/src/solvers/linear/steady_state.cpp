#include "torsion/steady_state.hpp"

#include <cmath>

#include "solvers/linear/steady_grid.hpp"

namespace torsion {

bool SteadyStateSolver::Prepare(const Network& net) {
  net_ = &net;
  static_outputs_ = net.StaticOutputs();
  if (!static_outputs_.allFinite()) return false;
  amplitudes_.resize(net.outputs.size(), net.harmonics.size());
  return true;
}

void SteadyStateSolver::Compute(double speed_rpm, SignalStats* stats) {
  const Network& net = *net_;
  const double omega = AngularSpeed(speed_rpm);
  for (std::size_t h = 0; h < net.harmonics.size(); ++h) {
    const double big_omega = net.harmonics[h].order * omega;
    const Eigen::MatrixXcd z =
        net.K.cast<std::complex<double>>() -
        big_omega * big_omega * net.M.cast<std::complex<double>>() +
        std::complex<double>(0, big_omega) * net.C.cast<std::complex<double>>();
    const Eigen::VectorXcd x = z.partialPivLu().solve(net.harmonics[h].torque);
    for (std::size_t o = 0; o < net.outputs.size(); ++o)
      amplitudes_(o, h) = net.outputs[o].angle.cast<std::complex<double>>().dot(x) +
                          std::complex<double>(0, big_omega) *
                              net.outputs[o].speed.cast<std::complex<double>>().dot(x);
  }
  for (std::size_t o = 0; o < net.outputs.size(); ++o) {
    stats[o].mean = static_outputs_(o);
    // (No harmonic, as under a mean torque alone: no row to take — Eigen's empty block is UB.)
    stats[o].std = net.harmonics.empty() ? 0.0 : std::sqrt(0.5 * amplitudes_.row(o).squaredNorm());
  }
}

void SteadyStateSolver::ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) {
  if (net_->dofs() <= kMaxGridDofs)
    return ComputeSteadyGrid(*net_, static_outputs_, speeds_rpm, scratch_, stats);
  ComputeSpeedBySpeed(*this, static_cast<int>(net_->outputs.size()), speeds_rpm, stats);
}

}  // namespace torsion
