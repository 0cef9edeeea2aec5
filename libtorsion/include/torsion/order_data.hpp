/// @file
/// Measured order responses: the rows of the CSV files a calibration is fitted to (torsion-fit
/// --data), one per speed, signal and order, as order tracking on a test bench gives them:
///   speed_rpm,signal,order,amplitude[,phase][,sigma]
/// the columns in any order, phase [rad] in the convention of orders.csv (the signal's order-q
/// part is amplitude·sin(q·φ_e + phase)), sigma the measurement's standard deviation. Lines
/// that start with '#' and blank lines are skipped.
#pragma once

#include <string>
#include <vector>

#include "torsion/error.hpp"
#include "torsion/model.hpp"

namespace torsion {

/// One measured order amplitude (and phase), a row of an order-data file.
struct OrderPoint {
  double speed_rpm = 0.0;  ///< the engine speed [rpm]
  int signal = -1;         ///< index into Model::signal_names()
  double order = 0.0;      ///< the engine order
  double amplitude = 0.0;  ///< the measured amplitude, in the signal's unit
  bool has_phase = false;  ///< the row gives a phase
  double phase = 0.0;      ///< the phase [rad], amplitude·sin(q·φ_e + phase)
  bool has_sigma = false;  ///< the row gives its standard deviation
  double sigma = 1.0;      ///< the amplitude's standard deviation (weights the residual)
  SourceMark mark;         ///< the row's file and line (column 1)
};

/// Reads `path` against `model` (with `params`, the values the fit starts from: which orders its
/// torques excite). Throws ModelError at file:line:col naming the column for a missing or unknown
/// column, a cell that is not a finite number, an unknown signal, an order no torque excites, a
/// speed outside the model's speed range, a negative amplitude, a sigma not > 0, a row with
/// another row's speed, signal and order (in this file or in `earlier`), and a file with no rows.
std::vector<OrderPoint> ReadOrderData(const std::string& path, const Model& model,
                                      const std::vector<double>& params,
                                      const std::vector<OrderPoint>& earlier = {});

}  // namespace torsion
