// `std_of: <signal>, over: speeds`: ∫ std(signal) dn over the speed grid, by the trapezoid rule;
// one term per speed, w_i·std_i.
#include "objectives/objective_kinds.hpp"
#include "torsion/signal_stats.hpp"

namespace torsion::internal {
namespace {

class StdOverSpeedsKind final : public ObjectiveKind {
 public:
  const char* key() const override { return "std_of"; }
  const char* takes() const override { return "a signal"; }
  const char* what() const override { return "the std of a signal"; }
  bool on_signal() const override { return true; }
  bool linear() const override { return false; }
  int TermCount(const ObjectiveInputs& in) const override {
    return static_cast<int>(in.weights->size());
  }
  double Value(const ObjectiveInputs& in) const override {
    double value = 0.0;
    for (int i = 0; i < TermCount(in); ++i) value += (*in.weights)[i] * Std(in, i);
    return value;
  }
  void Terms(const ObjectiveInputs& in, double divisor, double* terms) const override {
    for (int i = 0; i < TermCount(in); ++i) terms[i] = (*in.weights)[i] * Std(in, i) / divisor;
  }
  void TermsJacobian(const ObjectiveInputs& in, double divisor, const double* std_derivatives,
                     double* terms, double* jacobian) const override {
    const int d = in.design_size;
    for (int i = 0; i < TermCount(in); ++i) {
      const double weight = (*in.weights)[i] / divisor;
      terms[i] = weight * Std(in, i);
      for (int j = 0; j < d; ++j)
        jacobian[static_cast<std::size_t>(i) * d + j] =
            weight * std_derivatives[static_cast<std::size_t>(i) * d + j];
    }
  }

 private:
  static double Std(const ObjectiveInputs& in, int i) {
    return in.grid[static_cast<std::size_t>(i) * in.stride].std;
  }
};

}  // namespace

const ObjectiveKind& StdOverSpeeds() {
  static const StdOverSpeedsKind kind;
  return kind;
}

}  // namespace torsion::internal
