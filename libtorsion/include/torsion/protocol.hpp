/// @file
/// How the std of a signal at one speed is defined (docs/guide/protocols.md).
#pragma once

#include <optional>

#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"
#include "torsion/option_fields.hpp"

namespace torsion {

/// How the std of a signal at one speed is defined (see the file's description): the model's
/// `protocol:` block.
struct Protocol {
  /// The two definitions.
  enum class Kind {
    kTransient,  ///< from zero relative state, statistics over [start_s, start_s + duration_s]
    kSteady,     ///< the periodic steady state: std² = Σ_h |A_h|²/2
  };
  Kind kind = Kind::kTransient;  ///< which definition
  double start_s = 0.0;          ///< transient only
  double duration_s = 9.3;       ///< transient only

  /// The `protocol:` block's keys (option_fields.hpp).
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
  std::optional<Violation> Check() const;  ///< the domains (a steady protocol has no window)
};

/// The kinds' names in model files: "transient", "steady".
template <>
struct EnumNames<Protocol::Kind> {
  /// each kind with its name
  static constexpr std::pair<Protocol::Kind, const char*> kTable[] = {
      {Protocol::Kind::kTransient, "transient"}, {Protocol::Kind::kSteady, "steady"}};
};

}  // namespace torsion
