#include "torsion/event_driven.hpp"

#include <cmath>

#include "solvers/nonlinear/piecewise_march.hpp"

namespace torsion {

bool EventDrivenSolver::Prepare(const Network& net) {
  net_ = &net;
  return net.Physics() != NetworkPhysics::kSmooth && net.M.allFinite() && net.K.allFinite() &&
         net.C.allFinite();
}

namespace {

struct RunCounts {
  long events, regimes;
  double settled_at;
  long periods_repeated;
};

template <int N>
RunCounts Solve(const Network& net, double speed_rpm, double start, double duration, bool finish,
                double step_scale, SignalStats* stats) {
  internal::PiecewiseMarch<N> run(net, speed_rpm, start, duration, finish, step_scale);
  const bool ok = run.Solve();
  const auto& reference = run.system().reference();
  for (int o = 0; o < run.system().outputs(); ++o)
    stats[o] = ok ? StatsFromMoments(reference(o), run.sum()(o) / duration,
                                     run.sum_of_squares()(o) / duration)
                  : SignalStats{std::nan(""), std::nan("")};
  return {run.events(), run.regimes(), run.settled_at(), run.periods_repeated()};
}

}  // namespace

void EventDrivenSolver::Compute(double speed_rpm, SignalStats* stats) {
  internal::DispatchOnStateSize(*net_, [&](auto size_tag) {
    const RunCounts counts = Solve<decltype(size_tag)::value>(
        *net_, speed_rpm, start_, duration_, finish_in_closed_form_, step_scale_, stats);
    events_ = counts.events;
    regimes_ = counts.regimes;
    settled_at_ = counts.settled_at;
    periods_repeated_ = counts.periods_repeated;
  });
}

void EventDrivenSolver::ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) {
  ComputeSpeedBySpeed(*this, static_cast<int>(net_->outputs.size()), speeds_rpm, stats);
}

}  // namespace torsion
