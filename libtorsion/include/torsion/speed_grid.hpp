/// @file
/// The engine speeds an analysis runs at: evenly spaced, both ends included.
#pragma once

#include <optional>
#include <vector>

#include "torsion/error.hpp"
#include "torsion/option_fields.hpp"

namespace torsion {

/// An evenly spaced engine-speed grid: the model's `speeds:` block.
struct SpeedGrid {
  double from_rpm = 600.0;  ///< the lowest speed [rpm]
  double to_rpm = 2000.0;   ///< the highest speed [rpm]
  int points = 141;         ///< the number of speeds, both ends included

  /// The `speeds:` block's keys (option_fields.hpp). At least two points and to > from:
  /// objectives integrate std over the speed range (trapezoid rule), which one speed, or a range
  /// of zero width, does not have. One speed is `torsion-sim --time`.
  template <typename Self, typename Visit>
  static void Fields(Self& g, Visit&& visit) {
    const Domain rpm = Domain::Closed(0, 1e5).OpenBelow();
    visit(g.from_rpm, OptionInfo{"from", rpm, "the lowest engine speed [rpm]"}.Required());
    visit(g.to_rpm, OptionInfo{"to", rpm, "the highest engine speed [rpm], above from"}.Required());
    visit(g.points, OptionInfo{"points", Domain::Closed(2, 100000),
                               "speeds from `from` to `to`, evenly spaced, both included"}
                        .Required());
  }
  /// The speeds [rpm].
  std::vector<double> Speeds() const;
  std::optional<Violation> Check() const;  ///< the domains, and to > from
};

}  // namespace torsion
