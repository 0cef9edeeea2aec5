// The periodic steady state over a speed grid, many speeds at once: per harmonic and speed the
// complex system (K − Ω²M + iΩC) X = F, solved by Gaussian elimination with partial pivoting
// in real arithmetic, each loop running over a block of speeds (so it vectorizes; the pivot
// row is chosen per speed by selects). For networks of up to kMaxGridDofs coordinates; larger
// ones solve speed by speed.
#pragma once

#include <vector>

#include "torsion/network.hpp"

namespace torsion {

constexpr int kMaxGridDofs = 12;

// stats[s·outputs + o]: mean = static_outputs[o], std² = Σ_h |Y_oh|²/2.
void ComputeSteadyGrid(const Network& net, const Eigen::VectorXd& static_outputs,
                       const std::vector<double>& speeds_rpm, std::vector<double>& scratch,
                       SignalStats* stats);

}  // namespace torsion
