/// @file
/// A measured time history at one engine speed, for a calibration against the model's own time
/// history from zero relative state (torsion-fit --time RPM): a CSV with a time_s column and one
/// column per signal (named as the model's signals, as torsion-sim --time writes them), sampled
/// at a constant step. Lines that start with '#' and blank lines are skipped.
#pragma once

#include <string>
#include <vector>

#include "torsion/model.hpp"

namespace torsion {

/// A measured time history (a time-data file), read against a model.
struct TimeData {
  std::string file;                         ///< the file it was read from
  std::vector<int> signals;                 ///< indices into Model::signal_names()
  std::vector<double> time_s;               ///< t_i = (first + i)·step
  std::vector<std::vector<double>> values;  ///< [signal][sample]
  double step_s = 0.0;                      ///< the sampling step [s]
  int first = 0;  ///< the first sample's index on the step's grid from t = 0
};

/// Throws ModelError at file:line:col for a missing time_s column, an unknown or repeated signal
/// column, a cell that is not a finite number, times that do not step evenly from a multiple of
/// the step, and a file with fewer than two rows.
TimeData ReadTimeData(const std::string& path, const Model& model);

}  // namespace torsion
