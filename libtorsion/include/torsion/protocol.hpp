// How the std of a signal at one speed is defined (README, "Protocols").
#pragma once

#include <optional>

#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"
#include "torsion/option_fields.hpp"

namespace torsion {

struct Protocol {
  enum class Kind {
    kTransient,  // from zero relative state, statistics over [start_s, start_s + duration_s]
    kSteady,     // the periodic steady state: std² = Σ_h |A_h|²/2
  };
  Kind kind = Kind::kTransient;
  double start_s = 0.0;     // transient only
  double duration_s = 9.3;  // transient only

  // The `protocol:` block's keys (option_fields.hpp).
  template <typename Self, typename Visit>
  static void Fields(Self& p, Visit&& visit) {
    visit(p.kind, OptionInfo{"kind", Domain::Any(),
                             "transient: from rest, statistics over a window; steady: the "
                             "periodic steady state"}
                      .Required());
    visit(p.start_s, OptionInfo{"start", Domain::Closed(0, 1e5),
                                "transient: where the statistics window starts [s]"});
    visit(p.duration_s, OptionInfo{"duration", Domain::Closed(0, 1e5).OpenBelow(),
                                   "transient: the statistics window's length [s]; a model file's "
                                   "transient protocol gives it"});
  }
  std::optional<Violation> Check() const;  // the domains (a steady protocol has no window)
};

template <>
struct EnumNames<Protocol::Kind> {
  static constexpr std::pair<Protocol::Kind, const char*> kTable[] = {
      {Protocol::Kind::kTransient, "transient"}, {Protocol::Kind::kSteady, "steady"}};
};

}  // namespace torsion
