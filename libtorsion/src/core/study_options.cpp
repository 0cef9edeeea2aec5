#include "torsion/study_options.hpp"

#include <cmath>

namespace torsion {

// Each field's domain is declared with it (Fields()); what is left here joins two fields.

std::optional<Violation> ParetoOptions::Check() const {
  if (auto violation = DomainViolation(*this)) return violation;
  if (static_cast<double>(population) * (generations + 1.0) > 1e9)
    return Violation{"generations", "population * (generations + 1) <= 1e9 evaluations",
                     ShortestText(generations)};
  if (elite_count > population)
    return Violation{"elite_count", "0 <= elite_count <= population", ShortestText(elite_count)};
  return std::nullopt;
}

std::optional<Violation> RefineOptions::Check() const {
  if (auto violation = DomainViolation(*this)) return violation;
  if (objective == constraint)
    return Violation{"constraint", "constraint != objective", ShortestText(constraint)};
  return std::nullopt;
}

std::optional<Violation> SensitivityOptions::Check() const { return DomainViolation(*this); }

std::optional<Violation> FitOptions::Check() const {
  if (auto violation = DomainViolation(*this)) return violation;
  if (loss != Loss::kNone && !(loss_scale > 0 && std::isfinite(loss_scale)))
    return Violation{"loss", "the loss's scale > 0", ShortestText(loss_scale)};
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
bool FitOptions::IsValid(std::string* error) const {
  return NoViolation(Check(), "FitOptions", error);
}

}  // namespace torsion
