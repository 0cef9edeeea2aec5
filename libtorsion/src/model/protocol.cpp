#include "torsion/protocol.hpp"

namespace torsion {

std::optional<Violation> Protocol::Check() const {
  if (kind == Kind::kSteady) return std::nullopt;
  return DomainViolation(*this);
}

}  // namespace torsion
