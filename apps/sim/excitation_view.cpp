#include "excitation_view.hpp"

#include <cmath>
#include <complex>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "plots.hpp"

namespace torsion::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The model file's convention: amplitude·sin(qφ + phase) = Re(T·e^{iqφ}).
std::pair<double, double> AmplitudePhase(std::complex<double> t) {
  return {std::abs(t), std::arg(std::complex<double>(0.0, 1.0) * t)};
}

}  // namespace

int ExcitationView(const Analysis& setup, std::optional<double> rpm, const std::string& dir) {
  const Model& model = *setup.model;
  const std::vector<Model::EngineExcitation> engines =
      model.EngineExcitations(setup.parameters.data());
  if (engines.empty())
    throw UsageError("--excitation", "'" + model.name() +
                                         "' has no engines (the excitation of its `torques:` is "
                                         "what the file says)");
  const double speed = rpm.value_or(setup.speeds.from_rpm), omega = AngularSpeed(speed);
  const std::string label = ScenarioLabel(setup.scenario);
  std::ostringstream csv, cycle_csv;
  csv << "order,source,amplitude,phase\n";
  cycle_csv << "crank_deg,engine,gas,inertia,total\n";
  const bool several = engines.size() > 1;
  for (const Model::EngineExcitation& e : engines) {
    const std::string prefix = several ? e.name + ":" : "";
    const std::size_t cylinders = e.sources.size();
    double mean = e.one.gas_mean * static_cast<double>(cylinders);
    std::cout << "engine " << e.name << ": " << cylinders << " cylinders, " << ToString(e.cycle)
              << ", bore " << FormatNumber(e.crank.bore) << " m, stroke "
              << FormatNumber(e.crank.stroke) << " m, conrod " << FormatNumber(e.crank.conrod)
              << " m (r/l " << std::setprecision(4) << e.crank.radius() / e.crank.conrod
              << std::setprecision(6) << "), load " << FormatNumber(e.load) << "\n  mean torque "
              << FormatNumber(mean) << " N·m; reciprocating mass " << FormatNumber(e.mass)
              << " kg per cylinder, adding " << FormatNumber(e.added_inertia)
              << " kg·m² per cylinder to its throw (its varying part is left out); at "
              << FormatNumber(speed)
              << " rpm\n  order   one cylinder [N·m]   sum [N·m]   sum/one\n";
    for (std::size_t q = 0; q < e.one.orders.size(); ++q) {
      const double order = e.one.orders[q];
      const std::complex<double> one = e.one.gas[q] + omega * omega * e.one.inertia[q];
      std::complex<double> sum = 0.0;
      for (std::size_t c = 0; c < cylinders; ++c) {
        const std::complex<double> t = one * std::polar(1.0, -order * e.firing[c]);
        sum += t;
        const auto [amplitude, phase] = AmplitudePhase(t);
        csv << FormatNumber(order) << "," << prefix << e.sources[c] << ","
            << FormatNumber(amplitude) << "," << FormatNumber(phase) << "\n";
      }
      const auto [amplitude, phase] = AmplitudePhase(sum);
      csv << FormatNumber(order) << "," << prefix << "sum," << FormatNumber(amplitude) << ","
          << FormatNumber(phase) << "\n";
      std::cout << std::setw(7) << order << std::setw(21) << std::abs(one) << std::setw(12)
                << amplitude << std::setw(10) << std::setprecision(3) << amplitude / std::abs(one)
                << std::setprecision(6) << "\n";
    }
    // One cylinder over its cycle, every 1° (4 of the cycle's samples).
    const double cycle = CycleAngle(e.cycle);
    for (int k = 0; k < kCycleSamples; k += kCycleSamples / (cycle == 4 * kPi ? 720 : 360)) {
      const double theta = cycle * k / kCycleSamples, lever = e.crank.Lever(theta);
      // Tabled tangential harmonics: the cycle is their sum.
      double gas = e.one.gas_mean;
      if (e.pressure_pa.empty()) {
        for (std::size_t q = 0; q < e.one.orders.size(); ++q)
          gas += (e.one.gas[q] * std::polar(1.0, e.one.orders[q] * theta)).real();
      } else {
        gas = e.pressure_pa[k] * e.crank.area() * lever;
      }
      const double inertia = e.mass * e.crank.AccelerationPerOmega2(theta) * lever * omega * omega;
      cycle_csv << FormatNumber(theta * 180 / kPi) << "," << e.name << "," << FormatNumber(gas)
                << "," << FormatNumber(inertia) << "," << FormatNumber(gas + inertia) << "\n";
    }
  }
  WriteFileAtomic(dir + "/excitation.csv", csv.str());
  WriteFileAtomic(dir + "/excitation_cycle.csv", cycle_csv.str());
  std::ostringstream bars;
  bars << "set title '" << model.name() << ": engine excitation per order at "
       << FormatNumber(speed) << " rpm (" << label << ")' noenhanced\nset xlabel 'engine order'\n"
       << "set ylabel 'torque amplitude [N·m]'\nset datafile separator ','\nset style fill solid "
          "0.8\nset boxwidth 0.2\nset xtics 1\nset key top right\nplot 'excitation.csv' using "
          "($1 - 0.1):(strcol(2) eq '"
       << (several ? engines[0].name + ":" : "") << "sum' ? $3 : 1/0) skip 1 with boxes "
       << CurveColour(0)
       << " title 'all cylinders (phase-summed)', '' using ($1 + 0.1):(strcol(2) eq '"
       << (several ? engines[0].name + ":" : "") << engines[0].sources[0]
       << "' ? $3 : 1/0) skip 1 with boxes " << CurveColour(1) << " title 'one cylinder'\n";
  RenderPlot(dir, "excitation_orders", bars.str());
  std::ostringstream cycle_plot;
  cycle_plot
      << "set title '" << model.name() << ": one cylinder over its cycle at " << FormatNumber(speed)
      << " rpm (" << label << ")' noenhanced\n"
      << "set xlabel 'crank angle from firing TDC [°]'\nset ylabel 'torque [N·m]'\n"
      << "set datafile separator ','\nset xrange [0:" << (CycleAngle(engines[0].cycle) * 180 / kPi)
      << "]\nset xtics 90\nset xzeroaxis\nplot 'excitation_cycle.csv' using 1:(strcol(2) eq '"
      << engines[0].name << "' ? $3 : 1/0) skip 1 with lines lw 2 " << CurveColour(0)
      << " title 'gas', '' using 1:(strcol(2) eq '" << engines[0].name
      << "' ? $4 : 1/0) skip 1 with lines lw 2 " << CurveColour(1)
      << " title 'oscillating mass', '' using 1:(strcol(2) eq '" << engines[0].name
      << "' ? $5 : 1/0) skip 1 with lines lw 1 " << CurveColour(7) << " title 'total'\n";
  RenderPlot(dir, "excitation_cycle", cycle_plot.str());
  std::cerr << "wrote " << dir << "/excitation.csv, excitation_cycle.csv and their plots\n";
  return 0;
}

}  // namespace torsion::app
