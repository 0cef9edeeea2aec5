// NSGA-II (Deb, Pratap, Agarwal, Meyarivan, IEEE TEC 2002): fast non-dominated sorting,
// crowding distance, binary tournament, SBX crossover and polynomial mutation (the bounded
// forms of Deb's reference code), (μ+λ) survival. With ParetoOptions::pareto_fraction < 1 the
// survival is controlled-elitist like MATLAB's gamultiobj: at most that share of the next
// population comes from the first front.
//
// Written here rather than taken from a library: no Debian package offers a multi-objective GA
// for C++ (pagmo is not packaged), and the determinism contract (all random numbers drawn on one
// thread from one seeded stream, evaluations in parallel) is ours to guarantee.
//
// Defaults are Deb's: crossover probability 0.9, η_c = 20, mutation probability 1/n, η_m = 20.
// A design that fails to evaluate is infeasible: dominated by every feasible one.
// Checkpoints hold the population, its objectives and the generator state, so a resumed run
// continues bit for bit like one that never stopped.
#pragma once

#include "torsion/plugin.hpp"

namespace torsion {

class Nsga2 final : public ParetoSearch {
 public:
  ParetoResult Optimize(const Problem& problem, const ParetoOptions& options,
                        const ParetoHooks& hooks = {}) const override;
};

void RegisterNsga2(PluginRegistry& registry);

}  // namespace torsion
