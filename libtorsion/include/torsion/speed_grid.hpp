// The engine speeds an analysis runs at: evenly spaced, both ends included.
#pragma once

#include <optional>
#include <vector>

#include "torsion/error.hpp"

namespace torsion {

struct SpeedGrid {
  double from_rpm = 600.0;  // > 0
  double to_rpm = 2000.0;   // from_rpm < to_rpm <= 1e5
  // >= 2: objectives integrate std over the speed range (trapezoid rule), which one speed, or
  // a range of zero width, does not have. One speed is `torsion-sim --time`.
  int points = 141;  // 2 … 100 000

  std::vector<double> Speeds() const;
  std::optional<Violation> Check() const;
};

}  // namespace torsion
