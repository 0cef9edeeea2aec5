#include "torsion/order_response.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <set>
#include <stdexcept>

#include "torsion/error.hpp"
#include "torsion/steady_state.hpp"

namespace torsion {

std::vector<double> ExcitedOrders(const Network& net) {
  std::set<double> orders;
  for (const auto& h : net.harmonics) orders.insert(h.order);
  return {orders.begin(), orders.end()};
}

std::string WhyNoOrderResponse(const Network& net, const std::vector<double>& orders) {
  if (!net.IsLinear())
    return "order responses of a model with coupling laws (the Fourier coefficients of its "
           "periodic orbits) are not computed yet: linear models only";
  const std::vector<double> excited = ExcitedOrders(net);
  for (double q : orders) {
    if (std::find(excited.begin(), excited.end(), q) != excited.end()) continue;
    std::string list;
    for (double e : excited) list += (list.empty() ? "" : ", ") + ShortestText(e);
    return "no torque of the model excites order " + ShortestText(q) + " (its orders: " + list +
           ")";
  }
  return "";
}

OrderResponse ComputeOrderResponse(const Network& net, const std::vector<double>& speeds_rpm,
                                   const std::vector<double>& orders) {
  if (!net.IsLinear())
    throw std::invalid_argument(
        "order responses of a network with coupling laws (the Fourier coefficients of its "
        "periodic orbits) are not computed yet: linear networks only");
  const int outputs = static_cast<int>(net.outputs.size());
  OrderResponse r{speeds_rpm, orders, {}, {}};
  const std::vector<std::vector<double>> zeros(orders.size(),
                                               std::vector<double>(speeds_rpm.size(), 0.0));
  r.amplitude.assign(outputs, zeros);
  r.phase.assign(outputs, zeros);
  SteadyStateSolver solver;
  std::vector<SignalStats> stats(outputs);
  for (std::size_t i = 0; i < speeds_rpm.size(); ++i) {
    const Network at = net.AtSpeed(speeds_rpm[i]);  // pendulums and tabled orders at this speed
    if (!solver.Prepare(at))
      throw std::invalid_argument("the steady state cannot be solved at " +
                                  ShortestText(speeds_rpm[i]) + " rpm");
    solver.Compute(speeds_rpm[i], stats.data());
    for (std::size_t q = 0; q < orders.size(); ++q)
      for (std::size_t h = 0; h < at.harmonics.size(); ++h) {
        if (at.harmonics[h].order != orders[q]) continue;
        for (int o = 0; o < outputs; ++o) {
          // Re(Y·e^{iqΩt}) = |Y|·sin(qΩt + arg(iY)).
          const std::complex<double> y = solver.amplitude(o, static_cast<int>(h));
          r.amplitude[o][q][i] = std::abs(y);
          r.phase[o][q][i] = std::arg(std::complex<double>(0.0, 1.0) * y);
        }
      }
  }
  return r;
}

}  // namespace torsion
