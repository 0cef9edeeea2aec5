#include "torsion/nonlinear_integrator.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <stdexcept>

#include "hybrid_system.hpp"
#include "profile_breaks.hpp"

namespace torsion {
namespace {

using internal::HybridSystem;

constexpr long kMaxEvents = 2'000'000;
constexpr long kMaxSteps = 50'000'000;

// One CVODES integration of a HybridSystem, with quadratures: for each output o, ∫(y_o − r_o)
// and ∫(y_o − r_o)² (r the reference outputs), then the engine's work, the absorbed work and
// friction's share of it.
class Integration {
 public:
  Integration(HybridSystem& system, double tolerance, double max_step)
      : system_(system), quads_(2 * system.outputs() + 3) {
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
  ~Integration() {
    CVodeFree(&mem_);
    SUNLinSolFree(solver_);
    SUNMatDestroy(matrix_);
    N_VDestroy(q_);
    N_VDestroy(y_);
    SUNContext_Free(&context_);
  }
  Integration(const Integration&) = delete;
  Integration& operator=(const Integration&) = delete;

  // From zero relative state at t = 0, in the regime of that state.
  bool Start() {
    N_VConst(0.0, y_);
    N_VConst(0.0, q_);
    t_ = 0.0;
    steps_ = events_ = 0;
    system_.StartRegime(t_, N_VGetArrayPointer(y_));
    return Restart(false);
  }
  // Quadratures back to zero (the start of the statistics window).
  bool ResetQuadratures() {
    N_VConst(0.0, q_);
    return Restart(false);
  }
  // Integrates to `t_end`, switching regime at every event.
  bool AdvanceTo(double t_end) {
    if (CVodeSetStopTime(mem_, t_end) != CV_SUCCESS) return false;
    while (t_ < t_end) {
      const int flag = CVode(mem_, t_end, y_, &t_, CV_NORMAL);
      if (flag < 0) return false;
      if (flag == CV_ROOT_RETURN) {
        if (++events_ > kMaxEvents) return false;
        CVodeGetRootInfo(mem_, found_.data());
        CVodeGetQuad(mem_, &t_, q_);
        system_.Switch(t_, N_VGetArrayPointer(y_), found_.data());
        if (!Restart(true)) return false;
      }
    }
    CVodeGetQuad(mem_, &t_, q_);
    return true;
  }

  // The forcing has a kink or a jump at the current time: BDF's history ends here.
  bool RestartHere() { return Restart(true); }

  double time() const { return t_; }
  const double* state() const { return N_VGetArrayPointer(y_); }
  const double* quadratures() const { return N_VGetArrayPointer(q_); }
  long steps() const { return steps_ + CurrentSteps(); }
  long events() const { return events_; }

 private:
  long CurrentSteps() const {
    long n = 0;
    CVodeGetNumSteps(mem_, &n);
    return n;
  }
  bool Restart(bool count_steps) {
    if (count_steps) steps_ += CurrentSteps();
    if (CVodeReInit(mem_, t_, y_) != CV_SUCCESS || CVodeQuadReInit(mem_, q_) != CV_SUCCESS)
      return false;
    if (found_.empty()) return true;
    system_.RootDirections(directions_.data());
    return CVodeSetRootDirection(mem_, directions_.data()) == CV_SUCCESS;
  }

  static int RhsFn(sunrealtype t, N_Vector y, N_Vector dy, void* data) {
    static_cast<Integration*>(data)->system_.Rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(dy));
    return 0;
  }
  static int JacFn(sunrealtype t, N_Vector y, N_Vector, SUNMatrix jac, void* data, N_Vector,
                   N_Vector, N_Vector) {
    auto* self = static_cast<Integration*>(data);
    const int n = self->system_.size();
    Eigen::Map<Eigen::MatrixXd> j(SUNDenseMatrix_Data(jac), n, n);  // column-major, as Eigen
    self->system_.Jacobian(t, N_VGetArrayPointer(y), j);
    return 0;
  }
  static int RootFn(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
    static_cast<Integration*>(data)->system_.Roots(t, N_VGetArrayPointer(y), g);
    return 0;
  }
  static int QuadFn(sunrealtype t, N_Vector y, N_Vector dq, void* data) {
    auto* self = static_cast<Integration*>(data);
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
    return 0;
  }
  static void Silent(int, const char*, const char*, char*, void*) {}

  HybridSystem& system_;
  int quads_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr, q_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* mem_ = nullptr;
  std::vector<int> found_, directions_;
  std::vector<double> outputs_;
  double t_ = 0.0;
  long steps_ = 0, events_ = 0;
};

}  // namespace

NonlinearIntegratorSolver::NonlinearIntegratorSolver(double start_s, double duration_s,
                                                     double tolerance)
    : start_(start_s), duration_(duration_s), tolerance_(tolerance) {}

NonlinearIntegratorSolver::~NonlinearIntegratorSolver() = default;

bool NonlinearIntegratorSolver::Prepare(const Network& net) {
  net_ = &net;
  return net.M.allFinite() && net.K.allFinite() && net.C.allFinite();
}

void NonlinearIntegratorSolver::Compute(double speed_rpm, SignalStats* stats) {
  HybridSystem system(*net_);
  system.SetSpeed(speed_rpm);
  Integration run(system, tolerance_, system.MaxStep(speed_rpm));
  const int no = system.outputs();
  const bool ok = run.Start() &&
                  (start_ == 0.0 || (run.AdvanceTo(start_) && run.ResetQuadratures())) &&
                  run.AdvanceTo(start_ + duration_);
  steps_ = run.steps();
  events_ = run.events();
  const double* q = run.quadratures();
  for (int o = 0; o < no; ++o) {
    stats[o] = ok ? StatsFromMoments(system.reference()(o), q[o] / duration_, q[no + o] / duration_)
                  : SignalStats{std::nan(""), std::nan("")};
  }
}

void NonlinearIntegratorSolver::ComputeGrid(const std::vector<double>& speeds_rpm,
                                            SignalStats* stats) {
  ComputeSpeedBySpeed(*this, static_cast<int>(net_->outputs.size()), speeds_rpm, stats);
}

long NonlinearIntegratorSolver::steps() const { return steps_; }
long NonlinearIntegratorSolver::events() const { return events_; }

NonlinearHistory SimulateNonlinear(const Network& network, double speed_rpm, double end_s,
                                   double step_s, double tolerance) {
  const Network net = network.AtSpeed(speed_rpm);  // centrifugal pendulums: K at this speed
  HybridSystem system(net);
  system.SetSpeed(speed_rpm);
  system.UseProfiles();
  Integration run(system, tolerance, system.MaxStep(speed_rpm));
  const int no = system.outputs();
  NonlinearHistory history;
  history.outputs.resize(no);
  std::vector<double> out(no);
  auto sample = [&]() {
    history.time_s.push_back(run.time());
    system.Outputs(run.time(), run.state(), out.data());
    for (int o = 0; o < no; ++o) history.outputs[o].push_back(out[o]);
    const double* q = run.quadratures();
    history.energy.push_back(
        {q[2 * no], q[2 * no + 1], q[2 * no + 2], system.StoredEnergy(run.state())});
  };
  history.ok = run.Start();
  const long samples = static_cast<long>(std::floor(end_s / step_s + 1e-9));
  if (history.ok) sample();
  const std::vector<double> breaks = internal::ProfileBreaks(net, end_s);
  auto stop = breaks.begin();
  for (long i = 1; i <= samples && history.ok; ++i) {
    const double t = std::min(i * step_s, end_s);
    for (; stop != breaks.end() && *stop < t && history.ok; ++stop)
      history.ok = (*stop <= run.time() || run.AdvanceTo(*stop)) && run.RestartHere();
    if (history.ok) history.ok = run.AdvanceTo(t);
    if (history.ok) sample();
  }
  history.events = run.events();
  return history;
}

}  // namespace torsion
