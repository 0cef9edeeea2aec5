/// @file
/// A value that follows the engine speed, such as a measured order amplitude (`{table: [[rpm,
/// value], …]}` in a model file): linear between rows, held at the end rows beyond them.
/// Linear, not a spline: it never overshoots a measured row, and it is what a table of a few
/// rows means to the engineer who measured it (as Modelica's CombiTable1D by default).
#pragma once

#include <string>
#include <vector>

namespace torsion {

/// A value tabled against the engine speed, linear between rows and constant outside them.
struct SpeedTable {
  std::vector<double> rpm;    ///< increasing, > 0
  std::vector<double> value;  ///< one per row

  /// No rows.
  bool empty() const { return rpm.empty(); }
  /// One row: a constant.
  static SpeedTable Constant(double value) { return SpeedTable{{1.0}, {value}}; }
  /// The value at this speed.
  double At(double speed_rpm) const;
  /// Why these rows are not a table ("" if they are): too few, not increasing, not positive.
  std::string Problem() const;
};

}  // namespace torsion
