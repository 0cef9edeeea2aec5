/// @file
/// Options of the analyses: every default, limit and key lives here, once. Each struct declares
/// its fields in Fields() (option_fields.hpp): the model loader reads a `study` block's keys from
/// it and reports a violation at the key's line and column, the programs make their flags and
/// the Python module its keywords from it, and Check() tests its domains before the rules that
/// join two fields. The plugins check the options again before they run.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"
#include "torsion/option_fields.hpp"

namespace torsion {

class Distributor;  ///< distributed.hpp

/// Seeds are read as 31-bit numbers everywhere.
inline constexpr double kMaxSeed = 2147483647;

/// A Pareto search's options (`study.pareto`; each field's meaning, domain and default: Fields()
/// and docs/reference/model.md).
struct ParetoOptions {
  int population = 100;                ///< `population`
  int generations = 100;               ///< `generations`
  double pareto_fraction = 1.0;        ///< `pareto_fraction`
  int elite_count = 4;                 ///< `elite_count`
  std::uint64_t seed = 1;              ///< `seed`
  int threads = 1;                     ///< evaluation threads (a run setting)
  Distributor* ranks = nullptr;        ///< the processes a batch is spread over; null: this one
  double crossover_probability = 0.9;  ///< `crossover_probability`
  double crossover_eta = 20.0;         ///< `crossover_eta`
  double mutation_probability = -1.0;  ///< `mutation_probability`
  double mutation_eta = 20.0;          ///< `mutation_eta`
  std::vector<double> reference;  ///< hypervolume reference point; empty: none (the study layer
                                  ///< puts 1.5 × the nominal design's objectives)

  /// Visits every declared field with its OptionInfo (option_fields.hpp).
  template <typename Self, typename Visit>
  static void Fields(Self& o, Visit&& visit) {
    visit(o.population,
          OptionInfo{"population", Domain::Closed(4, 100000).Even(), "individuals per generation"}
              .Flag());
    visit(o.generations, OptionInfo{"generations", Domain::Closed(0, 1000000),
                                    "generations after the initial population"}
                             .Flag());
    // Controlled elitism, MATLAB gamultiobj's ParetoFraction.
    visit(o.pareto_fraction, OptionInfo{"pareto_fraction", Domain::Closed(0, 1).OpenBelow(),
                                        "at most this share of the population from the first "
                                        "front"});
    // Accepted so that gamultiobj profiles load; NSGA-II does not read it: its (μ+λ) survival
    // keeps the best designs of parents and children anyway.
    visit(o.elite_count, OptionInfo{"elite_count", Domain::AtLeast(0),
                                    "gamultiobj's EliteCount, accepted and not read by NSGA-II"});
    visit(o.seed, OptionInfo{"seed", Domain::Closed(0, kMaxSeed),
                             "random seed: same seed, same options, same result"}
                      .Flag());
    visit(o.threads,
          OptionInfo{"threads", Domain::AtLeast(1),
                     "evaluation threads (default: all cores); the result does not depend on it"}
              .RunSetting());
    visit(o.crossover_probability, OptionInfo{"crossover_probability", Domain::Closed(0, 1),
                                              "probability of SBX crossover per pair"});
    visit(o.crossover_eta, OptionInfo{"crossover_eta", Domain::Above(0), "SBX distribution index"});
    visit(o.mutation_probability,
          OptionInfo{"mutation_probability", Domain::AtMost(1),
                     "polynomial mutation probability per variable; < 0: 1/dimension"});
    visit(o.mutation_eta,
          OptionInfo{"mutation_eta", Domain::Above(0), "polynomial mutation distribution index"});
  }

  /// The first field outside its domain, or a rule joining fields that fails.
  std::optional<Violation> Check() const;
  bool IsValid(std::string* error) const;  ///< false with Check()'s message
};

/// A front's local refinement options (`study.refine`; each field: Fields() and
/// docs/reference/model.md).
struct RefineOptions {
  int objective = 0;                 ///< the objective to lower (F̃1)
  int constraint = 1;                ///< kept from rising; must be affine in the design (F̃2)
  int max_iterations = 25;           ///< `max_iterations`
  double function_tolerance = 1e-7;  ///< `function_tolerance`
  bool anchor = true;                ///< `anchor`
  int gap_points = 10;               ///< `gap_points`
  int threads = 1;                   ///< evaluation threads (a run setting)
  Distributor* ranks = nullptr;      ///< the processes the points are spread over; null: this one
  /// Polled before each point (from any thread): once true, the points not yet begun are left
  /// as they are (a stop request).
  std::function<bool()> stop;
  /// Called after each point is done: points done, points to do (the front's, then with the
  /// anchor and gap points). One call at a time, from the refinement's threads; not over MPI.
  std::function<void(int done, int total)> progress;

  /// Visits every declared field with its OptionInfo (option_fields.hpp).
  template <typename Self, typename Visit>
  static void Fields(Self& o, Visit&& visit) {
    visit(o.max_iterations, OptionInfo{"max_iterations", Domain::Closed(1, 100000),
                                       "local iterations per front point (COBYLA: evaluations)"});
    visit(o.function_tolerance, OptionInfo{"function_tolerance", Domain::Above(0),
                                           "relative change of the objective that ends a "
                                           "point's iterations"});
    // New points where the search is weakest: the objective's unconstrained minimum.
    visit(o.anchor, OptionInfo{"anchor", Domain::Any(),
                               "add the objective's unconstrained minimum to the front"});
    visit(o.gap_points,
          OptionInfo{"gap_points", Domain::Closed(0, 1000),
                     "new points at the middle level of each of the largest gaps of the front"});
    // torsion-opt's --threads sets it with the search's.
    visit(o.threads, OptionInfo{"threads", Domain::AtLeast(1),
                                "evaluation threads; the result does not depend on it"}
                         .RunSetting());
  }

  /// The first field outside its domain.
  std::optional<Violation> Check() const;
  /// False with Check()'s message.
  bool IsValid(std::string* error) const;
};

/// A sensitivity analysis's options (`study.sensitivity`; each field: Fields() and
/// docs/reference/model.md).
struct SensitivityOptions {
  /// How the inputs are distributed.
  enum class Distribution { kNormal, kUniform };
  Distribution distribution = Distribution::kNormal;  ///< `distribution`
  double cov = 0.1;                                   ///< `cov`
  int points = 5;                                     ///< `points`
  int intervals = 1;                                  ///< `intervals`
  std::vector<double> cut_point;                      ///< M-DRM cut point; empty: the input means
  int samples = 4096;                                 ///< `samples`
  int bootstrap = 200;                                ///< `bootstrap`
  std::uint64_t seed = 1;                             ///< `seed`
  int threads = 1;                                    ///< evaluation threads (a run setting)
  Distributor* ranks = nullptr;  ///< the processes the samples are spread over; null: this one

  /// Visits every declared field with its OptionInfo (option_fields.hpp).
  template <typename Self, typename Visit>
  static void Fields(Self& o, Visit&& visit) {
    visit(o.distribution,
          OptionInfo{"distribution", Domain::Any(),
                     "inputs normal (mean nominal, sd cov·|nominal|) or uniform (the bounds)"}
              .Flag());
    visit(o.cov, OptionInfo{"cov", Domain::Closed(0, 1).OpenBelow().OpenAbove(),
                            "coefficient of variation of normal inputs"}
                     .Flag());
    visit(o.points,
          OptionInfo{"points", Domain::Closed(1, 64), "M-DRM quadrature points per parameter"}
              .Flag());
    // Put a kink of the function on a part boundary.
    visit(o.intervals, OptionInfo{"intervals", Domain::Closed(1, 64),
                                  "uniform inputs: composite Gauss–Legendre over this many equal "
                                  "parts"});
    visit(o.samples, OptionInfo{"samples", Domain::Closed(16, 1 << 22),
                                "Sobol base sample size N (N·(k+2) evaluations)"}
                         .Flag());
    visit(o.bootstrap, OptionInfo{"bootstrap", Domain::Closed(0, 100000),
                                  "Sobol bootstrap resamples for 95% intervals"}
                           .Flag());
    visit(o.seed, OptionInfo{"seed", Domain::Closed(0, kMaxSeed), "bootstrap seed"}.Flag());
    visit(o.threads,
          OptionInfo{"threads", Domain::AtLeast(1),
                     "evaluation threads (default: all cores); the result does not depend on it"}
              .RunSetting());
  }

  /// The first field outside its domain.
  std::optional<Violation> Check() const;
  /// False with Check()'s message.
  bool IsValid(std::string* error) const;
};

/// A calibration's solver (torsion-fit, study.fit). The robust loss is read as `loss:
/// {huber: δ}` or `{cauchy: δ}` (δ in standard deviations of a residual), not by Fields().
struct FitOptions {
  /// The robust loss of the residuals.
  enum class Loss { kNone, kHuber, kCauchy };
  int starts = 8;              ///< `starts`
  int max_iterations = 200;    ///< `max_iterations`
  bool exact_jacobian = true;  ///< `exact_jacobian`
  Loss loss = Loss::kNone;     ///< `loss`'s kind
  double loss_scale = 1.0;     ///< `loss`'s δ, in standard deviations
  int threads = 1;             ///< threads the starts run on (a run setting)

  /// Visits every declared field with its OptionInfo (option_fields.hpp).
  template <typename Self, typename Visit>
  static void Fields(Self& o, Visit&& visit) {
    // Order responses have local minima where a resonance is matched by the wrong mode.
    visit(o.starts, OptionInfo{"starts", Domain::Closed(1, 10000),
                               "start points: the model's values, then a Sobol sequence in the "
                               "bounds; the best end point is kept"}
                        .Flag());
    visit(o.max_iterations, OptionInfo{"max_iterations", Domain::Closed(1, 100000),
                                       "Levenberg–Marquardt iterations per start"}
                                .Flag());
    visit(o.exact_jacobian,
          OptionInfo{"exact_jacobian", Domain::Any(),
                     "linear models: the response's derivative by one more solve per parameter "
                     "(false: central differences of the residuals)"});
    visit(
        o.threads,
        OptionInfo{"threads", Domain::AtLeast(1),
                   "starts run in parallel (default: all cores); the result does not depend on it"}
            .RunSetting());
  }

  /// The first field outside its domain.
  std::optional<Violation> Check() const;
  /// False with Check()'s message.
  bool IsValid(std::string* error) const;
};

/// The losses' names: "none", "huber", "cauchy".
template <>
struct EnumNames<FitOptions::Loss> {
  /// each loss with its name
  static constexpr std::pair<FitOptions::Loss, const char*> kTable[] = {
      {FitOptions::Loss::kNone, "none"},
      {FitOptions::Loss::kHuber, "huber"},
      {FitOptions::Loss::kCauchy, "cauchy"}};
};

/// The distributions' names: "normal", "uniform".
template <>
struct EnumNames<SensitivityOptions::Distribution> {
  /// each distribution with its name
  static constexpr std::pair<SensitivityOptions::Distribution, const char*> kTable[] = {
      {SensitivityOptions::Distribution::kNormal, "normal"},
      {SensitivityOptions::Distribution::kUniform, "uniform"}};
};

}  // namespace torsion
