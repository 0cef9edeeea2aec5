/// @file
/// ObjectiveKind: one kind of objective (`std_of`, `sum_of`, …) — its key in the model file, what
/// it takes, and its value as a sum of terms (the refinement's least-squares residuals) with
/// their Jacobian. Each kind is a unit of its own (`src/objectives/KIND.cpp`), registered in
/// ObjectiveKinds(); the loader, the compiler and the evaluator ask the unit, so a new kind is
/// one file and one registration line.
#pragma once

#include <string>
#include <vector>

#include "torsion/signal_stats.hpp"

namespace torsion {

/// What an objective's terms are computed from, at one parameter vector.
struct ObjectiveInputs {
  const double* params = nullptr;                ///< every parameter, design ones first
  int design_size = 0;                           ///< how many of them are design parameters
  const std::vector<int>* parameters = nullptr;  ///< the parameters it takes (a kind on parameters)
  /// A kind on a signal: the speed quadrature's weights, and the signal's statistics at each
  /// speed (speed i at grid[i·stride]).
  const std::vector<double>* weights = nullptr;
  const SignalStats* grid = nullptr;  ///< the statistics at each speed, per output
  int stride = 1;                     ///< the outputs per speed in `grid`
};

/// A kind of objective (std over the speeds, sum of parameters): a unit of its own, registered in
/// ObjectiveKinds().
class ObjectiveKind {
 public:
  virtual ~ObjectiveKind() = default;
  virtual const char* key() const = 0;    ///< its key in an objective's block: "std_of"
  virtual const char* takes() const = 0;  ///< for messages: "a signal", "parameters"
  virtual const char* what() const = 0;   ///< for messages: "the std of a signal"
  /// Takes one signal, computed by the solver over the speed grid (with `over: speeds`); else
  /// a list of parameters.
  virtual bool on_signal() const = 0;
  /// Linear in the parameters (a refinement may keep the objective on a level a·x + b = S).
  virtual bool linear() const = 0;
  /// How many terms the objective has at these inputs.
  virtual int TermCount(const ObjectiveInputs& in) const = 0;
  /// The value before the divisor: the terms' sum, in order.
  virtual double Value(const ObjectiveInputs& in) const = 0;
  /// Each term over the divisor.
  virtual void Terms(const ObjectiveInputs& in, double divisor, double* terms) const = 0;
  /// The terms and ∂term_i/∂x_j over the design (row-major, design_size columns; zeroed by the
  /// caller). A kind on a signal is given ∂std_i/∂x_j at each speed (the solver's derivatives).
  virtual void TermsJacobian(const ObjectiveInputs& in, double divisor,
                             const double* std_derivatives, double* terms,
                             double* jacobian) const = 0;
};

/// Every kind, in the order the schema lists them.
const std::vector<const ObjectiveKind*>& ObjectiveKinds();
/// "'std_of' (a signal) or 'sum_of' (parameters)": for messages.
std::string ObjectiveKindList();

}  // namespace torsion
