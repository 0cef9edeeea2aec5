#include "order_response_view.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "modal_views.hpp"
#include "torsion/order_response.hpp"

namespace torsion::app {

void WriteOrderResponse(const Analysis& setup, const std::string& orders_text,
                        const std::string& dir) {
  const Model& model = *setup.model;
  std::vector<int> signals(model.signal_names().size());
  for (std::size_t s = 0; s < signals.size(); ++s) signals[s] = static_cast<int>(s);
  const Network net = model.Assemble(setup.parameters.data(), signals);
  const std::vector<double> orders = ParseOrders(orders_text, net);
  if (const std::string why = WhyNoOrderResponse(net, orders); !why.empty())
    throw UsageError("--orders", why);
  const OrderResponse r =
      ComputeOrderResponse(net, setup.speeds.Speeds(), orders, setup.solver.integrator_tolerance);
  // With coupling laws, the `orbit` of each speed as the sweep names it (periodic, subharmonic:K,
  // aperiodic): what the coefficients are of.
  const bool orbits = !r.orbits.empty();
  std::ostringstream csv;
  csv << "speed_rpm,signal,order,amplitude,phase" << (orbits ? ",orbit" : "") << "\n";
  // By signal, then order, then speed: each curve's rows together (the plot draws them so).
  for (std::size_t o = 0; o < net.outputs.size(); ++o)
    for (std::size_t q = 0; q < orders.size(); ++q)
      for (std::size_t i = 0; i < r.speeds_rpm.size(); ++i)
        csv << FormatNumber(r.speeds_rpm[i]) << "," << net.outputs[o].name << ","
            << FormatNumber(orders[q]) << "," << FormatNumber(r.amplitude[o][q][i]) << ","
            << FormatNumber(r.phase[o][q][i]) << (orbits ? "," + r.orbits[i].Name() : std::string())
            << "\n";
  WriteFileAtomic(dir + "/orders.csv", csv.str());
  // The coupling torques' orders against speed, one curve each (gnuplot picks the rows).
  // The log axis spans six decades below the largest amplitude: an order a linear stretch of
  // the orbit leaves at rounding (1e-15) would otherwise take most of the plot.
  double largest = 0.0;
  for (const auto& signal : r.amplitude)
    for (const auto& order : signal)
      for (double a : order) largest = std::max(largest, a);
  std::ostringstream plot;
  if (largest > 0) plot << "set yrange [" << 1e-6 * largest << ":*]\n";
  plot << "set title '" << model.name() << ": order responses"
       << (orbits ? " of the periodic orbits" : "") << " (" << ScenarioLabel(setup.scenario)
       << ")' noenhanced\nset xlabel 'engine speed [rpm]'\n"
       << "set ylabel 'amplitude of the order [N·m]'\nset logscale y\n"
       << "set datafile separator ','\nplot ";
  int line = 0;
  for (std::size_t o = 0; o < net.outputs.size(); ++o) {
    const std::string& name = net.outputs[o].name;
    if (name.size() < 7 || name.compare(name.size() - 7, 7, ".torque") != 0) continue;
    for (double q : orders)
      plot << (line ? ", " : "") << "'orders.csv' using 1:((strcol(2) eq '" << name
           << "' && $3 == " << FormatNumber(q) << ") ? $4 : 1/0) skip 1 with lines lw 2 "
           << CurveColour(line) << " title '" << name << " order " << FormatNumber(q)
           << "' noenhanced",
          ++line;
  }
  plot << "\n";
  if (line > 0) RenderPlot(dir, "orders", plot.str());
  std::cerr << "wrote " << dir << "/orders.csv" << (line > 0 ? " and orders.png" : "") << "\n";
}

}  // namespace torsion::app
