// How the std of a signal at one speed is defined (README, "Protocols").
#pragma once

#include <optional>

#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"

namespace torsion {

struct Protocol {
  enum class Kind {
    kTransient,  // from zero relative state, statistics over [start_s, start_s + duration_s]
    kSteady,     // the periodic steady state: std² = Σ_h |A_h|²/2
  };
  Kind kind = Kind::kTransient;
  double start_s = 0.0;     // transient only; 0 … 1e5 s
  double duration_s = 9.3;  // transient only; 0 < duration_s <= 1e5 s

  std::optional<Violation> Check() const;
};

template <>
struct EnumNames<Protocol::Kind> {
  static constexpr std::pair<Protocol::Kind, const char*> kTable[] = {
      {Protocol::Kind::kTransient, "transient"}, {Protocol::Kind::kSteady, "steady"}};
};

}  // namespace torsion
