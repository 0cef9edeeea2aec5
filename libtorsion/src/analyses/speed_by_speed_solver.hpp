// A solver for networks that depend on the engine speed (centrifugal pendulums, torques tabled
// against the speed):
// every speed is a network of its own (Network::AtSpeed), so the inner solver is prepared, and
// its per-design work (an eigen-decomposition, say) done, once per speed.
#pragma once

#include <memory>
#include <vector>

#include "torsion/solver.hpp"

namespace torsion::internal {

class SpeedBySpeedSolver final : public ResponseSolver {
 public:
  explicit SpeedBySpeedSolver(std::unique_ptr<ResponseSolver> inner) : inner_(std::move(inner)) {}

  bool Prepare(const Network& net) override;
  // A speed at which the inner solver cannot be prepared, or where the mean torques on a free
  // part do not balance, gives NaN statistics.
  void Compute(double speed_rpm, SignalStats* stats) override;
  void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) override;
  // The inner solver's per-speed statuses (periodic orbits), one per speed of the grid.
  const std::vector<OrbitStatus>* speed_statuses() const override;

 private:
  std::unique_ptr<ResponseSolver> inner_;
  const Network* net_ = nullptr;
  Network at_speed_;  // what inner_ was last prepared with
  std::vector<OrbitStatus> statuses_;
  bool shoots_ = false;  // the inner solver reports statuses
};

}  // namespace torsion::internal
