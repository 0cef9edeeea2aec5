// The residuals of a fit to a measured time history: the model's time history at the data's
// speed from zero relative state, minus the measured one, at every sample of every signal (a
// block per sample). Coupling laws included (the event-locating integrator at 1e-10); the
// Jacobian by central differences over 1e-4 of each parameter's bounds, far above the
// integrator's error.
#pragma once

#include <vector>

#include "calibration/fit_residuals.hpp"
#include "torsion/model.hpp"
#include "torsion/time_data.hpp"

namespace torsion {

class TimeResiduals final : public FitResiduals {
 public:
  // lower, upper: the fitted parameters' bounds (the differences' steps).
  TimeResiduals(const Model& model, std::vector<double> base, std::vector<int> fitted,
                TimeData data, double speed_rpm, std::vector<double> lower,
                std::vector<double> upper);
  // The model's signals at the data's samples, [signal][sample], for x (null: `base` itself).
  std::vector<std::vector<double>> Simulated(const double* x) const;
  // The integrator's 1e-10 through differences over 1e-4 of the bounds: a cost resolved to 1e-9.
  double tolerance() const override { return 1e-9; }

 private:
  void Residuals(const double* x, double* residuals) const override;
  double DifferenceStep(int j, double x) const override;

  const Model& model_;
  std::vector<double> base_;
  std::vector<int> fitted_;
  TimeData data_;
  double speed_rpm_;
  std::vector<double> lower_, upper_;
};

}  // namespace torsion
