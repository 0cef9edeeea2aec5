/// @file
/// Which solver a protocol and a network's physics take (MakeResponseSolver), why none fits, and
/// whether the one taken reads the integrator tolerance: the choice every front end asks of the
/// library. The solvers' interface is solver.hpp.
#pragma once

#include <memory>
#include <string>

#include "torsion/protocol.hpp"
#include "torsion/solver.hpp"

namespace torsion {

/// Why no solver of `options` fits a network of this physics under `protocol`; "" if one does.
std::string SolverMismatch(const Protocol& protocol, const SolverOptions& options,
                           NetworkPhysics physics);

/// Whether the solver MakeResponseSolver picks for these reads the integrator tolerance (CVODES
/// for smooth laws, steady or transient; the integrators of --solver integrator), so a program
/// can refuse a tolerance that would act on nothing.
bool ReadsIntegratorTolerance(const Protocol& protocol, const SolverOptions& options,
                              NetworkPhysics physics);

/// Why an explicit exact solver is refused on a network with a free part (every analysis, one
/// rule), and what to use instead.
std::string ExactOnFreeNetwork();

/// The solver of a protocol: steady state, or transient statistics over the protocol's window.
/// `speed_dependent` (a model with centrifugal pendulums): one that prepares the network anew
/// at every speed. Throws std::invalid_argument with SolverMismatch's message if none fits.
std::unique_ptr<ResponseSolver> MakeResponseSolver(const Protocol& protocol,
                                                   const SolverOptions& options = {},
                                                   NetworkPhysics physics = NetworkPhysics::kLinear,
                                                   bool speed_dependent = false);

}  // namespace torsion
