/// @file
/// The frequency response of a network with piecewise-linear laws, traced by pseudo-arclength
/// continuation of its period-1 orbit in the engine speed: the unknowns are the orbit's start
/// state x₀ and the speed Ω, the equations Φ_P(Ω)(x₀; Ω) − x₀ = 0 (the exact period map,
/// periodic_orbit.hpp) and one more that fixes the step along the branch. So the branch is
/// followed where the speed turns back — around the folds of a resonance that bends over (a
/// hardening two-stage spring, a softening gap), over the unstable part between them — where a
/// speed-by-speed sweep jumps instead.
///
/// Each point carries its Floquet multipliers' max |μ| (stable when ≤ 1); a fold is where the
/// branch's speed turns; a period doubling where a real multiplier crosses −1 (the period-1
/// branch goes on, unstable; the period-2 orbit born there is the grid sweep's subharmonic).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "torsion/network.hpp"

namespace torsion {

/// One point of a continued branch: its speed, its orbit's statistics and stability.
struct ResponsePoint {
  double speed_rpm = 0.0;          ///< the engine speed [rpm]
  std::vector<SignalStats> stats;  ///< per output of the network, over the orbit's period
  double floquet_max = 0.0;        ///< the largest Floquet multiplier's modulus
  bool stable = true;              ///< floquet_max < 1 (to the solver's tolerance)
  bool fold = false;               ///< the speed turned back between the previous point and this
  bool period_doubling = false;    ///< a real multiplier crossed −1 since the previous point
  int newton_iterations = 0;       ///< Newton iterations of its corrector
};

/// A fold located between two points: the speed where the branch turns, and the response there
/// (by the branch's cubic interpolation in its arclength).
struct Fold {
  double speed_rpm = 0.0;          ///< where the branch turns [rpm]
  std::vector<SignalStats> stats;  ///< per output, at the fold
  int after_point = 0;             ///< between points after_point − 1 and after_point
};

/// A frequency response traced by pseudo-arclength continuation, with its folds.
struct FrequencyResponse {
  std::vector<ResponsePoint> points;  ///< in the order of the branch
  std::vector<Fold> folds;            ///< the folds located on it
  bool complete = false;              ///< the branch reached the range's other end
  std::string ended;                  ///< why it stopped, when it did not
};

/// The range and limits of a continuation.
struct ContinuationOptions {
  double from_rpm = 0.0;                               ///< where the branch starts [rpm]
  double to_rpm = 0.0;                                 ///< where it should end [rpm]
  int max_points = 5000;                               ///< the most points traced before it stops
  std::function<void(const ResponsePoint&)> on_point;  ///< after every point (progress)
};

/// Throws std::invalid_argument for a network the shooting cannot take (smooth laws, free parts,
/// forcing with no common period).
FrequencyResponse TraceFrequencyResponse(const Network& net, const ContinuationOptions& options);

}  // namespace torsion
