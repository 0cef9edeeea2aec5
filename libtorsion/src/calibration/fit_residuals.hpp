// What a calibration's solver sees of its data: the weighted residuals (model − measured)/σ as
// a function of the fitted parameters x, in blocks — a measured point, a sample of the signals
// — that a robust loss takes one at a time, and their Jacobian: the data's own exact one where
// there is one, else central differences.
#pragma once

#include <vector>

namespace torsion {

class FitResiduals {
 public:
  virtual ~FitResiduals() = default;
  int residual_count() const { return count_; }
  int parameter_count() const { return parameters_; }
  // The residual blocks' sizes, in order.
  const std::vector<int>& blocks() const { return blocks_; }

  // The relative change of the cost (and a tenth of the step) that ends a fit: what the
  // residuals' own accuracy resolves.
  virtual double tolerance() const { return 1e-14; }

  // Whether Evaluate(…, exact = true) gives the data's exact Jacobian.
  virtual bool HasExactJacobian() const { return false; }

  // Every residual; with `jacobian` (row-major, residual_count × parameter_count) also their
  // derivatives: exact where the data have it and `exact`, else central differences.
  void Evaluate(const double* x, double* residuals, double* jacobian, bool exact) const;

 protected:
  FitResiduals(int parameters, std::vector<int> blocks);
  virtual void Residuals(const double* x, double* residuals) const = 0;
  // False: no exact Jacobian (central differences instead).
  virtual bool ExactJacobian(const double* x, double* residuals, double* jacobian) const {
    (void)x, (void)residuals, (void)jacobian;
    return false;
  }
  // The central differences' step for parameter j at x.
  virtual double DifferenceStep(int j, double x) const = 0;

 private:
  int parameters_;
  std::vector<int> blocks_;
  int count_ = 0;
};

}  // namespace torsion
