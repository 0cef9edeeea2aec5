#include "torsion/order_response.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <set>
#include <stdexcept>

#include "torsion/error.hpp"
#include "torsion/steady_state.hpp"

namespace torsion {
namespace {

// Re(Y·e^{iqΩt}) = |Y|·sin(qΩt + arg(iY)): the model file's convention.
void Write(OrderResponse& r, int output, std::size_t order, std::size_t speed,
           std::complex<double> y) {
  r.amplitude[output][order][speed] = std::abs(y);
  r.phase[output][order][speed] = std::arg(std::complex<double>(0.0, 1.0) * y);
}

std::invalid_argument Unsolved(double speed_rpm) {
  return std::invalid_argument("the steady state cannot be solved at " + ShortestText(speed_rpm) +
                               " rpm");
}

void LinearResponse(const Network& net, OrderResponse& r) {
  const int outputs = static_cast<int>(net.outputs.size());
  SteadyStateSolver solver;
  std::vector<SignalStats> stats(outputs);
  for (std::size_t i = 0; i < r.speeds_rpm.size(); ++i) {
    const Network at = net.AtSpeed(r.speeds_rpm[i]);  // pendulums and tabled orders at this speed
    if (!solver.Prepare(at)) throw Unsolved(r.speeds_rpm[i]);
    solver.Compute(r.speeds_rpm[i], stats.data());
    for (std::size_t q = 0; q < r.orders.size(); ++q)
      for (int o = 0; o < outputs; ++o) {
        // The torques of one order on several nodes (an engine's throws) add as phasors.
        std::complex<double> y = 0.0;
        for (std::size_t h = 0; h < at.harmonics.size(); ++h)
          if (at.harmonics[h].order == r.orders[q]) y += solver.amplitude(o, static_cast<int>(h));
        Write(r, o, q, i, y);
      }
  }
}

void OrbitResponse(const Network& net, double tolerance, OrderResponse& r) {
  const int outputs = static_cast<int>(net.outputs.size());
  PeriodicOrbitSolver solver(tolerance);
  std::vector<SignalStats> stats(outputs * r.speeds_rpm.size());
  // A speed-dependent network is a network per speed: no continuation between them.
  const bool per_speed = net.SpeedDependent();
  const std::size_t runs = per_speed ? r.speeds_rpm.size() : 1;
  for (std::size_t run = 0; run < runs; ++run) {
    const Network at = per_speed ? net.AtSpeed(r.speeds_rpm[run]) : Network{};
    const std::vector<double> speeds =
        per_speed ? std::vector<double>{r.speeds_rpm[run]} : r.speeds_rpm;
    if (!solver.Prepare(per_speed ? at : net)) throw Unsolved(speeds.front());
    solver.SetOrders(r.orders);
    solver.ComputeGrid(speeds, stats.data());
    for (std::size_t k = 0; k < speeds.size(); ++k) {
      const std::size_t i = run + k;
      r.orbits.push_back((*solver.speed_statuses())[k]);
      const Eigen::MatrixXcd& parts = solver.order_parts()[k];
      if (!parts.allFinite()) throw Unsolved(r.speeds_rpm[i]);
      for (std::size_t q = 0; q < r.orders.size(); ++q)
        for (int o = 0; o < outputs; ++o) Write(r, o, q, i, parts(o, static_cast<Eigen::Index>(q)));
    }
  }
}

}  // namespace

Network WithOrders(const Network& net, const std::vector<double>& orders) {
  Network with = net;
  for (double q : orders)
    if (std::none_of(with.harmonics.begin(), with.harmonics.end(),
                     [&](const Network::Harmonic& h) { return h.order == q; }))
      with.harmonics.push_back({q, Eigen::VectorXcd::Zero(net.dofs()), {}});
  return with;
}

std::vector<double> ExcitedOrders(const Network& net) {
  // An order whose torques cancel (the cylinders of a rigid crank, summed in their firing
  // order: orders 0.5, 1, 1.5 of a four-cylinder) leaves rounding behind, not an excitation.
  auto size = [](const Network::Harmonic& h) {
    double s = h.torque.cwiseAbs().maxCoeff();
    if (h.torque_speed.size() > 0) s = std::max(s, 1e4 * h.torque_speed.cwiseAbs().maxCoeff());
    return s;
  };
  double largest = 0.0;
  for (const auto& h : net.harmonics) largest = std::max(largest, size(h));
  std::set<double> orders;
  for (const auto& h : net.harmonics)
    if (size(h) > 1e-9 * largest) orders.insert(h.order);
  return {orders.begin(), orders.end()};
}

std::string WhyNoOrderResponse(const Network& net, const std::vector<double>& orders) {
  const std::vector<double> excited = ExcitedOrders(net);
  // A nonlinear orbit has a part at every whole multiple of the forcing's base order g/d.
  const auto [g, d] = net.BaseOrder();
  for (double q : orders) {
    if (std::find(excited.begin(), excited.end(), q) != excited.end()) continue;
    if (!net.IsLinear()) {
      const double multiple = g == 0 ? 0.0 : q * static_cast<double>(d) / static_cast<double>(g);
      if (multiple >= 0.5 && std::abs(multiple - std::round(multiple)) <= 1e-9 * multiple) continue;
      return "order " + ShortestText(q) + " is not a whole multiple of the forcing's base order " +
             ShortestText(static_cast<double>(g) / static_cast<double>(d)) +
             ": a periodic orbit has no part at it";
    }
    std::string list;
    for (double e : excited) list += (list.empty() ? "" : ", ") + ShortestText(e);
    return "no torque of the model excites order " + ShortestText(q) + " (its orders: " + list +
           ")";
  }
  return "";
}

OrderResponse ComputeOrderResponse(const Network& net, const std::vector<double>& speeds_rpm,
                                   const std::vector<double>& orders, double integrator_tolerance) {
  OrderResponse r{speeds_rpm, orders, {}, {}, {}};
  const std::vector<std::vector<double>> zeros(orders.size(),
                                               std::vector<double>(speeds_rpm.size(), 0.0));
  r.amplitude.assign(net.outputs.size(), zeros);
  r.phase.assign(net.outputs.size(), zeros);
  if (net.IsLinear()) {
    LinearResponse(net, r);
    return r;
  }
  // An order no torque excites: a superharmonic of the orbit.
  OrbitResponse(WithOrders(net, orders), integrator_tolerance, r);
  return r;
}

}  // namespace torsion
