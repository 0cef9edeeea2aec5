/// @file
/// Periodic steady state: one complex solve (K − Ω²M + iΩC) X = F per harmonic and speed;
/// std² = Σ_h |Y_h|²/2, mean = static output. Excludes the start-up transient, so it gives
/// about 0.58× the paper's published values (docs/guide/protocols.md).
#pragma once

#include "torsion/solver.hpp"

namespace torsion {

/// The periodic steady state of a linear network: each harmonic's response in closed form (see the
/// file's description).
class SteadyStateSolver final : public ResponseSolver {
 public:
  bool Prepare(const Network& net) override;
  void Compute(double speed_rpm, SignalStats* stats) override;
  /// Up to 12 coordinates: many speeds at once (steady_grid.hpp); else speed by speed.
  void ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) override;
  /// Complex amplitude of output `o` at harmonic `h`, valid after Compute().
  std::complex<double> amplitude(int o, int h) const { return amplitudes_(o, h); }

 private:
  const Network* net_ = nullptr;
  Eigen::VectorXd static_outputs_;
  Eigen::MatrixXcd amplitudes_;
  std::vector<double> scratch_;
};

}  // namespace torsion
