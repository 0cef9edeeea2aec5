#include "torsion/periodic_orbit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "solvers/nonlinear/floquet.hpp"
#include "solvers/nonlinear/piecewise_march.hpp"
#include "solvers/nonlinear/smooth_march.hpp"
#include "torsion/error.hpp"

namespace torsion {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Newton stops when its step is this fraction of the state (of the largest angle and of the
// largest speed); the exact march repeats to about 1e-14. An integrated period map (smooth
// laws) is accurate to its tolerance only: Newton stops at 10× that.
constexpr double kOrbitTolerance = 1e-11;
constexpr double kIntegratedOrbitFactor = 10.0;
constexpr int kMaxNewtonIterations = 40;
constexpr int kMaxHalvings = 8;

// The period map of either kind of network: the exact march of piecewise-linear laws, the
// integration of smooth ones.
template <int N>
internal::PiecewiseMarch<N> MakeMarch(const Network& net, double speed_rpm, double,
                                      std::integral_constant<int, N>) {
  return internal::PiecewiseMarch<N>(net, speed_rpm, 0.0, 1.0, /*finish=*/false, 1.0);
}
inline internal::SmoothMarch MakeMarch(const Network& net, double speed_rpm, double tolerance,
                                       internal::SmoothMarch*) {
  return internal::SmoothMarch(net, speed_rpm, tolerance);
}

// Which march, and the tag MakeMarch picks it by.
template <class M, class Tag>
struct MarchKind {
  using March = M;
  Tag tag;
};

template <class March>
class Shooting {
 public:
  // `rigid`: the rigid states of the network's free parts (floquet.hpp), left out of the
  // multipliers.
  // `fourier`: the harmonics whose orders' Fourier coefficients the orbit gives too.
  template <class Kind>
  Shooting(const Network& net, double speed_rpm, double tolerance, Kind kind, const MatrixXd& rigid,
           const std::vector<int>& fourier)
      : march_(MakeMarch(net, speed_rpm, tolerance, kind)),
        rigid_(rigid),
        dofs_(net.dofs()),
        step_tolerance_(std::is_same_v<March, internal::SmoothMarch>
                            ? std::max(kOrbitTolerance, kIntegratedOrbitFactor * tolerance)
                            : kOrbitTolerance) {
    period_ = internal::ForcingPeriod(net, AngularSpeed(speed_rpm));
    // Orders with no common period (none up to q = 120): no periodic orbit to shoot for, the
    // motion is marched (quasi-periodic: `aperiodic`). No harmonic at all: a mean load alone,
    // whose steady state is an equilibrium, of any period — one revolution is taken.
    commensurate_ = period_ > 0 || net.harmonics.empty();
    if (!(period_ > 0)) period_ = 60.0 / speed_rpm;
    if (!fourier.empty()) march_.SetFourier(fourier);
  }

  // The stable orbit from `start` (or the march's statistics if there is none); `start`
  // becomes the orbit's state at t = 0, the next speed's start. `parts` (outputs × the Fourier
  // harmonics) gets the orbit's complex amplitudes at their orders.
  OrbitStatus Solve(VectorXd& start, SignalStats* stats, Eigen::MatrixXcd* parts) {
    parts_ = parts;
    OrbitStatus status;
    VectorXd x = start;
    // Period P from the guess; if that fails, P again from the settled motion, then 2P … 4P.
    VectorXd settled;
    for (int attempt = 0; commensurate_ && attempt <= PeriodicOrbitSolver::kMaxPeriods; ++attempt) {
      const int k = std::max(attempt, 1);
      if (attempt == 1) settled = Settle(start);
      if (attempt >= 1) x = settled;  // not the unstable orbit Newton may have found
      int iterations = 0;
      std::optional<double> floquet = Newton(k, x, &iterations);
      status.newton_iterations += iterations;
      if (!floquet || *floquet > 1.0 + internal::kStableMargin) continue;
      // Newton on Φ_kP also converges to an orbit of a shorter period d·P (d dividing k): that
      // orbit, with its own multipliers, is the answer then.
      const int periods = ShortestPeriod(k, x);
      if (periods < k) {
        floquet = Newton(periods, x, &iterations);  // at once: x is on it
        status.newton_iterations += iterations;
        if (!floquet) continue;
      } else if (k > 1) {  // the march again over the whole orbit, for its sums
        march_.TrackMonodromy(false);
        march_.Rewind(0.0, k * period_);
        if (!march_.Solve(&x)) continue;
      }
      status.kind = periods == 1 ? OrbitStatus::Kind::kPeriodic : OrbitStatus::Kind::kSubharmonic;
      status.periods = periods;
      status.floquet_max = *floquet;
      WriteStats(periods, stats);
      start = x;
      return status;
    }
    if (!commensurate_) settled = Settle(start);
    status.kind = OrbitStatus::Kind::kAperiodic;
    status.periods = 0;
    status.floquet_max = std::nan("");
    march_.TrackMonodromy(false);
    march_.Rewind(0.0, PeriodicOrbitSolver::kAperiodicPeriods * period_);
    x = settled;
    if (march_.Solve(&x)) {
      WriteStats(PeriodicOrbitSolver::kAperiodicPeriods, stats);
      start = march_.end_state();
    } else {
      for (int o = 0; o < march_.system().outputs(); ++o)
        stats[o] = SignalStats{std::nan(""), std::nan("")};
      if (parts_) parts_->setConstant(std::nan(""));
    }
    return status;
  }

 private:
  // Newton on Φ_kP(x) − x from x; on success x is the orbit's state and the march holds its
  // period's sums; returns max |μ|.
  std::optional<double> Newton(int k, VectorXd& x, int* iterations) {
    march_.TrackMonodromy(true);
    march_.Rewind(0.0, k * period_);
    if (!march_.Solve(&x)) return std::nullopt;
    VectorXd residual = march_.end_state() - x;
    for (*iterations = 0; *iterations < kMaxNewtonIterations; ++*iterations) {
      const MatrixXd jacobian = march_.monodromy();
      // Minimum-norm step: a Coulomb coupling stuck all period has a family of orbits (μ = 1).
      const MatrixXd lhs = jacobian - MatrixXd::Identity(x.size(), x.size());
      const VectorXd step = lhs.completeOrthogonalDecomposition().solve(-residual);
      if (!step.allFinite()) return std::nullopt;
      // Converged when the step, not the residual, is at the tolerance: a lightly damped mode
      // (μ near 1) leaves the residual small far from the orbit.
      if (internal::StateChange(x, x + step, dofs_) <= step_tolerance_)
        return internal::ElasticFloquetMax(jacobian, rigid_);
      bool reduced = false;
      double alpha = 1.0;
      for (int h = 0; h <= kMaxHalvings && !reduced; ++h, alpha /= 2) {
        const VectorXd trial = x + alpha * step;
        march_.Rewind(0.0, k * period_);
        if (!march_.Solve(&trial)) continue;
        const VectorXd trial_residual = march_.end_state() - trial;
        reduced = trial_residual.norm() < residual.norm();
        if (reduced) {  // the march now holds the accepted state's period
          x = trial;
          residual = trial_residual;
        }
      }
      if (!reduced) return std::nullopt;
    }
    return std::nullopt;
  }

  // The smallest d dividing k with Φ_dP(x) = x (to the orbit tolerance). Marches: the
  // march's sums are then no longer those of the orbit.
  int ShortestPeriod(int k, const VectorXd& x) {
    for (int d = 1; d < k; ++d) {
      if (k % d != 0) continue;
      march_.TrackMonodromy(false);
      march_.Rewind(0.0, d * period_);
      if (march_.Solve(&x) &&
          internal::StateChange(x, march_.end_state(), dofs_) <= 100 * step_tolerance_)
        return d;
    }
    return k;
  }

  // The state after kSettlePeriods periods marched from `from`.
  VectorXd Settle(const VectorXd& from) {
    march_.TrackMonodromy(false);
    march_.Rewind(0.0, PeriodicOrbitSolver::kSettlePeriods * period_);
    if (!march_.Solve(&from)) return from;
    return march_.end_state();
  }

  // The statistics of the last march, over its k periods, and its Fourier coefficients
  // Y = (2/T)·∫(y − r)·e^{−iωt} dt: the part Re(Y·e^{iωt}).
  void WriteStats(int k, SignalStats* stats) const {
    const double window = k * period_;
    const auto& reference = march_.system().reference();
    for (int o = 0; o < march_.system().outputs(); ++o)
      stats[o] = StatsFromMoments(reference(o), march_.sum()(o) / window,
                                  march_.sum_of_squares()(o) / window);
    if (!parts_) return;
    const MatrixXd& f = march_.fourier();
    for (Eigen::Index o = 0; o < parts_->rows(); ++o)
      for (Eigen::Index h = 0; h < parts_->cols(); ++h)
        (*parts_)(o, h) = std::complex<double>(f(o, 2 * h), -f(o, 2 * h + 1)) * (2.0 / window);
  }

  March march_;
  const MatrixXd& rigid_;
  int dofs_;
  double step_tolerance_;
  double period_ = 0.0;
  bool commensurate_ = true;  // the forcing repeats after period_
  Eigen::MatrixXcd* parts_ = nullptr;
};

}  // namespace

std::string OrbitStatus::Name() const {
  switch (kind) {
    case Kind::kPeriodic: return "periodic";
    case Kind::kSubharmonic: return "subharmonic:" + std::to_string(periods);
    case Kind::kAperiodic: return "aperiodic";
  }
  return "";
}

PeriodicOrbitSolver::PeriodicOrbitSolver(double integrator_tolerance)
    : tolerance_(integrator_tolerance) {}

bool PeriodicOrbitSolver::Prepare(const Network& net) {
  net_ = &net;
  fourier_.clear();
  if (!(net.M.allFinite() && net.K.allFinite() && net.C.allFinite())) return false;
  states_ = internal::HybridSystem(net).size();  // [θ; θ̇], and the LuGre bristles' z
  rigid_ = internal::RigidStates(net, states_);
  return true;
}

void PeriodicOrbitSolver::SetOrders(const std::vector<double>& orders) {
  fourier_.clear();
  for (double q : orders) {
    const auto& h = net_->harmonics;
    const auto it =
        std::find_if(h.begin(), h.end(), [&](const auto& one) { return one.order == q; });
    if (it == h.end())
      throw std::invalid_argument("no torque excites order " + ShortestText(q) +
                                  ": its state is not in the march");
    fourier_.push_back(static_cast<int>(it - h.begin()));
  }
}

void PeriodicOrbitSolver::Compute(double speed_rpm, SignalStats* stats) {
  ComputeGrid({speed_rpm}, stats);
}

void PeriodicOrbitSolver::ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) {
  const int outputs = static_cast<int>(net_->outputs.size());
  statuses_.assign(speeds_rpm.size(), OrbitStatus{});
  order_parts_.assign(speeds_rpm.size(), Eigen::MatrixXcd::Zero(outputs, fourier_.size()));
  VectorXd start = VectorXd::Zero(states_), before;
  auto solve = [&](auto kind) {
    using March = typename decltype(kind)::March;
    for (std::size_t i = 0; i < speeds_rpm.size(); ++i) {
      // The start: the previous orbit, moved on along the line through the two before it when
      // both were period-1 orbits (a secant predictor: fewer Newton iterations).
      VectorXd guess = start;
      if (i >= 2 && statuses_[i - 1].periods == 1 && statuses_[i - 2].periods == 1)
        guess += (start - before) *
                 ((speeds_rpm[i] - speeds_rpm[i - 1]) / (speeds_rpm[i - 1] - speeds_rpm[i - 2]));
      before = start;
      Shooting<March> shooting(*net_, speeds_rpm[i], tolerance_, kind.tag, rigid_, fourier_);
      statuses_[i] =
          shooting.Solve(guess, stats + i * outputs, fourier_.empty() ? nullptr : &order_parts_[i]);
      start = guess;
    }
  };
  if (net_->Physics() == NetworkPhysics::kSmooth) {
    solve(MarchKind<internal::SmoothMarch, internal::SmoothMarch*>{nullptr});
  } else {
    internal::DispatchOnStateSize(*net_, [&](auto size_tag) {
      using Tag = decltype(size_tag);
      solve(MarchKind<internal::PiecewiseMarch<Tag::value>, Tag>{size_tag});
    });
  }
}

}  // namespace torsion
