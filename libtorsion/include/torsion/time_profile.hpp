/// @file
/// A torque against time (`profile:` of a torque in a model file: a step, a ramp or a table), for
/// time histories and run-ups: a tip-in, a clutch engagement. Piecewise linear between rows,
/// held at the end rows beyond them; two rows at one time make a jump (the later row holds from
/// that time on).
#pragma once

#include <string>
#include <vector>

namespace torsion {

/// A torque against time, linear between rows and constant outside them.
struct TimeProfile {
  std::vector<double> time_s;  ///< non-decreasing, ≥ 0
  std::vector<double> value;   ///< N·m, one per row

  /// No rows.
  bool empty() const { return time_s.empty(); }
  /// The value at time t.
  double At(double t) const;
  /// Why these rows are not a profile ("" if they are).
  std::string Problem() const;

  /// 0 before at_s, `value` from then on.
  static TimeProfile Step(double at_s, double value) { return {{at_s, at_s}, {0.0, value}}; }
  /// 0 before start_s, linear to `value` at end_s, `value` after.
  static TimeProfile Ramp(double start_s, double end_s, double value) {
    return {{start_s, end_s}, {0.0, value}};
  }
};

}  // namespace torsion
