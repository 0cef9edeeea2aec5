// The crank train against independent computations: the gas torque against the crank-slider
// formula written out and against virtual work (the lever is −dx/dθ), the harmonics against a
// Gauss–Kronrod Fourier integral of a smooth pressure trace, and the oscillating mass's
// torque against its series in λ = r/l.
#include "torsion/crank_train.hpp"

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <iostream>

namespace torsion {
namespace {

constexpr double kPi = 3.14159265358979323846;
const CrankTrain kTruck{0.130, 0.160, 0.255};

// A smooth synthetic trace [Pa]: 1 bar plus a combustion peak of 150 bar 8° after firing TDC.
double Pressure(double theta) {
  const double from_peak = std::remainder(theta - 8 * kPi / 180, 4 * kPi);
  return 1e5 + 150e5 * std::exp(-std::pow(from_peak / 0.45, 2));
}

TEST(CrankTrain, GasTorqueIsTheCrankSliderFormula) {
  double worst = 0.0, worst_work = 0.0;
  const double r = kTruck.radius(), l = kTruck.conrod;
  for (int k = 0; k < 720; ++k) {
    const double theta = 4 * kPi * k / 720;
    const double beta = std::asin(r / l * std::sin(theta));
    const double force = Pressure(theta) * kPi * 0.130 * 0.130 / 4;
    const double formula = force * r * std::sin(theta + beta) / std::cos(beta);
    const double ours = force * kTruck.Lever(theta);
    worst = std::max(worst, std::abs(ours - formula) / (force * r));
    // Virtual work: a force F towards the crank does F·(−dx) on the piston, T·dθ on the crank.
    auto x = [&](double t) {
      return r * std::cos(t) + std::sqrt(l * l - r * r * std::pow(std::sin(t), 2));
    };
    const double h = 1e-5, dx = (x(theta + h) - x(theta - h)) / (2 * h);
    worst_work = std::max(worst_work, std::abs(kTruck.Lever(theta) + dx) / r);
    const double g = 1e-4, ddx = (x(theta + g) - 2 * x(theta) + x(theta - g)) / (g * g);
    EXPECT_NEAR(kTruck.AccelerationPerOmega2(theta), ddx, 1e-6 * r) << theta;  // differences: ~1e-7
  }
  std::cout << "[ crank train ] gas torque vs the crank-slider formula at 720 angles, worst "
               "relative to F·r: "
            << worst << "; lever vs −dx/dθ (differences) " << worst_work << "\n";
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_work, 1e-9);
}

TEST(CrankTrain, HarmonicsAreTheFourierIntegralsOfTheCycle) {
  std::vector<double> pressure(kCycleSamples);
  for (int k = 0; k < kCycleSamples; ++k) pressure[k] = Pressure(4 * kPi * k / kCycleSamples);
  const std::vector<double> orders = CycleOrders(EngineCycle::kFourStroke, 12);
  ASSERT_EQ(orders.size(), 24u);
  const CylinderHarmonics h =
      CylinderTorqueHarmonics(kTruck, EngineCycle::kFourStroke, pressure, 2.4, orders);
  auto torque = [&](double theta) { return Pressure(theta) * kTruck.area() * kTruck.Lever(theta); };
  auto inertia = [&](double theta) {
    return 2.4 * kTruck.AccelerationPerOmega2(theta) * kTruck.Lever(theta);
  };
  // (1/2π)·∫ over the cycle in 16 pieces (the peak resolved), 61-point Gauss–Kronrod each.
  auto integral = [](auto f) {
    double sum = 0.0;
    for (int p = 0; p < 16; ++p)
      sum += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
          f, 4 * kPi * p / 16, 4 * kPi * (p + 1) / 16, 0, 1e-15);
    return sum / (2 * kPi);
  };
  double scale = 0.0, worst = 0.0, inertia_scale = 0.0, worst_inertia = 0.0;
  for (std::size_t i = 0; i < orders.size(); ++i) {
    const double q = orders[i];
    const std::complex<double> gas(
        integral([&](double t) { return torque(t) * std::cos(q * t); }),
        -integral([&](double t) { return torque(t) * std::sin(q * t); }));
    const std::complex<double> mass(
        integral([&](double t) { return inertia(t) * std::cos(q * t); }),
        -integral([&](double t) { return inertia(t) * std::sin(q * t); }));
    scale = std::max(scale, std::abs(gas));
    inertia_scale = std::max(inertia_scale, std::abs(mass));
    worst = std::max(worst, std::abs(h.gas[i] - gas));
    worst_inertia = std::max(worst_inertia, std::abs(h.inertia[i] - mass));
  }
  const double mean = integral(torque) / 2;
  std::cout << "[ crank train ] 24 orders (0.5 … 12) vs Gauss–Kronrod Fourier integrals, worst "
               "relative to the largest: gas "
            << worst / scale << ", oscillating mass " << worst_inertia / inertia_scale << "; mean "
            << h.gas_mean << " N·m vs " << mean << "\n";
  EXPECT_LT(worst / scale, 1e-10);
  EXPECT_LT(worst_inertia / inertia_scale, 1e-10);
  EXPECT_NEAR(h.gas_mean, mean, 1e-10 * scale);
}

// T/(m r² ω²) = (λ/4 + λ³/16) sin θ − ½ sin 2θ − (3λ/4 + 9λ³/32) sin 3θ − (λ²/4) sin 4θ + O(λ⁴):
// Re(T_q e^{iqθ}) = −b·sin qθ gives T_q = i·b for b·sin qθ.
TEST(CrankTrain, TheOscillatingMassTorqueIsItsSeriesInLambda) {
  auto worst_for = [](double lambda) {
    const CrankTrain crank{0.1, 0.1, 0.05 / lambda};
    const CylinderHarmonics h =
        CylinderTorqueHarmonics(crank, EngineCycle::kTwoStroke, {}, 2.0, {1, 2, 3, 4});
    const double scale = 2.0 * 0.05 * 0.05, l3 = lambda * lambda * lambda;
    const double series[] = {lambda / 4 + l3 / 16, -0.5, -(3 * lambda / 4 + 9 * l3 / 32),
                             -lambda * lambda / 4};
    double worst = 0.0;
    for (int q = 0; q < 4; ++q)
      worst =
          std::max(worst, std::abs(h.inertia[q] / scale - std::complex<double>(0.0, -series[q])));
    EXPECT_EQ(h.gas_mean, 0.0);
    return worst;
  };
  const double small = worst_for(0.03), half = worst_for(0.015), typical = worst_for(0.3);
  std::cout << "[ crank train ] oscillating mass, orders 1–4 vs the series to λ³ (relative to "
               "m·r²·ω²): λ = 0.03 "
            << small << ", λ = 0.015 " << half << " (ratio " << small / half
            << ", O(λ⁴): 16), λ = 0.3 " << typical << "\n";
  EXPECT_LT(small, 1e-6);
  EXPECT_NEAR(small / half, 16.0, 1.0);
}

TEST(CrankTrain, ImpossibleGeometryIsNamed) {
  EXPECT_EQ(kTruck.Problem(), "");
  EXPECT_EQ((CrankTrain{0.13, 0.16, 0.08}).Problem(),
            "the conrod (0.08 m) must be longer than the crank radius (0.08 m, half the stroke)");
  EXPECT_EQ((CrankTrain{-0.13, 0.16, 0.25}).Problem(),
            "bore must be a positive length, found -0.13");
  EXPECT_EQ(CycleOrders(EngineCycle::kTwoStroke, 3), (std::vector<double>{1, 2, 3}));
}

}  // namespace
}  // namespace torsion
