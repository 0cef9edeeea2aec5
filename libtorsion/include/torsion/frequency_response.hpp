/// @file
/// The frequency response of a network with piecewise-linear laws, traced by pseudo-arclength
/// continuation of its period-1 orbit in the engine speed: the unknowns are the orbit's start
/// state x₀ and the speed Ω, the equations Φ_P(Ω)(x₀; Ω) − x₀ = 0 (the exact period map,
/// periodic_orbit.hpp) and one more that fixes the step along the branch. So the branch is
/// followed where the speed turns back — around the folds of a resonance that bends over (a
/// hardening two-stage spring, a softening gap), over the unstable part between them — where a
/// speed-by-speed sweep jumps instead.
///
/// Each point carries its largest Floquet multipliers (stable when every |μ| ≤ 1). Where the
/// branch bifurcates between two points the bifurcation is located by regula falsi along the
/// branch and given its own entry: a fold where the branch's speed turns (a real multiplier
/// through +1), a period doubling where a real multiplier crosses −1 (the period-1 branch goes
/// on, unstable; the period-2 orbit born there is the grid sweep's subharmonic), a
/// Neimark–Sacker point where a complex pair crosses the unit circle (a torus: the motion
/// becomes quasi-periodic, the grid sweep's aperiodic speeds).
#pragma once

#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "torsion/network.hpp"

namespace torsion {

/// One point of a continued branch: its speed, its orbit's statistics and stability.
struct ResponsePoint {
  double speed_rpm = 0.0;          ///< the engine speed [rpm]
  std::vector<SignalStats> stats;  ///< per output of the network, over the orbit's period
  Eigen::VectorXd start;           ///< the orbit's state at t = 0 (deviation from the static)
  /// outputs × ContinuationOptions::orders: each order's part Re(Y·e^{iqφ_e}) of each output
  /// over the orbit (empty without orders).
  Eigen::MatrixXcd order_parts;
  double floquet_max = 0.0;  ///< the largest Floquet multiplier's modulus
  /// The largest multipliers (kShownMultipliers at most), largest modulus first.
  std::vector<std::complex<double>> multipliers;
  bool stable = true;            ///< floquet_max < 1 (to the solver's tolerance)
  bool fold = false;             ///< the speed turned back between the previous point and this
  bool period_doubling = false;  ///< a real multiplier crossed −1 since the previous point
  bool neimark_sacker = false;   ///< a complex pair crossed the unit circle since then
  int newton_iterations = 0;     ///< Newton iterations of its corrector
};

/// How many multipliers a point keeps.
inline constexpr int kShownMultipliers = 3;

/// A bifurcation located between two points of the branch.
struct Bifurcation {
  /// Which one: the branch's speed turns; a real multiplier through −1; a complex pair through
  /// the unit circle.
  enum class Kind { kFold, kPeriodDoubling, kNeimarkSacker };
  Kind kind = Kind::kFold;  ///< which one
  ResponsePoint at;         ///< the orbit there (speed, statistics, multipliers)
  int after_point = 0;      ///< between points after_point − 1 and after_point
  /// "fold", "period_doubling", "neimark_sacker": frequency_response.csv's `bifurcation`.
  std::string Name() const;
};

/// A frequency response traced by pseudo-arclength continuation, with its bifurcations.
struct FrequencyResponse {
  std::vector<ResponsePoint> points;      ///< in the order of the branch
  std::vector<Bifurcation> bifurcations;  ///< located on it, in the order of the branch
  bool complete = false;                  ///< the branch reached the range's other end
  std::string ended;                      ///< why it stopped, when it did not
  /// The bifurcations of one kind, in the order of the branch.
  std::vector<Bifurcation> Of(Bifurcation::Kind kind) const;
};

/// The range and limits of a continuation.
struct ContinuationOptions {
  double from_rpm = 0.0;  ///< where the branch starts [rpm]
  double to_rpm = 0.0;    ///< where it should end [rpm]
  int max_points = 5000;  ///< the most points traced before it stops
  /// The orders whose parts each point gives (ResponsePoint::order_parts): any whole multiple
  /// of the forcing's base order (WhyNoOrderResponse), superharmonics included.
  std::vector<double> orders;
  std::function<void(const ResponsePoint&)> on_point;  ///< after every point (progress)
};

/// A network that follows the speed (pendulums, tabled torques, an engine's oscillating masses)
/// is taken at each speed the branch visits, so ∂/∂rpm includes its change. Throws
/// std::invalid_argument for a network the shooting cannot take (smooth laws, forcing with no
/// common period, an order that is no multiple of its base order).
FrequencyResponse TraceFrequencyResponse(const Network& net, const ContinuationOptions& options);

}  // namespace torsion
