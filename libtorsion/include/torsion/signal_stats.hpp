/// @file
/// SignalStats: what the solvers give of one output signal, and what objectives read.
#pragma once

namespace torsion {

/// Mean and standard deviation of one signal over a window (or over a period in steady state).
struct SignalStats {
  double mean = 0.0;  ///< the mean
  double std = 0.0;   ///< the standard deviation
};

}  // namespace torsion
