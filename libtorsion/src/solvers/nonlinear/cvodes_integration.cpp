#include "solvers/nonlinear/cvodes_integration.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace torsion::internal {
namespace {

constexpr long kMaxEvents = 2'000'000;
constexpr long kMaxSteps = 50'000'000;
// The event function's rate along the flow, by central differences over this time [s].
constexpr double kRateStep = 1e-8;

void Silent(int, const char*, const char*, char*, void*) {}

}  // namespace

CvodesIntegration::CvodesIntegration(HybridSystem& system, double tolerance, double max_step,
                                     std::vector<double> fourier_omegas)
    : system_(system),
      quads_(2 * system.outputs() + 3 +
             2 * system.outputs() * static_cast<int>(fourier_omegas.size())),
      fourier_omegas_(std::move(fourier_omegas)) {
  if (SUNContext_Create(nullptr, &context_) != 0) throw std::runtime_error("SUNContext_Create");
  y_ = N_VNew_Serial(system.size(), context_);
  q_ = N_VNew_Serial(quads_, context_);
  N_VConst(0.0, y_);
  N_VConst(0.0, q_);
  matrix_ = SUNDenseMatrix(system.size(), system.size(), context_);
  solver_ = SUNLinSol_Dense(y_, matrix_, context_);
  mem_ = CVodeCreate(CV_BDF, context_);
  bool ok = mem_ && CVodeInit(mem_, RhsFn, 0.0, y_) == CV_SUCCESS &&
            CVodeSStolerances(mem_, tolerance, tolerance * 1e-6) == CV_SUCCESS &&
            CVodeSetUserData(mem_, this) == CV_SUCCESS &&
            CVodeSetLinearSolver(mem_, solver_, matrix_) == CV_SUCCESS &&
            CVodeSetJacFn(mem_, JacFn) == CV_SUCCESS &&
            CVodeSetMaxNumSteps(mem_, kMaxSteps) == CV_SUCCESS &&
            CVodeSetMaxStep(mem_, max_step) == CV_SUCCESS &&
            CVodeSetErrHandlerFn(mem_, Silent, nullptr) == CV_SUCCESS &&
            CVodeQuadInit(mem_, QuadFn, q_) == CV_SUCCESS &&
            CVodeQuadSStolerances(mem_, tolerance, tolerance * 1e-6) == CV_SUCCESS &&
            CVodeSetQuadErrCon(mem_, SUNTRUE) == CV_SUCCESS;
  if (system.roots() > 0) {
    ok = ok && CVodeRootInit(mem_, system.roots(), RootFn) == CV_SUCCESS &&
         CVodeSetNoInactiveRootWarn(mem_) == CV_SUCCESS;
  }
  if (!ok) throw std::runtime_error("CVODES set-up failed");
  found_.resize(system.roots());
  directions_.resize(system.roots());
}

CvodesIntegration::~CvodesIntegration() {
  CVodeFree(&mem_);
  if (ys_) N_VDestroyVectorArray(ys_, system_.size());
  SUNLinSolFree(solver_);
  SUNMatDestroy(matrix_);
  N_VDestroy(q_);
  N_VDestroy(y_);
  SUNContext_Free(&context_);
}

bool CvodesIntegration::Start(const double* y0, bool sensitivities) {
  const int m = system_.size();
  double* y = N_VGetArrayPointer(y_);
  if (y0) {
    std::copy(y0, y0 + m, y);
  } else {
    N_VConst(0.0, y_);
  }
  N_VConst(0.0, q_);
  t_ = 0.0;
  steps_ = events_ = 0;
  system_.StartRegime(t_, y);
  if (sensitivities) {
    // ∂y(0⁺)/∂y0: the start's own projection onto the stuck couplings' constraints.
    const int n = system_.dofs();
    Eigen::MatrixXd s0 = Eigen::MatrixXd::Identity(m, m);
    s0.block(n, n, n, n) = system_.VelocityProjection();
    if (!ys_) ys_ = N_VCloneVectorArray(m, y_);
    for (int j = 0; j < m; ++j)
      std::copy(s0.col(j).data(), s0.col(j).data() + m, N_VGetArrayPointer(ys_[j]));
    if (!tracking_) {
      const bool ok = CVodeSensInit(mem_, m, CV_STAGGERED, SensRhsFn, ys_) == CV_SUCCESS &&
                      CVodeSensEEtolerances(mem_) == CV_SUCCESS &&
                      CVodeSetSensErrCon(mem_, SUNTRUE) == CV_SUCCESS;
      if (!ok) return false;
      tracking_ = true;
      jacobian_.resize(m, m);
    }
  } else if (tracking_) {
    if (CVodeSensToggleOff(mem_) != CV_SUCCESS) return false;
  }
  sensitivities_on_ = sensitivities;
  return Restart(false);
}

bool CvodesIntegration::ResetQuadratures() {
  N_VConst(0.0, q_);
  return Restart(false);
}

bool CvodesIntegration::AdvanceTo(double t_end) {
  if (CVodeSetStopTime(mem_, t_end) != CV_SUCCESS) return false;
  while (t_ < t_end) {
    const int flag = CVode(mem_, t_end, y_, &t_, CV_NORMAL);
    if (flag < 0) return false;
    if (flag == CV_ROOT_RETURN) {
      if (++events_ > kMaxEvents) return false;
      CVodeGetRootInfo(mem_, found_.data());
      CVodeGetQuad(mem_, &t_, q_);
      double* y = N_VGetArrayPointer(y_);
      int k = 0;
      while (k < static_cast<int>(found_.size()) && found_[k] == 0) ++k;
      if (sensitivities_on_) {
        CVodeGetSens(mem_, &t_, ys_);
        if (k < static_cast<int>(found_.size())) Saltation(k, y);
      }
      system_.Switch(t_, y, found_.data());
      if (sensitivities_on_ && k < static_cast<int>(found_.size())) FinishSaltation(y);
      if (!Restart(true)) return false;
    }
  }
  CVodeGetQuad(mem_, &t_, q_);
  if (sensitivities_on_) CVodeGetSens(mem_, &t_, ys_);
  return true;
}

const double* CvodesIntegration::state() const { return N_VGetArrayPointer(y_); }
const double* CvodesIntegration::quadratures() const { return N_VGetArrayPointer(q_); }

Eigen::MatrixXd CvodesIntegration::sensitivities() const {
  const int m = system_.size();
  Eigen::MatrixXd s(m, m);
  for (int j = 0; j < m; ++j)
    s.col(j) = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ys_[j]), m);
  return s;
}

long CvodesIntegration::CurrentSteps() const {
  long n = 0;
  CVodeGetNumSteps(mem_, &n);
  return n;
}

bool CvodesIntegration::Restart(bool count_steps) {
  if (count_steps) steps_ += CurrentSteps();
  if (CVodeReInit(mem_, t_, y_) != CV_SUCCESS || CVodeQuadReInit(mem_, q_) != CV_SUCCESS)
    return false;
  if (sensitivities_on_ && CVodeSensReInit(mem_, CV_STAGGERED, ys_) != CV_SUCCESS) return false;
  if (found_.empty()) return true;
  system_.RootDirections(directions_.data());
  return CVodeSetRootDirection(mem_, directions_.data()) == CV_SUCCESS;
}

void CvodesIntegration::Saltation(int k, const double* y) {
  const int m = system_.size();
  std::vector<double> g(system_.roots()), probe(y, y + m);
  f_before_.resize(m);
  system_.Rhs(t_, y, f_before_.data());
  // The event function's gradient: the roots are affine in the state, so central differences
  // of any size are exact to rounding.
  gradient_.resize(m);
  for (int i = 0; i < m; ++i) {
    const double h = 1e-6 * std::max(std::abs(y[i]), 1e-6);
    probe[i] = y[i] + h;
    system_.Roots(t_, probe.data(), g.data());
    const double up = g[k];
    probe[i] = y[i] - h;
    system_.Roots(t_, probe.data(), g.data());
    gradient_(i) = (up - g[k]) / (2 * h);
    probe[i] = y[i];
  }
  // Its rate along the flow (a stuck coupling's torque also moves with the forcing's time).
  for (int i = 0; i < m; ++i) probe[i] = y[i] + kRateStep * f_before_(i);
  system_.Roots(t_ + kRateStep, probe.data(), g.data());
  const double ahead = g[k];
  for (int i = 0; i < m; ++i) probe[i] = y[i] - kRateStep * f_before_(i);
  system_.Roots(t_ - kRateStep, probe.data(), g.data());
  rate_ = (ahead - g[k]) / (2 * kRateStep);
}

void CvodesIntegration::FinishSaltation(const double* y_after) {
  if (rate_ == 0.0 || !std::isfinite(rate_)) return;  // a grazing touch
  const int m = system_.size();
  Eigen::VectorXd f_after(m);
  system_.Rhs(t_, y_after, f_after.data());
  const Eigen::VectorXd jump = (f_after - f_before_) / rate_;
  for (int j = 0; j < m; ++j) {
    Eigen::Map<Eigen::VectorXd> s(N_VGetArrayPointer(ys_[j]), m);
    s += jump * gradient_.dot(s);
  }
}

int CvodesIntegration::RhsFn(sunrealtype t, N_Vector y, N_Vector dy, void* data) {
  static_cast<CvodesIntegration*>(data)->system_.Rhs(t, N_VGetArrayPointer(y),
                                                     N_VGetArrayPointer(dy));
  return 0;
}

int CvodesIntegration::JacFn(sunrealtype t, N_Vector y, N_Vector, SUNMatrix jac, void* data,
                             N_Vector, N_Vector, N_Vector) {
  auto* self = static_cast<CvodesIntegration*>(data);
  const int n = self->system_.size();
  Eigen::Map<Eigen::MatrixXd> j(SUNDenseMatrix_Data(jac), n, n);  // column-major, as Eigen
  self->system_.Jacobian(t, N_VGetArrayPointer(y), j);
  return 0;
}

int CvodesIntegration::SensRhsFn(int ns, sunrealtype t, N_Vector y, N_Vector, N_Vector* ys,
                                 N_Vector* dys, void* data, N_Vector, N_Vector) {
  auto* self = static_cast<CvodesIntegration*>(data);
  const int m = self->system_.size();
  self->system_.Jacobian(t, N_VGetArrayPointer(y), self->jacobian_);
  for (int j = 0; j < ns; ++j)
    Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(dys[j]), m).noalias() =
        self->jacobian_ * Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(ys[j]), m);
  return 0;
}

int CvodesIntegration::RootFn(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
  static_cast<CvodesIntegration*>(data)->system_.Roots(t, N_VGetArrayPointer(y), g);
  return 0;
}

int CvodesIntegration::QuadFn(sunrealtype t, N_Vector y, N_Vector dq, void* data) {
  auto* self = static_cast<CvodesIntegration*>(data);
  const HybridSystem& system = self->system_;
  const double* state = N_VGetArrayPointer(y);
  double* rates = N_VGetArrayPointer(dq);
  const int no = system.outputs();
  self->outputs_.resize(no);
  system.Outputs(t, state, self->outputs_.data());
  for (int o = 0; o < no; ++o) {
    const double z = self->outputs_[o] - system.reference()(o);
    rates[o] = z;
    rates[no + o] = z * z;
  }
  system.PowerRates(t, state, rates + 2 * no, rates + 2 * no + 1, rates + 2 * no + 2);
  double* fourier = rates + 2 * no + 3;
  for (int o = 0; o < no; ++o) {
    const double z = self->outputs_[o] - system.reference()(o);
    for (double omega : self->fourier_omegas_) {
      *fourier++ = z * std::cos(omega * t);
      *fourier++ = z * std::sin(omega * t);
    }
  }
  return 0;
}

}  // namespace torsion::internal
