#include "torsion/crank_train.hpp"

#include <cmath>
#include <unsupported/Eigen/FFT>

#include "torsion/error.hpp"

namespace torsion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPascalPerBar = 1e5;

}  // namespace

double CrankTrain::area() const { return 0.25 * kPi * bore * bore; }

std::string CrankTrain::Problem() const {
  for (const auto& [value, name] :
       {std::pair{bore, "bore"}, std::pair{stroke, "stroke"}, std::pair{conrod, "conrod"}})
    if (!(std::isfinite(value) && value > 0))
      return std::string(name) + " must be a positive length, found " + ShortestText(value);
  if (!(conrod > radius()))
    return "the conrod (" + ShortestText(conrod) + " m) must be longer than the crank radius (" +
           ShortestText(radius()) + " m, half the stroke)";
  return "";
}

double CrankTrain::Lever(double theta) const {
  const double s = radius() / conrod * std::sin(theta), c = std::sqrt(1.0 - s * s);
  // sin(θ + β)/cos β = sin θ + cos θ·tan β.
  return radius() * (std::sin(theta) + std::cos(theta) * s / c);
}

double CrankTrain::AccelerationPerOmega2(double theta) const {
  // x = r cos θ + l·√(1 − λ² sin² θ): x'' = −r cos θ − r λ (cos 2θ + λ² sin⁴ θ)/(1 − λ² sin²
  // θ)^{3/2}.
  const double r = radius(), lambda = r / conrod, s = std::sin(theta);
  const double u = 1.0 - lambda * lambda * s * s;
  return -r * std::cos(theta) -
         r * lambda * (std::cos(2 * theta) + lambda * lambda * s * s * s * s) / (u * std::sqrt(u));
}

double CycleAngle(EngineCycle cycle) {
  return cycle == EngineCycle::kFourStroke ? 4 * kPi : 2 * kPi;
}

std::vector<double> CycleOrders(EngineCycle cycle, double max_order) {
  const double step = cycle == EngineCycle::kFourStroke ? 0.5 : 1.0;
  std::vector<double> orders;
  for (int k = 1; k * step <= max_order * (1 + 1e-12); ++k) orders.push_back(k * step);
  return orders;
}

CylinderHarmonics CylinderTorqueHarmonics(const CrankTrain& crank, EngineCycle cycle,
                                          const std::vector<double>& pressure_pa, double mass,
                                          const std::vector<double>& orders) {
  const int n = kCycleSamples;
  const double cycle_angle = CycleAngle(cycle);
  std::vector<double> gas(n, 0.0), inertia(n, 0.0);
  // (Either part absent, its transform is skipped: a model's networks are made per design.)
  const bool has_gas = !pressure_pa.empty(), has_mass = mass != 0.0;
  for (int k = 0; k < n && (has_gas || has_mass); ++k) {
    const double theta = cycle_angle * k / n, lever = crank.Lever(theta);
    if (has_gas) gas[k] = pressure_pa[k] * crank.area() * lever;
    if (has_mass) inertia[k] = mass * crank.AccelerationPerOmega2(theta) * lever;
  }
  // The cycle's k-th harmonic is engine order q = k·2π/cycle: its coefficient (2/N)·Σ y e^{−ikφ}.
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> gas_spectrum(n / 2 + 1), inertia_spectrum(n / 2 + 1);
  if (has_gas) fft.fwd(gas_spectrum, gas);
  if (has_mass) fft.fwd(inertia_spectrum, inertia);
  CylinderHarmonics h;
  h.orders = orders;
  h.gas_mean = gas_spectrum[0].real() / n;
  for (double q : orders) {
    const int k = static_cast<int>(std::lround(q * cycle_angle / (2 * kPi)));
    h.gas.push_back(gas_spectrum[k] * (2.0 / n));
    h.inertia.push_back(inertia_spectrum[k] * (2.0 / n));
  }
  return h;
}

std::vector<double> SamplePressure(const std::vector<double>& degrees,
                                   const std::vector<double>& bar, EngineCycle cycle) {
  const double cycle_degrees = CycleAngle(cycle) * 180 / kPi;
  std::vector<double> out(kCycleSamples);
  std::size_t row = 0;
  for (int k = 0; k < kCycleSamples; ++k) {
    const double angle = cycle_degrees * k / kCycleSamples;
    while (row + 2 < degrees.size() && degrees[row + 1] <= angle) ++row;
    const double t = (angle - degrees[row]) / (degrees[row + 1] - degrees[row]);
    out[k] = kPascalPerBar * (bar[row] + t * (bar[row + 1] - bar[row]));
  }
  return out;
}

}  // namespace torsion
