#include "solvers/nonlinear/nonlinear_ramp.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/nonlinear/cvodes_integration.hpp"
#include "solvers/nonlinear/hybrid_system.hpp"
#include "solvers/profile_breaks.hpp"

namespace torsion::internal {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
// The settling march stops once the elastic state repeats over a period to this, three periods
// running, or after kMaxSettlePeriods (a start speed that rattles: the ramp starts from there).
constexpr double kSettled = 1e-8;
constexpr int kMaxSettlePeriods = 3000;

// What a rigid motion of a free part leaves unchanged: the springs' and dampers' torques and
// every law's twist and twist rate.
Eigen::VectorXd Elastic(const Network& net, const double* y) {
  const int n = net.dofs();
  Eigen::Map<const Eigen::VectorXd> theta(y, n), rate(y + n, n);
  Eigen::VectorXd e(2 * n + 2 * net.laws.size());
  e << net.K * theta, net.C * rate, Eigen::VectorXd::Zero(2 * net.laws.size());
  for (std::size_t l = 0; l < net.laws.size(); ++l) {
    e(2 * n + 2 * l) = net.laws[l].twist.dot(theta);
    e(2 * n + 2 * l + 1) = net.laws[l].twist.dot(rate);
  }
  return e;
}

// The forcing's period at `speed_rpm`: of its base order, else one revolution.
double Period(const Network& net, double speed_rpm) {
  const auto [g, q] = net.BaseOrder();
  const double omega = AngularSpeed(speed_rpm);
  return g == 0 ? kTwoPi / omega : kTwoPi * static_cast<double>(q) / (g * omega);
}

}  // namespace

RampMarch MarchRampWithLaws(const Network& net, const Eigen::VectorXd& frame_load,
                            const SpeedRamp& ramp, double duration_s,
                            const std::vector<double>& times, double tolerance,
                            std::vector<std::vector<double>>& outputs,
                            const std::function<void(double)>& progress) {
  RampMarch r;
  // The start: the start speed's network under the ramp's constant load (and the profiles'
  // values at t = 0), marched whole forcing periods from its static state until it repeats —
  // whole periods, so the ramp's phases, which start at 0, go on from where it stopped.
  const double from_rpm = ramp.Rpm(0.0);
  Network start = net.AtSpeed(from_rpm);
  start.mean_torque -= ramp.alpha * frame_load;
  for (const auto& t : start.time_torques) start.mean_torque += t.profile.At(0.0) * t.direction;
  HybridSystem settle(start);
  settle.SetSpeed(from_rpm);
  CvodesIntegration steady(settle, tolerance, settle.MaxStep(from_rpm));
  std::vector<double> y(settle.size(), 0.0);
  std::copy(settle.reference_state().data(), settle.reference_state().data() + 2 * start.dofs(),
            y.begin());
  if (!steady.Start(y.data())) return r.failure = "the march at the start speed failed", r;
  const double period = Period(start, from_rpm);
  Eigen::VectorXd before = Elastic(start, steady.state());
  for (int repeated = 0; repeated < 3 && r.settle_periods < kMaxSettlePeriods;) {
    if (!steady.AdvanceTo((r.settle_periods + 1) * period))
      return r.failure = "the march at the start speed failed", r;
    ++r.settle_periods;
    const Eigen::VectorXd now = Elastic(start, steady.state());
    r.settle_change =
        (now - before).cwiseAbs().maxCoeff() / std::max(now.cwiseAbs().maxCoeff(), 1e-300);
    repeated = r.settle_change <= kSettled ? repeated + 1 : 0;
    before = now;
  }
  std::copy(steady.state(), steady.state() + settle.size(), y.begin());

  HybridSystem ramped(net);
  ramped.SetRamp(ramp, frame_load);
  ramped.UseProfiles();
  CvodesIntegration run(ramped, tolerance,
                        ramped.MaxStep(std::max(from_rpm, ramp.Rpm(duration_s))));
  if (!run.Start(y.data())) return r.failure = "the ramp's march failed at its start", r;
  const int no = ramped.outputs();
  outputs.assign(no, {});
  std::vector<double> out(no);
  const std::vector<double> breaks = ProfileBreaks(net, duration_s);
  auto stop = breaks.begin();
  for (const double t : times) {
    for (; stop != breaks.end() && *stop < t; ++stop)
      if (!((*stop <= run.time() || run.AdvanceTo(*stop)) && run.RestartHere()))
        return r.failure = "the ramp's march failed at t = " + std::to_string(run.time()) + " s", r;
    if (t > run.time() && !run.AdvanceTo(t))
      return r.failure = "the ramp's march failed at t = " + std::to_string(run.time()) + " s", r;
    if (progress) progress(t / duration_s);
    ramped.Outputs(run.time(), run.state(), out.data());
    for (int o = 0; o < no; ++o) outputs[o].push_back(out[o]);
  }
  r.ok = true;
  return r;
}

}  // namespace torsion::internal
