#include "torsion/integrator.hpp"

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "solvers/profile_breaks.hpp"

namespace torsion {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

// ẋ = A x + b0 + Σ_h Re(b_h e^{iΩ_h t}); with `quadrature`, also d/dt[∫z, ∫z²] per output.
struct ForcedSystem {
  const Eigen::MatrixXd* a;
  Eigen::VectorXd b0;
  std::vector<double> big_omega;
  std::vector<Eigen::VectorXcd> b;
  // Time histories: profile torques, B·direction each.
  std::vector<std::pair<Eigen::VectorXd, const TimeProfile*>> profiles;
  const Eigen::MatrixXd* rows = nullptr;
  const Eigen::VectorXd* static_output = nullptr;
  bool quadrature = false;

  void operator()(const State& s, State& ds, double t) const {
    const int n = static_cast<int>(a->rows());
    Eigen::Map<const Eigen::VectorXd> x(s.data(), n);
    Eigen::Map<Eigen::VectorXd> dx(ds.data(), n);
    dx.noalias() = (*a) * x;
    dx += b0;
    for (std::size_t h = 0; h < b.size(); ++h) {
      const double c = std::cos(big_omega[h] * t), sn = std::sin(big_omega[h] * t);
      dx += b[h].real() * c - b[h].imag() * sn;
    }
    for (const auto& [direction, profile] : profiles) dx += profile->At(t) * direction;
    if (!quadrature) return;
    const int no = static_cast<int>(rows->rows());
    for (int o = 0; o < no; ++o) {
      const double z = rows->row(o).dot(x) - (*static_output)(o);
      ds[n + o] = z;
      ds[n + no + o] = z * z;
    }
  }
};

ForcedSystem MakeSystem(const Network& net, const Eigen::MatrixXd& a, double speed_rpm) {
  ForcedSystem system;
  system.a = &a;
  system.b0 = net.StateInput(net.mean_torque.cast<std::complex<double>>()).real();
  for (const auto& h : net.harmonics) {
    system.big_omega.push_back(h.order * AngularSpeed(speed_rpm));
    system.b.push_back(net.StateInput(h.torque));
  }
  return system;
}

}  // namespace

bool IntegratorSolver::Prepare(const Network& net) {
  net_ = &net;
  a_ = net.StateMatrix();
  if (!a_.allFinite()) return false;
  rows_ = net.OutputRows();
  static_output_ = net.StaticOutputs();
  return true;
}

void IntegratorSolver::Compute(double speed_rpm, SignalStats* stats) {
  const int n = net_->states();
  const int no = static_cast<int>(rows_.rows());
  ForcedSystem system = MakeSystem(*net_, a_, speed_rpm);
  system.rows = &rows_;
  system.static_output = &static_output_;
  auto stepper =
      odeint::make_controlled(tolerance_ * 1e-6, tolerance_, odeint::runge_kutta_dopri5<State>());
  State s(n + 2 * no, 0.0);
  steps_ = 0;
  auto count = [this](const State&, double) { ++steps_; };
  const double first_step = 1e-5;
  if (t0_ > 0) {
    // Before the window: state only (quadratures stay zero).
    system.quadrature = false;
    State x(s.begin(), s.begin() + n);
    odeint::integrate_adaptive(stepper, system, x, 0.0, t0_, first_step, count);
    std::copy(x.begin(), x.end(), s.begin());
  }
  system.quadrature = true;
  odeint::integrate_adaptive(stepper, system, s, t0_, t0_ + duration_, first_step, count);
  for (int o = 0; o < no; ++o) {
    stats[o] = StatsFromMoments(static_output_(o), s[n + o] / duration_, s[n + no + o] / duration_);
  }
}

TimeHistory SimulateTimeHistory(const Network& network, double speed_rpm, double end_s,
                                double step_s, double tolerance,
                                const std::function<void(double)>& progress) {
  const Network net = network.AtSpeed(speed_rpm);  // centrifugal pendulums: K at this speed
  const Eigen::MatrixXd a = net.StateMatrix();
  ForcedSystem system = MakeSystem(net, a, speed_rpm);
  for (const auto& t : net.time_torques)
    system.profiles.emplace_back(net.StateInput(t.direction.cast<std::complex<double>>()).real(),
                                 &t.profile);
  const int n = net.states();
  const int no = static_cast<int>(net.outputs.size());
  TimeHistory history;
  history.outputs.resize(no);
  State x(n, 0.0);
  auto observe = [&](const State& s, double t) {
    if (progress) progress(t / end_s);
    history.time_s.push_back(t);
    Eigen::Map<const Eigen::VectorXd> state(s.data(), n);
    for (int o = 0; o < no; ++o) history.outputs[o].push_back(net.OutputRow(o).dot(state));
  };
  std::vector<double> times;
  for (long i = 0; i * step_s <= end_s * (1 + 1e-12); ++i) times.push_back(i * step_s);
  internal::IntegrateTimesAcrossBreaks(system, x, times, internal::ProfileBreaks(net, end_s),
                                       tolerance, observe);
  return history;
}

}  // namespace torsion
