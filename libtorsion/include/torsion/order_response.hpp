/// @file
/// Order responses: per engine speed, the steady-state amplitude and phase of each engine order in
/// each output — what order tracking of a measured speed or torque gives on a test bench, and what
/// a model is fitted to (torsion-sim --sweep --orders writes them as orders.csv). For a linear
/// network, exact: the harmonic response (K − (qΩ)²M + iqΩC)⁻¹·F_q of order q's torques. With
/// coupling laws: the Fourier coefficients of the steady protocol's orbit at each speed
/// (periodic_orbit.hpp: exact for piecewise-linear laws, integrated for smooth ones), the orbits
/// continued speed after speed along the grid as a sweep does.
#pragma once

#include <string>
#include <vector>

#include "torsion/network.hpp"
#include "torsion/periodic_orbit.hpp"

namespace torsion {

/// The order responses of a network's outputs over speeds.
struct OrderResponse {
  std::vector<double> speeds_rpm;  ///< the speeds [rpm]
  std::vector<double> orders;      ///< the engine orders
  /// [output][order][speed]: the output's order-q part is amplitude·sin(q·φ_e + phase), φ_e the
  /// engine angle — the convention of the model file's harmonics. Orders no torque excites are 0.
  std::vector<std::vector<std::vector<double>>> amplitude;  ///< see above
  std::vector<std::vector<std::vector<double>>> phase;      ///< see above [rad]
  /// Per speed, how its orbit was found (networks with coupling laws; empty for linear ones): a
  /// subharmonic orbit's coefficients are over its whole period, an aperiodic speed's over the
  /// periods marched (what order tracking of a long record gives).
  std::vector<OrbitStatus> orbits;
};

/// Throws std::invalid_argument where the steady state cannot be solved at some speed. With
/// coupling laws, every order that WhyNoOrderResponse accepts is the orbit's Fourier part.
/// `integrator_tolerance`: CVODES's, for smooth laws.
OrderResponse ComputeOrderResponse(const Network& net, const std::vector<double>& speeds_rpm,
                                   const std::vector<double>& orders,
                                   double integrator_tolerance = 1e-8);

/// `net` with a torque that is zero everywhere at each of `orders` it has no harmonic of: the
/// marches then carry that order's oscillator, and their Fourier sums include it.
Network WithOrders(const Network& net, const std::vector<double>& orders);

/// The orders some harmonic torque of `net` excites, ascending; an order whose torques cancel
/// to rounding (an engine's firing order on a rigid crank) is none. Torques per (rad/s)² count
/// at 100 rad/s.
std::vector<double> ExcitedOrders(const Network& net);

/// Why no order response of these orders is computed ("" if it is): for a linear network, an
/// order no torque excites (its response would be 0: asked for, a mistake); with coupling laws,
/// one that is not a whole multiple of the forcing's base order (the orbit's superharmonics
/// are). For the callers' messages.
std::string WhyNoOrderResponse(const Network& net, const std::vector<double>& orders);

}  // namespace torsion
