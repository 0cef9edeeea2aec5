#include "torsion/protocol.hpp"

#include <string>

namespace torsion {

std::optional<Violation> Protocol::Check() const {
  if (kind == Kind::kSteady) return std::nullopt;
  if (!(duration_s > 0 && duration_s <= 1e5))
    return Violation{"duration", "0 < duration <= 1e5 s", ShortestText(duration_s)};
  if (!(start_s >= 0 && start_s <= 1e5))
    return Violation{"start", "0 <= start <= 1e5 s", ShortestText(start_s)};
  return std::nullopt;
}

}  // namespace torsion
