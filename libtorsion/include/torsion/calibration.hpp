/// @file
/// Calibration: the values of some parameters of a model fitted to measured order responses
/// (order_data.hpp) or to a measured time history (time_data.hpp) by Ceres' Levenberg–Marquardt
/// within the design's bounds, from several starts, with the covariance of the estimates at the
/// best end point (ceres::Covariance): standard errors, correlations, 95% intervals — and, where
/// the data cannot separate some parameters, the combination they leave undetermined.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "torsion/model.hpp"
#include "torsion/order_data.hpp"
#include "torsion/study_options.hpp"
#include "torsion/time_data.hpp"

namespace torsion {

/// One start of a fit: where it began and ended, and how.
struct FitStart {
  std::vector<double> from;  ///< the start point
  std::vector<double> to;    ///< where Levenberg–Marquardt ended
  double cost = 0.0;         ///< ½ Σ ρ(r²) at `to`
  int iterations = 0;        ///< Levenberg–Marquardt iterations
  bool converged = false;    ///< Ceres reported convergence
  std::string termination;   ///< Ceres' message
};

/// A fit's outcome: the estimates, their uncertainty, identifiability, and each start.
struct FitResult {
  std::vector<std::string> names;  ///< the fitted parameters
  std::vector<double> lower;       ///< their lower bounds (the design's)
  std::vector<double> upper;       ///< their upper bounds
  std::vector<double> initial;     ///< the first start: the model's values, within the bounds
  std::vector<double> estimates;   ///< the best start's end point
  std::vector<bool> at_bound;      ///< an estimate on its bound: its interval means little
  /// From the covariance: empty when the Jacobian is rank-deficient (see `unidentified`).
  std::vector<double> standard_errors;
  std::vector<std::array<double, 2>> intervals;  ///< 95%
  std::vector<std::vector<double>> correlation;  ///< of the estimates
  std::vector<std::vector<double>> covariance;   ///< of the estimates
  /// Given sigmas: the covariance is (JᵀJ)⁻¹. None: scaled by s² = 2·cost/(residuals − parameters),
  /// and the intervals use Student's t with that many degrees of freedom.
  bool sigma_given = false;
  double residual_scale = 1.0;  ///< s (1 with sigmas)
  /// The Jacobian's singular values with its columns scaled by the estimates (relative changes):
  /// condition = largest / smallest.
  double condition = 0.0;
  /// "" when the data determine every parameter; else what they cannot separate, with the
  /// direction (per parameter, relative change ∝ direction) along which the fit does not change.
  std::string unidentified;
  std::vector<double> direction;  ///< per parameter, the relative change that does not change the
                                  ///< fit (with `unidentified`)
  double cost = 0.0;              ///< ½ Σ ρ(r²) at the estimates
  double residual_rms = 0.0;      ///< √(Σ r²/residuals), r the weighted residuals
  int residuals = 0;              ///< how many residuals
  std::vector<FitStart> starts;   ///< every start, in order
  int best_start = 0;             ///< the index of the best in `starts`
  bool converged = false;         ///< the best start's
  /// The Jacobian was the data's exact one (order responses of a linear model, asked for); else
  /// central differences.
  bool exact_jacobian = false;
  /// Order data of a model with coupling laws: the measured speeds at which the fitted model has
  /// no periodic orbit. Its coefficients there are averages over the periods marched (chaotic
  /// rattle, say): not smooth in the parameters, they can stall the fit.
  std::vector<double> aperiodic_rpm;
};

/// Called as each start of a fit ends: (starts ended, starts in all, the best cost so far).
using FitProgress = std::function<void(int ended, int starts, double best_cost)>;

/// Fits `fitted` (indices of design parameters) to `points`, the other parameters at `base`.
/// With coupling laws, the order responses are the Fourier coefficients of the periodic orbits
/// (order_response.hpp), differentiated by central differences. Throws std::invalid_argument for
/// what cannot be fitted (a fixed parameter, fewer residuals than parameters, sigmas given for some
/// points only). `progress`, if given, is called as each start ends with how many have, of
/// how many (from the threads that run them, one call at a time).
FitResult FitOrderResponses(const Model& model, const std::vector<double>& base,
                            const std::vector<int>& fitted, const std::vector<OrderPoint>& points,
                            const FitOptions& options, const FitProgress& progress = {});

/// Fits `fitted` to a measured time history at `speed_rpm`, against the model's own time history
/// from zero relative state (SimulateAnyNetwork: coupling laws included, by the event-locating
/// integrator at a relative tolerance of 1e-10), equal weights, central differences. Throws
/// std::invalid_argument as FitOrderResponses does.
FitResult FitTimeHistory(const Model& model, const std::vector<double>& base,
                         const std::vector<int>& fitted, const TimeData& data, double speed_rpm,
                         const FitOptions& options, const FitProgress& progress = {});

/// The model's time history at the data's times, [signal][sample], for `params`.
std::vector<std::vector<double>> TimeHistoryAt(const Model& model,
                                               const std::vector<double>& params,
                                               const TimeData& data, double speed_rpm);

/// Every parameter's value: `base` with x[j] in the place fitted[j].
std::vector<double> WithFitted(std::vector<double> base, const std::vector<int>& fitted,
                               const double* x);

/// The model's order responses Z = amplitude·e^{i·phase} at `points` for every parameter's
/// value in `params` (for fit.csv and the plots: the fitted and the starting model).
std::vector<std::array<double, 2>> OrderResponsesAt(const Model& model,
                                                    const std::vector<double>& params,
                                                    const std::vector<OrderPoint>& points);

}  // namespace torsion
