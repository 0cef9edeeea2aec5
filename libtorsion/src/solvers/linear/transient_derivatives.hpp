// Exact derivatives of the closed-form transient statistics (transient.hpp) with respect to
// design parameters, for gradient-based refinement: no numerical differencing of the
// statistics.
//
// A design parameter p enters through the network: tangent.M = dM/dp, and so on for C, K,
// the torques and the output rows. The eigenpairs follow by first-order perturbation of the
// state matrix A (not defective: the exact solver has already checked V's condition):
//   G = W·dA·V,  dλ_k = G_kk,  dV = V·Q,  dW = −Q·W,  Q_kl = G_kl/(λ_l − λ_k) (k ≠ l), Q_kk = 0
// (no normalization of dV is needed: the statistics do not depend on the eigenvectors'
// scale). Everything after the eigenpairs is the solver's own closed form, differentiated by
// hand in reverse (adjoint) mode, so the derivatives are exact to rounding wherever the
// statistics are.
#pragma once

#include <vector>

#include "solvers/linear/state_modes.hpp"
#include "solvers/linear/transient_grid.hpp"
#include "torsion/network.hpp"

namespace torsion {

// stats[i] and std_derivatives[i·P + j] (P = tangents.size()): the mean and std of output
// `output` at speed i of the table's grid over [start, start + duration] (the table's window), and
// the std's derivative along tangents[j] (only its M, C, K, mean_torque, harmonic torques and
// output rows are read). `modes` is DecomposeState(net): eigenvalues, V and W = V⁻¹. Networks with
// rigid modes or an ill-conditioned V are the caller's to refuse (the exact solver's Van Loan
// fallback).
//
// Cost: per speed one pass forward through the closed form and one back to the ~3r + 2hr modal
// quantities (r representative modes, h harmonics); the P directions are then one matrix
// product. So a Jacobian costs about as much as a few evaluations, whatever P is.
void ExactTransientDerivatives(const Network& net, const StateModes& modes, double start,
                               double duration, int output, const std::vector<Network>& tangents,
                               const TransientSpeedTable& table, SignalStats* stats,
                               double* std_derivatives);

}  // namespace torsion
