// Options of the analyses: every default and every limit lives here, once. The model loader
// fills them from a model file's `study` block (field names are the file's keys) and reports a
// violation at the key's line and column; the apps fill them from their flags; the plugins
// check them again before they run. Check() names the first violated constraint.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "torsion/error.hpp"

namespace torsion {

struct ParetoOptions {
  int population = 100;          // individuals per generation; even, 4 … 100 000
  int generations = 100;         // generations after the initial population; 0 … 1e6
  double pareto_fraction = 1.0;  // at most this share of the population from the first front
                                 // (controlled elitism, MATLAB gamultiobj's ParetoFraction)
  // Accepted so that gamultiobj profiles load; NSGA-II does not read it: its (μ+λ) survival
  // keeps the best designs of parents and children anyway.
  int elite_count = 4;     // 0 … population
  std::uint64_t seed = 1;  // same seed, same options → same result; 0 … 2^31 − 1
  int threads = 1;         // evaluation threads; the result does not depend on it
  double crossover_probability = 0.9;
  double crossover_eta = 20.0;         // SBX distribution index
  double mutation_probability = -1.0;  // per variable; < 0 means 1/dimension
  double mutation_eta = 20.0;          // polynomial mutation distribution index
  std::vector<double> reference;       // hypervolume reference point; empty: no hypervolume

  std::optional<Violation> Check() const;
  bool IsValid(std::string* error) const;  // false with Check()'s message
};

struct RefineOptions {
  int objective = 0;        // the objective to lower (F̃1)
  int constraint = 1;       // kept from rising; must be linear in the design (F̃2)
  int max_iterations = 25;  // local iterations per point (COBYLA: evaluations); 1 … 100 000
  double function_tolerance = 1e-7;
  // New points where the search is weakest: the objective's unconstrained minimum (the
  // anchor), and one at the middle level of each of the largest gaps of the front (0 … 1000).
  bool anchor = true;
  int gap_points = 10;
  int threads = 1;
  // Polled before each point (from any thread): once true, the points not yet begun are left
  // as they are (a stop request).
  std::function<bool()> stop;
  // Called after each point is done: points done, points to do (the front's, then with the
  // anchor and gap points). One call at a time, from the refinement's threads; not over MPI.
  std::function<void(int done, int total)> progress;

  std::optional<Violation> Check() const;
  bool IsValid(std::string* error) const;
};

struct SensitivityOptions {
  enum class Distribution { kNormal, kUniform };
  Distribution distribution = Distribution::kNormal;  // normal: mean nominal, sd cov·|nominal|
  double cov = 0.1;                                   // 0 < cov < 1
  int points = 5;     // quadrature points per parameter (M-DRM); 1 … 64
  int intervals = 1;  // uniform inputs: composite Gauss–Legendre over this many equal parts
                      // (put a kink of the function on a part boundary); 1 … 64
  std::vector<double> cut_point;  // M-DRM cut point; empty: the input means
  int samples = 4096;             // base sample size (Sobol); 16 … 2^22
  int bootstrap = 200;            // bootstrap resamples for confidence intervals (Sobol); 0 … 1e5
  std::uint64_t seed = 1;         // 0 … 2^31 − 1
  int threads = 1;

  std::optional<Violation> Check() const;
  bool IsValid(std::string* error) const;
};

}  // namespace torsion
