// Local refinement of a Pareto front by the ε-constraint method, whatever the local solver
// (Ceres' Levenberg–Marquardt, ceres_refine.hpp; NLopt's SLSQP and COBYLA, nlopt_refine.hpp):
//  - every front point p: minimize the objective (F̃1) with the constraint objective (F̃2, linear
//    in the design: a·x) held at p's own level and the box bounds; kept only if no worse in both;
//  - the anchor: the objective's minimum with the constraint free (the ε-constraint at a point's
//    own level can never reach it when it lies at a larger inertia);
//  - one point at the middle level of each of the largest gaps of the front.
// Each point is solved on its own by one thread, so the result does not depend on the thread
// count; over MPI ranks the front points are handed out and every rank solves the same few new
// points.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

#include "torsion/plugin.hpp"

namespace torsion {

// What a refinement spent: evaluations of the terms alone, and of the terms with their Jacobian.
struct RefineCounts {
  std::atomic<long> evaluations{0}, jacobians{0};
};

// One local solve: from `start`, on the constraint objective's level (a·x + b = level) if one is
// given, else anywhere in the box.
struct LocalTask {
  const std::vector<double>* start;
  double start_objective;
  std::optional<double> level;
};

// A local solver: the point it ends at, as FinishOnLevel returns it; nullopt if it failed.
// `constraint` is the constraint objective, a·x + b (Problem::Affine).
using LocalSolver = std::function<std::optional<ParetoPoint>(
    const Problem&, const LocalTask&, const AffineForm& constraint, const RefineOptions&,
    Problem::Workspace*, RefineCounts*)>;

// residuals: give each refined point its first-order residual (ParetoPoint::optimality, one
// Jacobian each); a derivative-free solver leaves them NaN.
RefineResult RefineFront(const Problem& problem, const std::vector<ParetoPoint>& front,
                         const RefineOptions& options, const LocalSolver& solve,
                         bool residuals = true);

// The variable through which a·x = level is kept: the one with the most room inside its bounds
// (relative to its range); −1 if none can carry it.
int LevelVariable(const std::vector<double>& x, const std::vector<double>& a,
                  const std::vector<double>& lo, const std::vector<double>& hi);

// The end of a local solve as a point: x put exactly on a·x + b = level (through the variable
// with the most room), evaluated, and stepped down by ulps until the constraint objective is not
// above the level; inside the box. nullopt if it leaves the box or an evaluation fails.
std::optional<ParetoPoint> FinishOnLevel(const Problem& problem, std::vector<double> x,
                                         const AffineForm& constraint, std::optional<double> level,
                                         const RefineOptions& options,
                                         Problem::Workspace* workspace, RefineCounts* counts);

}  // namespace torsion
