#include "torsion/periodic_orbit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <limits>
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
// laws) is accurate to its tolerance only: Newton stops at 10× that, or where its steps stop
// shrinking below kNoiseFloor (the map's own noise: no tighter orbit exists to find).
constexpr double kOrbitTolerance = 1e-11;
constexpr double kIntegratedOrbitFactor = 10.0;
constexpr double kNoiseFloor = 1e-7;
constexpr int kMaxNewtonIterations = 40;
constexpr int kMaxHalvings = 8;
// The settling march: blocks of this many periods, each followed by the periods 1 … 4 whose
// state changes say how nearly the motion repeats. Newton is tried when it repeats to
// kTryNewton (and again each time the change has shrunk tenfold since); the march stops when
// it repeats to kOrbitTolerance, or its change has not halved for kPatienceBlocks blocks and
// the statistics of those blocks no longer drift (Stationary).
constexpr int kSettleBlock = 25;
constexpr double kTryNewton = 1e-3;
constexpr int kPatienceBlocks = 8;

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
  // becomes the orbit's state at t = 0, the next speed's start. `periods` is the previous
  // speed's orbit's period (0 at a grid's first speed and after an aperiodic one: P is shot
  // then). `parts` (outputs × the Fourier harmonics) gets the orbit's complex amplitudes at
  // their orders.
  OrbitStatus Solve(VectorXd& start, int periods, SignalStats* stats, Eigen::MatrixXcd* parts) {
    parts_ = parts;
    stats_ = stats;
    OrbitStatus status;
    if (commensurate_) {
      // 1. From the previous speed's orbit, at its period.
      VectorXd x = start;
      if (Shoot(std::max(periods, 1), x, &status)) {
        start = x;
        return status;
      }
      // 2. The motion marched on until it repeats, Newton on the way.
      x = start;
      if (Settle(x, &status)) {
        status.jump = true;
        start = x;
        return status;
      }
      // 3. P … 4P from where the march stopped.
      for (int k = 1; k <= PeriodicOrbitSolver::kMaxPeriods; ++k) {
        VectorXd y = x;
        if (Shoot(k, y, &status)) {
          status.jump = true;
          start = y;
          return status;
        }
      }
      start = x;
    } else if (!MarchOn(PeriodicOrbitSolver::kAperiodicPeriods, start)) {
      start = VectorXd::Zero(start.size());
      status.kind = OrbitStatus::Kind::kAperiodic;
      Fail();
      return status;
    }
    Aperiodic(start, &status);
    return status;
  }

 private:
  // Newton on Φ_kP from x; on a stable orbit x is its state, the status and statistics are
  // written, and true is returned.
  bool Shoot(int k, VectorXd& x, OrbitStatus* status) {
    int iterations = 0;
    std::optional<double> floquet = Newton(k, x, &iterations);
    status->newton_iterations += iterations;
    if (!floquet || *floquet > 1.0 + internal::kStableMargin) return false;
    // Newton on Φ_kP also converges to an orbit of a shorter period d·P (d dividing k): that
    // orbit, with its own multipliers, is the answer then.
    const int periods = ShortestPeriod(k, x);
    if (periods < k) {
      floquet = Newton(periods, x, &iterations);  // at once: x is on it
      status->newton_iterations += iterations;
      if (!floquet || *floquet > 1.0 + internal::kStableMargin) return false;
    } else if (k > 1) {  // the march again over the whole orbit, for its sums
      march_.TrackMonodromy(false);
      march_.Rewind(0.0, k * period_);
      if (!march_.Solve(&x)) return false;
    }
    status->kind = periods == 1 ? OrbitStatus::Kind::kPeriodic : OrbitStatus::Kind::kSubharmonic;
    status->periods = periods;
    status->floquet_max = *floquet;
    WriteStats(periods * period_, march_.sum(), march_.sum_of_squares(), march_.fourier());
    return true;
  }

  // Newton on Φ_kP(x) − x from x; on success x is the orbit's state and the march holds its
  // period's sums; returns max |μ|.
  std::optional<double> Newton(int k, VectorXd& x, int* iterations) {
    march_.TrackMonodromy(true);
    march_.Rewind(0.0, k * period_);
    if (!march_.Solve(&x)) return std::nullopt;
    VectorXd residual = march_.end_state() - x;
    MatrixXd jacobian = march_.monodromy();
    double last_step = std::numeric_limits<double>::infinity();
    for (*iterations = 0; *iterations < kMaxNewtonIterations; ++*iterations) {
      // Minimum-norm step: a Coulomb coupling stuck all period has a family of orbits (μ = 1).
      const MatrixXd lhs = jacobian - MatrixXd::Identity(x.size(), x.size());
      const VectorXd step = lhs.completeOrthogonalDecomposition().solve(-residual);
      if (!step.allFinite()) return std::nullopt;
      // Converged when the step, not the residual, is at the tolerance: a lightly damped mode
      // (μ near 1) leaves the residual small far from the orbit. Or at the map's noise: the
      // steps of a converging Newton shrink (quadratically) until the map's rounding or its
      // integration error is all they see.
      const double size = internal::StateChange(x, x + step, dofs_);
      if (size <= step_tolerance_ || (size <= kNoiseFloor && size > 0.5 * last_step))
        return internal::ElasticFloquetMax(jacobian, rigid_);
      last_step = size;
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
          jacobian = march_.monodromy();
        }
      }
      // No reduction at a step already at the noise: converged there.
      if (!reduced) {
        if (size > kNoiseFloor) return std::nullopt;
        march_.Rewind(0.0, k * period_);  // the march held the last trial: x's period again
        if (!march_.Solve(&x)) return std::nullopt;
        return internal::ElasticFloquetMax(jacobian, rigid_);
      }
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

  // One march of `periods` periods from x, x then its end; false where it fails.
  bool MarchOn(int periods, VectorXd& x, bool monodromy = false) {
    march_.TrackMonodromy(monodromy);
    march_.Rewind(0.0, periods * period_);
    if (!march_.Solve(&x)) return false;
    x = march_.end_state();
    return x.allFinite();
  }

  // The settling march from x (x then where it stopped), Newton tried on the way (true: a
  // stable orbit found, x its state, the status written).
  bool Settle(VectorXd& x, OrbitStatus* status) {
    double best = std::numeric_limits<double>::infinity(), tried = best;
    int since_best = 0;
    std::deque<std::pair<VectorXd, VectorXd>> blocks;  // the last blocks' sums, for Stationary()
    while (status->settle_periods < PeriodicOrbitSolver::kMaxSettlePeriods) {
      if (!MarchOn(kSettleBlock, x)) return false;
      blocks.emplace_back(march_.sum(), march_.sum_of_squares());
      if (static_cast<int>(blocks.size()) > kPatienceBlocks) blocks.pop_front();
      // How nearly the motion repeats after 1 … 4 periods, and at which period.
      VectorXd y = x;
      double change = std::numeric_limits<double>::infinity();
      int periods = 1;
      for (int k = 1; k <= PeriodicOrbitSolver::kMaxPeriods; ++k) {
        if (!MarchOn(1, y)) return false;
        const double c = internal::StateChange(x, y, dofs_);
        if (c < 0.5 * change) change = c, periods = k;
      }
      x = y;
      status->settle_periods += kSettleBlock + PeriodicOrbitSolver::kMaxPeriods;
      if (change <= kTryNewton && change <= 0.1 * tried) {
        tried = change;
        VectorXd z = x;
        if (Shoot(periods, z, status)) {
          x = z;
          return true;
        }
      }
      if (change <= kOrbitTolerance) return false;  // repeats, yet no stable orbit: give up
      if (change < 0.5 * best) {
        best = change;
        since_best = 0;
      } else if (++since_best >= kPatienceBlocks) {
        if (Stationary(blocks)) return false;
        since_best = 0;
      }
    }
    return false;
  }

  // Has the motion stopped drifting? The statistics of the older and the newer half of the
  // blocks agree to kWindowTolerance: a chaotic or quasi-periodic motion that marching longer
  // will not settle (a transient on its way to an orbit — leaving the place where an orbit
  // vanished at a fold — changes them).
  bool Stationary(const std::deque<std::pair<VectorXd, VectorXd>>& blocks) const {
    const int half = static_cast<int>(blocks.size()) / 2;
    VectorXd a1 = VectorXd::Zero(blocks[0].first.size()), a2 = a1, b1 = a1, b2 = a1;
    for (int i = 0; i < half; ++i) {
      a1 += blocks[i].first, a2 += blocks[i].second;
      b1 += blocks[half + i].first, b2 += blocks[half + i].second;
    }
    return HalvesDiffer(half * kSettleBlock * period_, a1, a2, b1, b2) <=
           PeriodicOrbitSolver::kWindowTolerance;
  }

  // No stable orbit: the statistics of the march from x over a window doubled until its
  // halves agree (x then the window's end).
  void Aperiodic(VectorXd& x, OrbitStatus* status) {
    status->kind = OrbitStatus::Kind::kAperiodic;
    status->periods = 0;
    status->floquet_max = std::nan("");
    VectorXd s1, s2;
    MatrixXd fourier;
    auto half = [&](int periods, VectorXd* a1, VectorXd* a2, MatrixXd* f) {
      march_.TrackMonodromy(false);
      march_.Rewind(0.0, periods * period_);
      if (!march_.Solve(&x) || !march_.end_state().allFinite()) return false;
      x = march_.end_state();
      *a1 = march_.sum(), *a2 = march_.sum_of_squares(), *f = march_.fourier();
      return true;
    };
    int window = PeriodicOrbitSolver::kAperiodicPeriods / 2;
    if (!half(window, &s1, &s2, &fourier)) return Fail();
    for (;;) {
      VectorXd t1, t2;
      MatrixXd tf;
      if (!half(window, &t1, &t2, &tf)) return Fail();
      status->window_tolerance = HalvesDiffer(window * period_, s1, s2, t1, t2);
      s1 += t1, s2 += t2, fourier += tf;
      window *= 2;
      if (status->window_tolerance <= PeriodicOrbitSolver::kWindowTolerance ||
          window >= PeriodicOrbitSolver::kMaxWindowPeriods)
        break;
    }
    status->window_periods = window;
    WriteStats(window * period_, s1, s2, fourier);
  }

  void Fail() {
    for (int o = 0; o < march_.system().outputs(); ++o)
      stats_[o] = SignalStats{std::nan(""), std::nan("")};
    if (parts_) parts_->setConstant(std::nan(""));
  }

  // The largest difference of mean and std between two windows of equal length, as a fraction
  // of each output's RMS over both.
  double HalvesDiffer(double length, const VectorXd& a1, const VectorXd& a2, const VectorXd& b1,
                      const VectorXd& b2) const {
    const auto& reference = march_.system().reference();
    double differ = 0.0;
    for (Eigen::Index o = 0; o < a1.size(); ++o) {
      const SignalStats a = StatsFromMoments(reference(o), a1(o) / length, a2(o) / length);
      const SignalStats b = StatsFromMoments(reference(o), b1(o) / length, b2(o) / length);
      const double rms =
          std::sqrt(0.5 * (a.mean * a.mean + a.std * a.std + b.mean * b.mean + b.std * b.std));
      if (!(rms > 0)) continue;
      differ = std::max({differ, std::abs(a.mean - b.mean) / rms, std::abs(a.std - b.std) / rms});
    }
    return differ;
  }

  // The statistics of sums over a window, and its Fourier coefficients
  // Y = (2/T)·∫(y − r)·e^{−iωt} dt: the part Re(Y·e^{iωt}).
  void WriteStats(double window, const VectorXd& sum, const VectorXd& sum_of_squares,
                  const MatrixXd& f) const {
    const auto& reference = march_.system().reference();
    for (int o = 0; o < march_.system().outputs(); ++o)
      stats_[o] = StatsFromMoments(reference(o), sum(o) / window, sum_of_squares(o) / window);
    if (!parts_) return;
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
  SignalStats* stats_ = nullptr;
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
      // both were period-1 orbits of one branch (a secant predictor: fewer Newton iterations).
      VectorXd guess = start;
      if (i >= 2 && statuses_[i - 1].periods == 1 && statuses_[i - 2].periods == 1 &&
          !statuses_[i - 1].jump)
        guess += (start - before) *
                 ((speeds_rpm[i] - speeds_rpm[i - 1]) / (speeds_rpm[i - 1] - speeds_rpm[i - 2]));
      before = start;
      Shooting<March> shooting(*net_, speeds_rpm[i], tolerance_, kind.tag, rigid_, fourier_);
      // The previous orbit's period: 0 before the first speed (no neighbour to jump from).
      const int previous = i == 0 ? 0 : statuses_[i - 1].periods;
      statuses_[i] = shooting.Solve(guess, previous, stats + i * outputs,
                                    fourier_.empty() ? nullptr : &order_parts_[i]);
      OrbitStatus& status = statuses_[i];
      status.jump = i > 0 && (status.jump || status.kind != statuses_[i - 1].kind ||
                              status.periods != statuses_[i - 1].periods);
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
