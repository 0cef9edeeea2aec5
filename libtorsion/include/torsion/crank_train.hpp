/// @file
/// The crank train of one cylinder and the torque it puts on its crank throw: the gas force
/// p·A and the piston's oscillating mass through the exact crank-slider kinematics, and the
/// harmonics of both over one working cycle (what an engine element excites; engine orders q:
/// the torque's part Re(T_q·e^{iqφ}), φ the crank angle from the cylinder's firing TDC).
///
/// Kinematics (r = stroke/2, l the conrod, λ = r/l): the conrod's angle β with sin β = λ·sin θ,
/// the piston at x = r·cos θ + l·cos β from the crank centre, and a force F pushing the piston
/// towards the crank turns it with F·r·sin(θ + β)/cos β. The oscillating mass m needs the force
/// m·ẍ, ẍ = ω²·x''(θ) at a constant speed ω: its torque is m·x''(θ)·ω²·r·sin(θ + β)/cos β, of
/// zero mean (order 2: −½·m·r²·ω²·sin 2θ to O(λ⁴)).
#pragma once

#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "torsion/enum_names.hpp"

namespace torsion {

/// One cylinder's crank-slider: bore, stroke, connecting rod.
struct CrankTrain {
  double bore = 0.0;    ///< cylinder bore [m]
  double stroke = 0.0;  ///< piston stroke [m]
  double conrod = 0.0;  ///< connecting-rod length, centre to centre [m]

  /// The crank radius r = stroke/2 [m].
  double radius() const { return 0.5 * stroke; }
  double area() const;  ///< the piston's [m²]
  /// Why these make no crank train ("" if they do): a value not finite or not positive, a
  /// conrod not longer than the crank radius.
  std::string Problem() const;
  /// r·sin(θ + β)/cos β [m]: the torque of a unit force on the piston at crank angle θ [rad].
  double Lever(double theta) const;
  /// x''(θ) [m/rad²]: the piston's acceleration per ω², away from the crank positive.
  double AccelerationPerOmega2(double theta) const;
};

/// An engine's working cycle: two revolutions (4-stroke) or one (2-stroke).
enum class EngineCycle { kFourStroke, kTwoStroke };

/// The cycles' names in model files: "4stroke", "2stroke".
template <>
struct EnumNames<EngineCycle> {
  /// each cycle with its name
  static constexpr std::pair<EngineCycle, const char*> kTable[] = {
      {EngineCycle::kFourStroke, "4stroke"}, {EngineCycle::kTwoStroke, "2stroke"}};
};

/// One working cycle in crank angle: 4π (two revolutions) or 2π.
double CycleAngle(EngineCycle cycle);
/// The engine orders a cycle has up to `max_order`: 0.5, 1, 1.5, … (4-stroke) or 1, 2, … .
std::vector<double> CycleOrders(EngineCycle cycle, double max_order);

/// One cylinder's torque as harmonics of the engine orders, from its firing TDC.
struct CylinderHarmonics {
  std::vector<double> orders;                 ///< the engine orders q of the harmonics
  double gas_mean = 0.0;                      ///< N·m: the cylinder's share of the mean torque
  std::vector<std::complex<double>> gas;      ///< T_q [N·m]
  std::vector<std::complex<double>> inertia;  ///< per ω² [N·m·s²]: the oscillating mass's
};

/// The samples the harmonics are taken from: kCycleSamples evenly spaced crank angles over one
/// cycle, from 0 (firing TDC).
constexpr int kCycleSamples = 2880;  ///< 0.25° for a 4-stroke cycle

/// From the pressure over the crankcase at kCycleSamples angles [Pa] (empty: no gas torque) and
/// the oscillating mass [kg], the discrete Fourier coefficients (an FFT) at `orders`.
CylinderHarmonics CylinderTorqueHarmonics(const CrankTrain& crank, EngineCycle cycle,
                                          const std::vector<double>& pressure_pa, double mass,
                                          const std::vector<double>& orders);

/// A pressure table [crank degrees from firing TDC, bar] spanning one cycle (first row at 0°,
/// last at the cycle's end, angles increasing) at kCycleSamples angles [Pa], linear between rows.
std::vector<double> SamplePressure(const std::vector<double>& degrees,
                                   const std::vector<double>& bar, EngineCycle cycle);

}  // namespace torsion
