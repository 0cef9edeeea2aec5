// Order responses: per engine speed, the steady-state amplitude and phase of each engine order in
// each output — what order tracking of a measured speed or torque gives on a test bench, and what
// a model is fitted to (torsion-sim --sweep --orders writes them as orders.csv). For a linear
// network, exact: the harmonic response (K − (qΩ)²M + iqΩC)⁻¹·F_q of order q's torques.
#pragma once

#include <string>
#include <vector>

#include "torsion/network.hpp"

namespace torsion {

struct OrderResponse {
  std::vector<double> speeds_rpm, orders;
  // [output][order][speed]: the output's order-q part is amplitude·sin(q·φ_e + phase), φ_e the
  // engine angle — the convention of the model file's harmonics. Orders no torque excites are 0.
  std::vector<std::vector<std::vector<double>>> amplitude, phase;
};

// Throws std::invalid_argument for a network with coupling laws (their orbits' Fourier
// coefficients are not computed here) or one the steady state cannot solve at some speed.
OrderResponse ComputeOrderResponse(const Network& net, const std::vector<double>& speeds_rpm,
                                   const std::vector<double>& orders);

// The orders some harmonic torque of `net` excites, ascending.
std::vector<double> ExcitedOrders(const Network& net);

// Why no order response of these orders is computed ("" if it is): coupling laws, or an order
// no torque excites (its response would be 0: asked for, a mistake). For the callers' messages.
std::string WhyNoOrderResponse(const Network& net, const std::vector<double>& orders);

}  // namespace torsion
