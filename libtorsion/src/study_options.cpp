#include "torsion/study_options.hpp"

namespace torsion {
namespace {

constexpr std::uint64_t kMaxSeed = 2147483647;  // seeds are read as 31-bit numbers everywhere

std::optional<Violation> Violated(const char* field, const char* constraint, double value) {
  return Violation{field, constraint, ShortestText(value)};
}

}  // namespace

std::optional<Violation> ParetoOptions::Check() const {
  if (population < 4 || population > 100000 || population % 2)
    return Violated("population", "population even and 4 <= population <= 100000", population);
  if (generations < 0 || generations > 1000000)
    return Violated("generations", "0 <= generations <= 1000000", generations);
  if (static_cast<double>(population) * (generations + 1.0) > 1e9)
    return Violated("generations", "population * (generations + 1) <= 1e9 evaluations",
                    generations);
  if (!(pareto_fraction > 0 && pareto_fraction <= 1))
    return Violated("pareto_fraction", "0 < pareto_fraction <= 1", pareto_fraction);
  if (elite_count < 0 || elite_count > population)
    return Violated("elite_count", "0 <= elite_count <= population", elite_count);
  if (seed > kMaxSeed) return Violated("seed", "seed <= 2147483647", static_cast<double>(seed));
  if (threads < 1) return Violated("threads", "threads >= 1", threads);
  if (!(crossover_probability >= 0 && crossover_probability <= 1))
    return Violated("crossover_probability", "0 <= crossover_probability <= 1",
                    crossover_probability);
  if (!(crossover_eta > 0)) return Violated("crossover_eta", "crossover_eta > 0", crossover_eta);
  if (!(mutation_eta > 0)) return Violated("mutation_eta", "mutation_eta > 0", mutation_eta);
  if (mutation_probability > 1)
    return Violated("mutation_probability", "mutation_probability <= 1", mutation_probability);
  return std::nullopt;
}

std::optional<Violation> RefineOptions::Check() const {
  if (max_iterations < 1 || max_iterations > 100000)
    return Violated("max_iterations", "1 <= max_iterations <= 100000", max_iterations);
  if (!(function_tolerance > 0))
    return Violated("function_tolerance", "function_tolerance > 0", function_tolerance);
  if (gap_points < 0 || gap_points > 1000)
    return Violated("gap_points", "0 <= gap_points <= 1000", gap_points);
  if (threads < 1) return Violated("threads", "threads >= 1", threads);
  if (objective == constraint) return Violated("constraint", "constraint != objective", constraint);
  return std::nullopt;
}

std::optional<Violation> SensitivityOptions::Check() const {
  if (!(cov > 0 && cov < 1)) return Violated("cov", "0 < cov < 1", cov);
  if (points < 1 || points > 64) return Violated("points", "1 <= points <= 64", points);
  if (intervals < 1 || intervals > 64)
    return Violated("intervals", "1 <= intervals <= 64", intervals);
  if (samples < 16 || samples > (1 << 22))
    return Violated("samples", "16 <= samples <= 4194304", samples);
  if (bootstrap < 0 || bootstrap > 100000)
    return Violated("bootstrap", "0 <= bootstrap <= 100000", bootstrap);
  if (seed > kMaxSeed) return Violated("seed", "seed <= 2147483647", static_cast<double>(seed));
  if (threads < 1) return Violated("threads", "threads >= 1", threads);
  return std::nullopt;
}

bool ParetoOptions::IsValid(std::string* error) const {
  return NoViolation(Check(), "ParetoOptions", error);
}
bool RefineOptions::IsValid(std::string* error) const {
  return NoViolation(Check(), "RefineOptions", error);
}
bool SensitivityOptions::IsValid(std::string* error) const {
  return NoViolation(Check(), "SensitivityOptions", error);
}

}  // namespace torsion
