// Analytic test functions of sensitivity analysis with known indices.
#pragma once

#include <cmath>

#include "torsion/problem.hpp"

namespace torsion::testing {

// Sobol' G function on [0, 1]^k: Π (|4x_i − 2| + a_i)/(1 + a_i); V_i = 1/(3(1 + a_i)²).
class SobolG final : public Problem {
 public:
  explicit SobolG(std::vector<double> a) : a_(std::move(a)) {}
  int dimension() const override { return static_cast<int>(a_.size()); }
  int objective_count() const override { return 1; }
  std::vector<double> lower() const override { return std::vector<double>(a_.size(), 0.0); }
  std::vector<double> upper() const override { return std::vector<double>(a_.size(), 1.0); }
  bool Evaluate(const double* x, double* f, Workspace*) const override {
    f[0] = 1;
    for (std::size_t i = 0; i < a_.size(); ++i)
      f[0] *= (std::abs(4 * x[i] - 2) + a_[i]) / (1 + a_[i]);
    return true;
  }
  // Analytic total index of x_i.
  double Total(int i) const {
    double product = 1;
    for (double a : a_) product *= 1 + 1 / (3 * (1 + a) * (1 + a));
    const double vi = 1 / (3 * (1 + a_[i]) * (1 + a_[i]));
    return vi * product / (1 + vi) / (product - 1);
  }

 private:
  std::vector<double> a_;
};

// Ishigami: sin x1 + a sin² x2 + b x3⁴ sin x1 on [−π, π]³.
class Ishigami final : public Problem {
 public:
  int dimension() const override { return 3; }
  int objective_count() const override { return 1; }
  std::vector<double> lower() const override { return {-M_PI, -M_PI, -M_PI}; }
  std::vector<double> upper() const override { return {M_PI, M_PI, M_PI}; }
  bool Evaluate(const double* x, double* f, Workspace*) const override {
    f[0] = std::sin(x[0]) + 7.0 * std::sin(x[1]) * std::sin(x[1]) +
           0.1 * std::pow(x[2], 4) * std::sin(x[0]);
    return true;
  }
};

// exp(Σ c_i x_i) with normal inputs around `nominal`: a product of one-variable functions.
class ExpSum final : public Problem {
 public:
  ExpSum(std::vector<double> c, std::vector<double> nominal)
      : c_(std::move(c)), nominal_(std::move(nominal)) {}
  int dimension() const override { return static_cast<int>(c_.size()); }
  int objective_count() const override { return 1; }
  std::vector<double> lower() const override { return std::vector<double>(c_.size(), -1e9); }
  std::vector<double> upper() const override { return std::vector<double>(c_.size(), 1e9); }
  std::vector<double> nominal() const override { return nominal_; }
  bool Evaluate(const double* x, double* f, Workspace*) const override {
    double s = 0;
    for (std::size_t i = 0; i < c_.size(); ++i) s += c_[i] * x[i];
    f[0] = std::exp(s);
    return true;
  }
  // Analytic total index with sd_i = cov·|nominal_i|: (1 − e^{−c_i²σ_i²}) / (1 − e^{−Σ c_j²σ_j²}).
  double Total(int i, double cov) const {
    double all = 0;
    for (std::size_t j = 0; j < c_.size(); ++j) all += std::pow(c_[j] * cov * nominal_[j], 2);
    return (1 - std::exp(-std::pow(c_[i] * cov * nominal_[i], 2))) / (1 - std::exp(-all));
  }

 private:
  std::vector<double> c_, nominal_;
};

}  // namespace torsion::testing
