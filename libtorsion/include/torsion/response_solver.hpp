// ResponseSolver: statistics (mean, std) of a network's outputs at one engine speed under one
// protocol. Prepare() does the per-design work (an eigen-decomposition, say) once; Compute()
// is then called for every speed of the grid. One instance per thread.
#pragma once

#include <memory>
#include <vector>

#include "torsion/linear_network.hpp"
#include "torsion/protocol.hpp"

namespace torsion {

class ResponseSolver {
 public:
  virtual ~ResponseSolver() = default;
  // false: the design cannot be solved (non-finite matrices, failed decomposition).
  virtual bool Prepare(const LinearNetwork& net) = 0;
  // stats[o] for every output o of the prepared network.
  virtual void Compute(double speed_rpm, SignalStats* stats) = 0;

  // Optional: the speed grid that every design will be evaluated on, so that what depends on
  // the grid alone (trigonometric factors of the window) is tabulated once, not per design.
  virtual void SetSpeedGrid(const std::vector<double>& speeds_rpm) { speeds_ = speeds_rpm; }
  // Compute() at speeds_rpm[index] of the grid given to SetSpeedGrid().
  virtual void ComputeAt(int index, SignalStats* stats) { Compute(speeds_[index], stats); }
  // Every speed of the grid at once, stats[speed * outputs + output]; false if the solver has
  // no faster way than ComputeAt() speed by speed (then nothing is written).
  virtual bool ComputeGrid(SignalStats* /*stats*/) { return false; }

 protected:
  std::vector<double> speeds_;
};

// How transient statistics are computed. All three agree on linear networks (tests).
enum class TransientMethod {
  kExact,       // modal closed form (transient.hpp), Van Loan where eigenvectors are ill-conditioned
  kVanLoan,     // matrix exponentials (van_loan.hpp): exact, slower, no eigenvectors needed
  kIntegrator,  // adaptive Dormand–Prince time stepping (integrator.hpp)
};

struct SolverOptions {
  TransientMethod method = TransientMethod::kExact;
  double integrator_tolerance = 1e-8;  // relative, 1e-14 … 1e-2; absolute is scaled from it

  std::optional<Violation> Check() const;
};

// The solver of a protocol: steady state, or transient statistics over the protocol's window.
std::unique_ptr<ResponseSolver> MakeResponseSolver(const Protocol& protocol,
                                                   const SolverOptions& options = {});

}  // namespace torsion
