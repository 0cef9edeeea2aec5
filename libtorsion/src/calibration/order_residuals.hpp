// The residuals of a fit to measured order responses, and their Jacobian. A point's model
// value is its signal's order-q response Z = i·row·(K − w²M + iwC)⁻¹·F_q at w = qΩ (row: the
// signal's angle row + iw·its speed row; Z = amplitude·e^{i·phase}, orders.csv's convention).
// Residuals are (|Z| − amplitude)/σ, or, where a phase is measured, the real and imaginary
// parts of (Z − amplitude·e^{i·phase})/σ: a block per point.
//
// The exact Jacobian differentiates the solve: dZ = i·(d row·X + row·H⁻¹(dF − dH·X)), one more
// solve with H's factors per parameter. The derivatives of the assembled matrices (dK, dM, dC,
// dF, d row) come from assembling at x ± h: exact to round-off for the values that enter them
// linearly (stiffnesses, dampings, inertias, torque amplitudes), second order in h for the
// others (a gear ratio, a shaft's diameter).
//
// With coupling laws, Z is the Fourier coefficient of the periodic orbit at each measured speed
// (order_response.hpp), the orbits continued over the measured speeds in ascending order, and
// the Jacobian is by central differences: the orbits are solved to 1e-11 (the exact march) or
// with CVODES at 1e-10 (smooth laws), and the step, 1e-5 relative, keeps their error in the
// derivative near 1e-6.
#pragma once

#include <complex>
#include <vector>

#include "calibration/fit_residuals.hpp"
#include "torsion/model.hpp"
#include "torsion/order_data.hpp"

namespace torsion {

class OrderResiduals final : public FitResiduals {
 public:
  // `base`: every parameter's value (the scenario's, --set's); `fitted`: the indices of the
  // fitted parameters in it, in the order of x.
  OrderResiduals(const Model& model, std::vector<double> base, std::vector<int> fitted,
                 std::vector<OrderPoint> points);

  const std::vector<OrderPoint>& points() const { return points_; }
  bool HasExactJacobian() const override { return linear_; }
  // The model's Z at every point for fitted values x.
  std::vector<std::complex<double>> Responses(const double* x) const;
  // The measured speeds at which the model, for fitted values x, has no periodic orbit
  // (aperiodic: a rattling gap, say); none for a linear model.
  std::vector<double> AperiodicSpeeds(const double* x) const;

 private:
  void Residuals(const double* x, double* residuals) const override;
  bool ExactJacobian(const double* x, double* residuals, double* jacobian) const override;
  // ∛ε relative for linear networks: truncation and rounding balanced; kOrbitStep for orbits.
  double DifferenceStep(int, double x) const override;
  // What the orbits' accuracy resolves (linear networks: the base's round-off level).
  double tolerance() const override { return linear_ ? FitResiduals::tolerance() : 1e-9; }
  static constexpr double kOrbitTolerance = 1e-10, kOrbitStep = 1e-5;

  struct Speed {
    double rpm;
    std::vector<int> points;
  };
  void Solve(const double* x, std::vector<std::complex<double>>& z,
             std::vector<std::vector<std::complex<double>>>* dz) const;
  std::vector<double> Rpm() const;  // the measured speeds, ascending
  void SolveOrbits(const Network& net, std::vector<std::complex<double>>& z) const;
  void Weighted(const std::vector<std::complex<double>>& z, double* residuals) const;

  const Model& model_;
  std::vector<double> base_;
  std::vector<int> fitted_;
  std::vector<OrderPoint> points_;
  bool linear_;
  std::vector<double> orders_;        // the orders the points measure
  std::vector<int> signals_;          // the signals the points measure, as the network's outputs
  std::vector<int> output_of_point_;  // index into signals_
  std::vector<Speed> speeds_;
  std::vector<int> first_;  // per point, its first residual (1, or 2 with a phase)
};

}  // namespace torsion
