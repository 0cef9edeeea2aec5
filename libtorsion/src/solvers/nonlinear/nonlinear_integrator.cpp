#include "solvers/nonlinear/nonlinear_integrator.hpp"

#include <cmath>
#include <stdexcept>

#include "solvers/nonlinear/cvodes_integration.hpp"
#include "solvers/nonlinear/hybrid_system.hpp"
#include "solvers/profile_breaks.hpp"

namespace torsion {

using internal::HybridSystem;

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
  internal::CvodesIntegration run(system, tolerance_, system.MaxStep(speed_rpm));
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
                                   double step_s, double tolerance,
                                   const std::function<void(double)>& progress) {
  const Network net = network.AtSpeed(speed_rpm);  // centrifugal pendulums: K at this speed
  HybridSystem system(net);
  system.SetSpeed(speed_rpm);
  system.UseProfiles();
  internal::CvodesIntegration run(system, tolerance, system.MaxStep(speed_rpm));
  const int no = system.outputs();
  NonlinearHistory history;
  history.outputs.resize(no);
  std::vector<double> out(no);
  auto sample = [&]() {
    if (progress) progress(run.time() / end_s);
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
