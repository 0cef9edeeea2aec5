#include "calibration/fit_residuals.hpp"

#include <numeric>

namespace torsion {

FitResiduals::FitResiduals(int parameters, std::vector<int> blocks)
    : parameters_(parameters),
      blocks_(std::move(blocks)),
      count_(std::accumulate(blocks_.begin(), blocks_.end(), 0)) {}

void FitResiduals::Evaluate(const double* x, double* residuals, double* jacobian,
                            bool exact) const {
  if (jacobian && exact && ExactJacobian(x, residuals, jacobian)) return;
  Residuals(x, residuals);
  if (!jacobian) return;
  const int np = parameters_;
  std::vector<double> xs(x, x + np), up(count_), down(count_);
  for (int j = 0; j < np; ++j) {
    const double h = DifferenceStep(j, x[j]);
    xs[j] = x[j] + h;
    Residuals(xs.data(), up.data());
    xs[j] = x[j] - h;
    Residuals(xs.data(), down.data());
    xs[j] = x[j];
    for (int r = 0; r < count_; ++r) jacobian[r * np + j] = (up[r] - down[r]) / (2.0 * h);
  }
}

}  // namespace torsion
