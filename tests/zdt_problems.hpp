// ZDT1–3 (Zitzler, Deb, Thiele 2000), 30 variables in [0, 1]: known Pareto fronts.
#pragma once

#include <cmath>

#include "torsion/problem.hpp"

namespace torsion::testing {

class Zdt final : public Problem {
 public:
  explicit Zdt(int which, int n = 30) : which_(which), n_(n) {}
  int dimension() const override { return n_; }
  int objective_count() const override { return 2; }
  std::vector<double> lower() const override { return std::vector<double>(n_, 0.0); }
  std::vector<double> upper() const override { return std::vector<double>(n_, 1.0); }
  bool Evaluate(const double* x, double* f, Workspace*) const override {
    double sum = 0;
    for (int i = 1; i < n_; ++i) sum += x[i];
    const double g = 1.0 + 9.0 * sum / (n_ - 1), r = x[0] / g;
    f[0] = x[0];
    if (which_ == 1) f[1] = g * (1.0 - std::sqrt(r));
    if (which_ == 2) f[1] = g * (1.0 - r * r);
    if (which_ == 3) f[1] = g * (1.0 - std::sqrt(r) - r * std::sin(10.0 * M_PI * x[0]));
    return true;
  }

 private:
  int which_, n_;
};

}  // namespace torsion::testing
