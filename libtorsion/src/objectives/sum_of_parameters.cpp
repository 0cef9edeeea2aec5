// `sum_of: [a, b, …]`: a sum of parameters (the wheels' inertia, a weight); one term each.
// Linear in the design: a fixed parameter among them is a constant offset.
#include "objectives/objective_kinds.hpp"

namespace torsion::internal {
namespace {

class SumOfParametersKind final : public ObjectiveKind {
 public:
  const char* key() const override { return "sum_of"; }
  const char* takes() const override { return "parameters"; }
  const char* what() const override { return "a sum of parameters"; }
  bool on_signal() const override { return false; }
  bool linear() const override { return true; }
  int TermCount(const ObjectiveInputs& in) const override {
    return static_cast<int>(in.parameters->size());
  }
  double Value(const ObjectiveInputs& in) const override {
    double value = 0.0;
    for (int p : *in.parameters) value += in.params[p];
    return value;
  }
  void Terms(const ObjectiveInputs& in, double divisor, double* terms) const override {
    for (int i = 0; i < TermCount(in); ++i) terms[i] = in.params[(*in.parameters)[i]] / divisor;
  }
  void TermsJacobian(const ObjectiveInputs& in, double divisor, const double*, double* terms,
                     double* jacobian) const override {
    const int d = in.design_size;
    for (int i = 0; i < TermCount(in); ++i) {
      const int p = (*in.parameters)[i];
      terms[i] = in.params[p] / divisor;
      if (p < d) jacobian[static_cast<std::size_t>(i) * d + p] = 1.0 / divisor;
    }
  }
};

}  // namespace

const ObjectiveKind& SumOfParameters() {
  static const SumOfParametersKind kind;
  return kind;
}

}  // namespace torsion::internal
