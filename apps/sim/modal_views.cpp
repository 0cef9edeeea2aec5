#include "modal_views.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "torsion/campbell.hpp"
#include "torsion/modes.hpp"
#include "torsion/order_response.hpp"

namespace torsion::app {
namespace {

// `value` as the table prints it with 4 decimals, without the sign of a value that rounds to
// zero (a damping ratio of −1e-17 reads 0.0000, not −0.0000).
double TableValue(double value) { return std::abs(value) < 5e-5 ? 0.0 : value; }

// "J_veh 62%, J_w 30%": the shares of at least 5%, largest first.
std::string Shares(const std::vector<std::string>& names, const std::vector<double>& shares) {
  std::vector<std::size_t> order(names.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return shares[a] > shares[b]; });
  std::ostringstream out;
  for (std::size_t i : order) {
    if (shares[i] < 0.05) break;
    out << (out.tellp() > 0 ? ", " : "") << names[i] << " " << std::fixed << std::setprecision(0)
        << 100 * shares[i] << "%";
  }
  return out.str();
}

// "12.3" or, when pendulums make it change with the speed, "12.3–15.8".
std::string FrequencyRange(const Campbell& campbell, std::size_t mode) {
  const auto& f = campbell.frequencies_hz[mode];
  auto rounded = [](double v) { return FormatNumber(std::round(v * 100) / 100); };
  const auto [low, high] = std::minmax_element(f.begin(), f.end());
  return *high - *low > 0.005 ? rounded(*low) + "–" + rounded(*high) : rounded(f[0]);
}

}  // namespace

std::vector<double> ParseOrders(const std::string& text, const Network& net) {
  std::vector<double> orders;
  auto number = [&](const std::string& s) {
    try {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size() && std::isfinite(v) && v > 0) return v;
    } catch (const std::exception&) {
    }
    throw UsageError("--orders",
                     "'" + s + "' is not a positive order: give a list (2,4,6) or FROM:TO:STEP");
  };
  if (text.empty()) {
    orders = ExcitedOrders(net);
  } else if (text.find(':') != std::string::npos) {
    std::vector<double> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ':');) parts.push_back(number(part));
    if (parts.size() != 3 || parts[1] < parts[0] || (parts[1] - parts[0]) / parts[2] > 1000)
      throw ModelError(
          SourceMark{}, "--orders",
          "expected FROM:TO:STEP with FROM ≤ TO and at most 1000 steps, found '" + text + "'");
    const int steps = static_cast<int>(std::floor((parts[1] - parts[0]) / parts[2] + 1e-9));
    for (int k = 0; k <= steps; ++k) orders.push_back(parts[0] + k * parts[2]);
  } else {
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ',');) orders.push_back(number(part));
  }
  if (orders.empty())
    throw UsageError("--orders",
                     "the model has no harmonic torque: give the engine orders to draw");
  return orders;
}

namespace {

// A damped frequency above its undamped one in the digits the table prints.
bool AboveUndamped(const Mode& m) {
  return std::round(m.damped_frequency_hz * 1e3) > std::round(m.frequency_hz * 1e3);
}

// The names of the couplings with laws, in the order of Network::laws.
std::vector<std::string> LawNames(const Model& model) {
  std::vector<std::string> names;
  for (const auto& c : model.spec().couplings)
    if (c.HasLaw()) names.push_back(c.name);
  return names;
}

// Where the laws were linearized, and on which slope each sits: "(linearized at the operating
// point …: ps 38000 N·m/rad at 0.1587 rad, g 100000 N·m/rad at 0.0045 rad; friction left out)".
std::string LinearizationNote(const Model& model, const LawSlopes& slopes, Linearization at) {
  const std::vector<std::string> names = LawNames(model);
  std::ostringstream note;  // six digits: a slope and a twist as a reader compares them
  note.precision(6);
  note << (at == Linearization::kOperatingPoint
               ? "(linearized at the operating point, the static state under the mean torque"
               : "(linearized with every law at its first contact slope, gaps closed")
       << ": ";
  for (std::size_t l = 0; l < names.size(); ++l) {
    note << (l ? ", " : "") << names[l] << " " << slopes.stiffness[l] << " N·m/rad";
    if (at == Linearization::kOperatingPoint)
      note << " at " << slopes.twist[l] << " rad"
           << (slopes.in_gap[l] ? " (in its gap: its first contact slope)" : "");
  }
  note << "; friction left out"
       << (at == Linearization::kOperatingPoint
               ? "; --linearize first-stage for every law at its first slope)"
               : ")");
  return note.str();
}

}  // namespace

int Modes(const Analysis& setup, double speed_rpm, Linearization at, bool json) {
  // A model with coupling laws: the modes of its linearization about the operating point (or
  // first contact); with centrifugal pendulums, at one engine speed.
  const Network nonlinear = setup.model->Assemble(setup.parameters.data(), {}).AtSpeed(speed_rpm);
  const LawSlopes slopes = nonlinear.Slopes(at);
  const Network net = nonlinear.Linearized(slopes);
  const auto modes = ComputeModes(net, net.rigid_modes);
  if (!json && !nonlinear.laws.empty())
    std::cout << LinearizationNote(*setup.model, slopes, at) << "\n";
  if (!json && setup.model->has_pendulums())
    std::cout << "(at " << FormatNumber(speed_rpm)
              << " rpm: the centrifugal pendulums make the modes depend on the speed)\n";
  const auto& dofs = setup.model->dof_names();
  if (json) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& m : modes) {
      nlohmann::ordered_json mode;
      mode["frequency_hz"] = m.frequency_hz;
      mode["damped_frequency_hz"] = m.damped_frequency_hz;
      mode["damping_ratio"] = m.damping_ratio;
      mode["overdamped"] = m.overdamped;
      mode["rigid_body"] = m.rigid_body;
      nlohmann::ordered_json shape;
      for (std::size_t i = 0; i < dofs.size(); ++i) shape[dofs[i]] = m.shape(i);
      mode["shape"] = shape;
      list.push_back(mode);
    }
    nlohmann::ordered_json doc{{"model", setup.model->name()}};
    if (setup.model->has_pendulums()) doc["speed_rpm"] = speed_rpm;
    if (!nonlinear.laws.empty()) {
      doc["linearized_at"] =
          at == Linearization::kOperatingPoint ? "operating-point" : "first-stage";
      nlohmann::ordered_json laws;
      const std::vector<std::string> names = LawNames(*setup.model);
      for (std::size_t l = 0; l < names.size(); ++l) {
        laws[names[l]] = {{"stiffness", slopes.stiffness[l]}, {"damping", slopes.damping[l]}};
        if (at == Linearization::kOperatingPoint) {
          laws[names[l]]["twist"] = slopes.twist[l];
          laws[names[l]]["in_gap"] = static_cast<bool>(slopes.in_gap[l]);
        }
      }
      doc["laws"] = laws;
    }
    doc["modes"] = list;
    std::cout << doc.dump(2) << "\n";
    return 0;
  }
  // Each line formats its numbers in its own stream: no precision or fixed flag leaks on.
  std::ostringstream header;
  header << "mode  f_n [Hz]   f_d [Hz]   zeta     shape (";
  for (const auto& d : dofs) header << d << " ";
  std::cout << header.str() << ")\n";
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const auto& m = modes[k];
    std::ostringstream line;
    line << std::setw(4) << k + 1 << std::fixed << std::setprecision(3) << std::setw(10)
         << m.frequency_hz << " " << std::setw(10) << m.damped_frequency_hz << " " << std::setw(8)
         << std::setprecision(4) << TableValue(m.damping_ratio) << "  ";
    for (std::size_t i = 0; i < dofs.size(); ++i)
      line << std::setw(8) << TableValue(m.shape(i)) << " ";
    if (m.overdamped) line << " (overdamped)";
    if (m.rigid_body) line << " (rigid body)";
    if (AboveUndamped(m)) line << " (f_d > f_n: see below)";
    std::cout << line.str() << "\n";
  }
  if (std::any_of(modes.begin(), modes.end(), AboveUndamped))
    std::cout << "(f_d > f_n: the damping is not proportional to M and K, so the damped modes mix "
                 "the undamped ones and a damped frequency may lie above its undamped one)\n";
  // Engine-order crossings: where order·speed meets a natural frequency (with pendulums, the
  // frequencies hold at this speed only: --campbell follows them).
  if (setup.model->has_pendulums()) return 0;
  for (const auto& h : net.harmonics)
    for (std::size_t k = 0; k < modes.size(); ++k) {
      if (modes[k].rigid_body) continue;
      std::ostringstream line;
      line << "order " << FormatNumber(h.order) << " meets mode " << k + 1 << " at " << std::fixed
           << std::setprecision(0) << modes[k].frequency_hz * 60.0 / h.order << " rpm";
      std::cout << line.str() << "\n";
    }
  return 0;
}

namespace {

// A Campbell diagram as the views write it: the diagram, each mode's and each crossing's
// energy shares, and the names of the places energy lives.
struct CampbellView {
  const Analysis& setup;
  const Model& model;
  std::vector<double> orders;
  Campbell campbell;
  // With pendulums the table of modes is at the first speed, each crossing's shares at its own.
  std::vector<ModeEnergy> energy, crossing_energy;
  // Where strain energy lives: the couplings, and the pendulums' centrifugal stiffness.
  std::vector<std::string> springs;
  std::string label, base, cross;  // the scenario, the two CSV files' base names
  Linearization at;
  LawSlopes slopes;  // the laws' slopes at the first speed, those of the table of modes
};

CampbellView MakeCampbellView(const Analysis& setup, const std::string& orders_text,
                              Linearization at) {
  const Model& model = *setup.model;
  const Network net = model.Assemble(setup.parameters.data(), {});
  CampbellView v{setup, model, ParseOrders(orders_text, net), {}, {}, {}, {}, {}, {}, {}, at, {}};
  v.campbell = ComputeCampbell(net, setup.speeds.Speeds(), v.orders, at);
  v.slopes = net.AtSpeed(setup.speeds.from_rpm).Slopes(at);
  for (const auto& m : v.campbell.modes) {
    v.energy.push_back(
        ModalEnergy(model, setup.parameters.data(), m.shape, setup.speeds.from_rpm, &v.slopes));
    // A rigid-body mode strains no spring: what the shares would spread is rounding.
    if (m.rigid_body) std::fill(v.energy.back().strain.begin(), v.energy.back().strain.end(), 0.0);
  }
  // A crossing's shares at its own speed: the slopes move with it only where the mean does.
  for (const auto& x : v.campbell.crossings) {
    const LawSlopes slopes =
        net.SpeedDependent() ? net.AtSpeed(x.shape_speed_rpm).Slopes(at) : v.slopes;
    v.crossing_energy.push_back(
        ModalEnergy(model, setup.parameters.data(), x.shape, x.shape_speed_rpm, &slopes));
  }
  for (const auto& c : model.spec().couplings) v.springs.push_back(c.name);
  for (const auto& p : model.spec().pendulums) v.springs.push_back(p.name);
  v.label = ScenarioLabel(setup.scenario);
  v.base = "campbell_" + v.label;
  v.cross = "campbell_crossings_" + v.label;
  return v;
}

// campbell_<scenario>.csv (every line against speed) and campbell_crossings_<scenario>.csv
// (the resonances and their energy shares).
void WriteCampbellTables(const CampbellView& v, const std::string& dir) {
  const Campbell& campbell = v.campbell;
  const std::vector<double>& orders = v.orders;
  const auto& modes = campbell.modes;
  const auto& nodes = v.model.dof_names();
  std::ostringstream lines, points;
  lines << "speed_rpm";
  for (std::size_t k = 0; k < modes.size(); ++k) lines << ",mode_" << k + 1 << "_Hz";
  for (double q : orders) lines << ",order_" << FormatNumber(q) << "_Hz";
  lines << "\n";
  for (std::size_t s = 0; s < campbell.speeds_rpm.size(); ++s) {
    lines << FormatNumber(campbell.speeds_rpm[s]);
    for (const auto& f : campbell.frequencies_hz) lines << "," << FormatNumber(f[s]);
    for (double q : orders) lines << "," << FormatNumber(q * campbell.speeds_rpm[s] / 60.0);
    lines << "\n";
  }
  points << "order,mode,speed_rpm,frequency_hz";
  for (const auto& n : nodes) points << ",kinetic_" << n;
  for (const auto& c : v.springs) points << ",strain_" << c;
  points << "\n";
  for (std::size_t i = 0; i < campbell.crossings.size(); ++i) {
    const auto& x = campbell.crossings[i];
    points << FormatNumber(x.order) << "," << x.mode + 1 << "," << FormatNumber(x.speed_rpm) << ","
           << FormatNumber(x.frequency_hz);
    for (double e : v.crossing_energy[i].kinetic) points << "," << FormatNumber(e);
    for (double e : v.crossing_energy[i].strain) points << "," << FormatNumber(e);
    points << "\n";
  }
  WriteFileAtomic(dir + "/" + v.base + ".csv", lines.str());
  WriteFileAtomic(dir + "/" + v.cross + ".csv", points.str());
}

void PlotCampbell(const CampbellView& v, const std::string& dir) {
  const Analysis& setup = v.setup;
  const Campbell& campbell = v.campbell;
  const std::vector<double>& orders = v.orders;
  const auto& modes = campbell.modes;
  const std::string &base = v.base, &cross = v.cross, &label = v.label;
  // Orders as grey dashed rays, crossings as labelled points.
  // The frequency axis spans the elastic modes and the order lines; logarithmic when they span
  // more than a decade and a half (a driveline: shuffle below 1 Hz, input shaft near 300 Hz).
  double low = 0.0, high = 0.0;
  for (std::size_t k = 0; k < modes.size(); ++k)
    if (!modes[k].rigid_body)
      for (double f : campbell.frequencies_hz[k]) {
        low = low > 0 ? std::min(low, f) : f;
        high = std::max(high, f);
      }
  for (double q : orders) {
    low = low > 0 ? std::min(low, q * setup.speeds.from_rpm / 60.0)
                  : q * setup.speeds.from_rpm / 60.0;
    high = std::max(high, q * setup.speeds.to_rpm / 60.0);
  }
  const bool log = low > 0 && high / low > 30;
  const double ymin = log ? 0.7 * low : 0.0, ymax = log ? 1.4 * high : 1.15 * high;
  std::ostringstream plot;
  plot << "set title '" << v.model.name() << ": Campbell diagram (scenario " << label
       << ")' noenhanced\n"
       << "set xlabel 'engine speed [rpm]'\nset ylabel 'frequency [Hz]'\n"
       << "set xrange [" << setup.speeds.from_rpm << ":" << setup.speeds.to_rpm << "]\n"
       << (log ? "set logscale y\n" : "") << "set yrange [" << ymin << ":" << ymax << "]\n";
  // Each order line named where it leaves the plot (the right edge or the top).
  for (double q : orders) {
    const double y = q * setup.speeds.to_rpm / 60.0;
    const double x = y <= ymax ? setup.speeds.to_rpm : ymax * 60.0 / q;
    plot << "set label '" << FormatNumber(q) << "×' at " << x << "," << std::min(y, ymax)
         << (y <= ymax ? " left offset 0.3,0" : " center offset 0,0.6") << " tc rgb '#606060'\n";
  }
  // Elastic modes as solid lines (a rigid-body mode, at 0 Hz, is listed on stdout only).
  plot << "plot ";
  bool first = true;
  for (std::size_t k = 0; k < modes.size(); ++k) {
    if (modes[k].rigid_body) continue;
    plot << (first ? "" : ", ") << "'" << base << ".csv' using 1:" << k + 2
         << " skip 1 with lines lw 2 title 'mode " << k + 1 << " (" << FrequencyRange(campbell, k)
         << " Hz)'";
    first = false;
  }
  for (std::size_t q = 0; q < orders.size(); ++q)  // there is at least one order
    plot << (first && q == 0 ? "" : ", ") << "'" << base << ".csv' using 1:" << modes.size() + q + 2
         << " skip 1 with lines dt " << 2 + q % 4 << " lc rgb '#808080' title 'order "
         << FormatNumber(orders[q]) << "'";
  if (!campbell.crossings.empty())
    plot << ", '" << cross << ".csv' using 3:4 skip 1 with points pt 7 ps 1.3 lc rgb '#b03060'"
         << " title 'resonances', '" << cross
         << ".csv' using 3:4:(sprintf('mode %d, order %g', $2, $1))"
         << " skip 1 with labels offset 0.8,0.8 left font ',8' notitle";
  plot << "\n";
  RenderPlot(dir, base, plot.str());
}

nlohmann::ordered_json CampbellJson(const CampbellView& v) {
  const Campbell& campbell = v.campbell;
  const auto& modes = campbell.modes;
  const auto& nodes = v.model.dof_names();
  nlohmann::ordered_json doc, list = nlohmann::ordered_json::array(),
                              crossings = nlohmann::ordered_json::array();
  doc["model"] = v.model.name();
  doc["scenario"] = v.setup.scenario;
  doc["speeds_rpm"] = {v.setup.speeds.from_rpm, v.setup.speeds.to_rpm};
  doc["speed_dependent"] = campbell.speed_dependent;
  doc["orders"] = v.orders;
  for (std::size_t k = 0; k < modes.size(); ++k) {
    nlohmann::ordered_json m, kinetic, strain;
    m["mode"] = k + 1;
    m["frequency_hz"] = modes[k].frequency_hz;
    m["rigid_body"] = modes[k].rigid_body;
    for (std::size_t i = 0; i < nodes.size(); ++i) kinetic[nodes[i]] = v.energy[k].kinetic[i];
    for (std::size_t c = 0; c < v.springs.size(); ++c) strain[v.springs[c]] = v.energy[k].strain[c];
    m["kinetic_energy"] = kinetic;
    m["strain_energy"] = strain;
    list.push_back(m);
  }
  for (const auto& x : campbell.crossings)
    crossings.push_back({{"order", x.order},
                         {"mode", x.mode + 1},
                         {"speed_rpm", x.speed_rpm},
                         {"frequency_hz", x.frequency_hz}});
  doc["modes"] = list;
  doc["crossings"] = crossings;
  return doc;
}

void PrintCampbell(const CampbellView& v) {
  const Analysis& setup = v.setup;
  const Campbell& campbell = v.campbell;
  const auto& modes = campbell.modes;
  const auto& nodes = v.model.dof_names();
  std::cout << v.model.name() << ": Campbell diagram, scenario " << v.label << ", "
            << setup.speeds.from_rpm << "–" << setup.speeds.to_rpm << " rpm\n";
  if (campbell.speed_dependent)
    std::cout << "(the modes change with the speed; listed at " << setup.speeds.from_rpm
              << " rpm, each crossing's shares at its own speed)\n";
  if (!v.slopes.stiffness.empty()) std::cout << LinearizationNote(v.model, v.slopes, v.at) << "\n";
  for (std::size_t k = 0; k < modes.size(); ++k) {
    std::ostringstream line;
    line << "mode " << std::setw(2) << k + 1 << std::fixed << std::setprecision(3) << std::setw(10)
         << modes[k].frequency_hz << " Hz  ";
    if (modes[k].rigid_body)
      line << "(rigid body)";
    else
      line << "kinetic: " << Shares(nodes, v.energy[k].kinetic)
           << "; strain: " << Shares(v.springs, v.energy[k].strain);
    std::cout << line.str() << "\n";
  }
  for (const auto& x : campbell.crossings) {
    std::ostringstream line;
    line << "order " << FormatNumber(x.order) << " meets mode " << x.mode + 1 << " (" << std::fixed
         << std::setprecision(2) << x.frequency_hz << " Hz) at " << std::setprecision(0)
         << x.speed_rpm << " rpm";
    std::cout << line.str() << "\n";
  }
  if (campbell.crossings.empty()) std::cout << "no crossing inside the speed range\n";
}

}  // namespace

int CampbellDiagram(const Analysis& setup, const std::string& orders_text, Linearization at,
                    bool json, const std::string& out) {
  const CampbellView view = MakeCampbellView(setup, orders_text, at);
  const std::string dir = out.empty() ? ResultsDir(*setup.model) : out;
  WriteCampbellTables(view, dir);
  PlotCampbell(view, dir);
  if (json)
    std::cout << CampbellJson(view).dump(2) << "\n";
  else
    PrintCampbell(view);
  std::cerr << "wrote " << dir << "/" << view.base << ".csv, " << view.cross << ".csv and "
            << view.base << ".png\n";
  return 0;
}

}  // namespace torsion::app
