/// @file
/// Time stepping with an adaptive Dormand–Prince 5(4) integrator (Boost.Odeint) with error
/// control. Used for time histories and as the independent check of the exact solver on linear
/// networks (coupling laws have their own, nonlinear_integrator.hpp). The window statistics
/// are integrated as extra states (∫z, ∫z²), so the error control covers them too.
#pragma once

#include <functional>
#include <vector>

#include "torsion/solver.hpp"

namespace torsion {

/// The adaptive integrator of linear networks (Dormand–Prince): the independent check of the exact
/// solvers.
class IntegratorSolver final : public ResponseSolver {
 public:
  /// Statistics over [start_s, start_s + duration_s] from rest, at relative tolerance `tolerance`.
  IntegratorSolver(double start_s, double duration_s, double tolerance)
      : t0_(start_s), duration_(duration_s), tolerance_(tolerance) {}
  bool Prepare(const Network& net) override;
  void Compute(double speed_rpm, SignalStats* stats) override;
  void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) override {
    ComputeSpeedBySpeed(*this, static_cast<int>(net_->outputs.size()), speeds_rpm, stats);
  }
  long steps() const { return steps_; }  ///< accepted steps of the last Compute()

 private:
  double t0_, duration_, tolerance_;
  const Network* net_ = nullptr;
  Eigen::MatrixXd a_;
  Eigen::MatrixXd rows_;
  Eigen::VectorXd static_output_;
  long steps_ = 0;
};

/// Outputs sampled in time.
struct TimeHistory {
  std::vector<double> time_s;                ///< the sample times [s]
  std::vector<std::vector<double>> outputs;  ///< outputs[o][i] at time_s[i]
};

/// Outputs sampled every `step_s` over [0, end_s], from zero relative state; `progress`, if
/// given, is called at every sample with the fraction of [0, end_s] done.
TimeHistory SimulateTimeHistory(const Network& net, double speed_rpm, double end_s, double step_s,
                                double tolerance = 1e-9,
                                const std::function<void(double done)>& progress = {});

}  // namespace torsion
