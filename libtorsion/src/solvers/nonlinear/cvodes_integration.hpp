// CvodesIntegration (internal): one CVODES integration (BDF, dense Newton with the laws'
// analytic Jacobians) of a HybridSystem, the regime switched at every event and the
// integration restarted there, with quadratures: for each output o, ∫(y_o − r_o) and
// ∫(y_o − r_o)² (r the reference outputs), then the engine's work, the absorbed work and
// friction's share of it, and on request the Fourier integrals ∫(y_o − r_o)·cos(ωt) and
// ·sin(ωt) at given frequencies (per output, per frequency, cos then sin). The engine of the
// nonlinear integrator (nonlinear_integrator.hpp) and of the periodic orbits of smooth laws
// (periodic_orbit.hpp).
//
// On request it carries the state's derivative with respect to the start state (CVODES forward
// sensitivities, ṡ = J·s with the analytic Jacobian), and at every event the saltation
// S ← S + (f⁺ − f⁻)·(∇g·S)/(ġ) (f the vector field before and after, g the event function that
// fired, ġ its rate along the flow): over a forcing period, the monodromy matrix.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <Eigen/Dense>
#include <vector>

#include "solvers/nonlinear/hybrid_system.hpp"

namespace torsion::internal {

class CvodesIntegration {
 public:
  CvodesIntegration(HybridSystem& system, double tolerance, double max_step,
                    std::vector<double> fourier_omegas = {});
  ~CvodesIntegration();
  CvodesIntegration(const CvodesIntegration&) = delete;
  CvodesIntegration& operator=(const CvodesIntegration&) = delete;

  // From `y0` (zero relative state if null) at t = 0, in the regime of that state. With
  // `sensitivities`, sensitivities() is then ∂y(t)/∂y0.
  bool Start(const double* y0 = nullptr, bool sensitivities = false);
  // Quadratures back to zero (the start of the statistics window).
  bool ResetQuadratures();
  // Integrates to `t_end`, switching regime at every event.
  bool AdvanceTo(double t_end);
  // The forcing has a kink or a jump at the current time: BDF's history ends here.
  bool RestartHere() { return Restart(true); }

  double time() const { return t_; }
  const double* state() const;
  const double* quadratures() const;
  Eigen::MatrixXd sensitivities() const;  // at time()
  long steps() const { return steps_ + CurrentSteps(); }
  long events() const { return events_; }

 private:
  long CurrentSteps() const;
  bool Restart(bool count_steps);
  // The saltation at an event of root function k, in two halves: f⁻, ∇g and ġ at the state
  // before the switch (its regime still current), then f⁺ after it and S ← saltation·S.
  void Saltation(int k, const double* y_before);
  void FinishSaltation(const double* y_after);

  static int RhsFn(sunrealtype t, N_Vector y, N_Vector dy, void* data);
  static int JacFn(sunrealtype t, N_Vector y, N_Vector, SUNMatrix jac, void* data, N_Vector,
                   N_Vector, N_Vector);
  static int SensRhsFn(int ns, sunrealtype t, N_Vector y, N_Vector, N_Vector* ys, N_Vector* dys,
                       void* data, N_Vector, N_Vector);
  static int RootFn(sunrealtype t, N_Vector y, sunrealtype* g, void* data);
  static int QuadFn(sunrealtype t, N_Vector y, N_Vector dq, void* data);

  HybridSystem& system_;
  int quads_;
  std::vector<double> fourier_omegas_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr, q_ = nullptr;
  N_Vector* ys_ = nullptr;  // the sensitivities' columns, when tracked
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* mem_ = nullptr;
  bool tracking_ = false;          // sensitivities initialized in CVODES
  bool sensitivities_on_ = false;  // and carried in this integration
  std::vector<int> found_, directions_;
  std::vector<double> outputs_;
  Eigen::MatrixXd jacobian_;             // scratch of SensRhsFn
  Eigen::VectorXd f_before_, gradient_;  // at an event: f⁻ and ∇g
  double rate_ = 0.0;                    // and ġ
  double t_ = 0.0;
  long steps_ = 0, events_ = 0;
};

}  // namespace torsion::internal
