#include "torsion/event_driven.hpp"

#include <cmath>
#include <map>
#include <unsupported/Eigen/MatrixFunctions>

#include "hybrid_system.hpp"

namespace torsion {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using internal::HybridSystem;

constexpr long kMaxEvents = 1'000'000;

// A regime met at this speed: its linear system, the exponential of a full step, and the sums
// over the full steps it took inside the window (their integrals are taken once, at the end).
struct Regime {
  HybridSystem::AffineRegime affine;
  MatrixXd roots_rate;  // roots·a: the slopes of the root functions
  MatrixXd step;        // e^{a·h}
  std::vector<int> directions;
  std::vector<bool> active;  // root functions that are not constant
  VectorXd sum;              // Σ ζ_j at the start of each full step in the window
  MatrixXd sum_outer;        // Σ ζ_j ζ_jᵀ
  long full_steps = 0;
};

// ∫₀^τ e^{aτ'} dτ' and, for P, ∫₀^τ e^{aτ'} P e^{aᵀτ'} dτ' (Van Loan).
MatrixXd IntegralOfExp(const MatrixXd& a, double tau) {
  const int n = static_cast<int>(a.rows());
  MatrixXd block = MatrixXd::Zero(2 * n, 2 * n);
  block.topLeftCorner(n, n) = a;
  block.topRightCorner(n, n).setIdentity();
  return (block * tau).exp().topRightCorner(n, n);
}
MatrixXd Gramian(const MatrixXd& a, const MatrixXd& p, double tau) {
  const int n = static_cast<int>(a.rows());
  MatrixXd block = MatrixXd::Zero(2 * n, 2 * n);
  block.topLeftCorner(n, n) = -a;
  block.topRightCorner(n, n) = p;
  block.bottomRightCorner(n, n) = a.transpose();
  const MatrixXd e = (block * tau).exp();
  return e.bottomRightCorner(n, n).transpose() * e.topRightCorner(n, n);
}

// Does g cross zero the way `direction` counts (−1 falling, +1 rising, 0 either) from a to b?
bool Crosses(double a, double b, int direction) {
  const bool falling = a > 0 && b <= 0, rising = a < 0 && b >= 0;
  return direction < 0 ? falling : direction > 0 ? rising : falling || rising;
}

class Run {
 public:
  Run(const Network& net, double speed_rpm, double start, double duration)
      : system_(net), start_(start), end_(start + duration) {
    system_.SetSpeed(speed_rpm);
    for (const auto& h : net.harmonics) big_omega_.push_back(h.order * AngularSpeed(speed_rpm));
    h_ = system_.MaxStep(speed_rpm);
    const int no = system_.outputs();
    s1_ = VectorXd::Zero(no);
    s2_ = VectorXd::Zero(no);
  }

  bool Solve() {
    const int size = system_.augmented_size(), states = 2 * system_.dofs();
    VectorXd zeta = VectorXd::Zero(size);
    std::vector<double> y(states, 0.0);
    system_.StartRegime(0.0, y.data());
    double t = 0.0;
    SetForcingStates(t, zeta);
    Regime* regime = &Find();
    bool after_event = true;  // the start is like an event: functions may start at zero
    while (t < end_) {
      double tau = std::min(h_, end_ - t);
      if (t < start_) tau = std::min(tau, start_ - t);
      const bool full = tau == h_;
      VectorXd next =
          full ? VectorXd(regime->step * zeta) : VectorXd((regime->affine.a * tau).exp() * zeta);
      double event = -1.0;
      std::vector<int> found;
      if (!FindEvent(*regime, zeta, next, tau, after_event, &event, &found)) {
        after_event = false;
        if (t >= start_) Accumulate(*regime, zeta, tau, full);
        zeta = next;
        t += tau;
        if (t >= start_ && t - tau < start_) t = start_;  // exactly at the window start
        continue;
      }
      if (++events_ > kMaxEvents) return false;
      const VectorXd at_event = (regime->affine.a * event).exp() * zeta;
      if (t >= start_) Accumulate(*regime, zeta, event, false);
      zeta = at_event;
      t += event;
      std::copy(zeta.data(), zeta.data() + states, y.data());
      system_.Switch(t, y.data(), found.data());
      std::copy(y.begin(), y.end(), zeta.data());
      SetForcingStates(t, zeta);
      regime = &Find();
      after_event = true;
    }
    Finish();
    return true;
  }

  const VectorXd& sum() const { return s1_; }
  const VectorXd& sum_of_squares() const { return s2_; }
  long events() const { return events_; }
  long regimes() const { return static_cast<long>(cache_.size()); }
  const HybridSystem& system() const { return system_; }

 private:
  // The forcing states from t itself at every event, so they carry no rounding drift.
  void SetForcingStates(double t, VectorXd& zeta) const {
    const int one = 2 * system_.dofs();
    zeta(one) = 1.0;
    for (std::size_t h = 0; h < big_omega_.size(); ++h) {
      zeta(one + 1 + 2 * h) = std::cos(big_omega_[h] * t);
      zeta(one + 2 + 2 * h) = std::sin(big_omega_[h] * t);
    }
  }

  Regime& Find() {
    auto [it, inserted] = cache_.try_emplace(system_.RegimeKey());
    Regime& r = it->second;
    if (!inserted) return r;
    r.affine = system_.Affine();
    r.roots_rate = r.affine.roots * r.affine.a;
    r.step = (r.affine.a * h_).exp();
    r.directions.resize(system_.roots());
    system_.RootDirections(r.directions.data());
    const int one = 2 * system_.dofs();
    for (int k = 0; k < system_.roots(); ++k) {
      Eigen::RowVectorXd row = r.affine.roots.row(k);
      row(one) = 0.0;
      r.active.push_back(row.cwiseAbs().maxCoeff() > 0.0);
    }
    const int size = system_.augmented_size();
    r.sum = VectorXd::Zero(size);
    r.sum_outer = MatrixXd::Zero(size, size);
    return r;
  }

  // The earliest root in (0, tau] of the root functions along ζ(s) = e^{a s} ζ0, and which
  // functions have it. False if none crosses in the step.
  bool FindEvent(const Regime& r, const VectorXd& z0, const VectorXd& z1, double tau,
                 bool after_event, double* event, std::vector<int>* found) const {
    const VectorXd g0 = r.affine.roots * z0, g1 = r.affine.roots * z1;
    const VectorXd d0 = r.roots_rate * z0, d1 = r.roots_rate * z1;
    const int roots = system_.roots();
    std::vector<double> when(roots, -1.0);
    double earliest = tau * 2;
    for (int k = 0; k < roots; ++k) {
      if (!r.active[k]) continue;
      // Brackets: [0, τ], or around the extremum of the cubic through the end values and slopes.
      // Right after an event, a function at zero to rounding (the one of that event) starts at
      // zero: only a crossing after it has left zero counts.
      const double start =
          after_event && std::abs(g0(k)) <= 1e-12 * (std::abs(g1(k)) + std::abs(d0(k)) * tau)
              ? 0.0
              : g0(k);
      double lo = 0.0, hi = tau, glo = start, ghi = g1(k);
      bool bracket = Crosses(glo, ghi, r.directions[k]);
      if (!bracket) {
        double s_m = 0.0;
        if (InteriorExtremum(start, d0(k), g1(k), d1(k), tau, &s_m)) {
          const double gm = r.affine.roots.row(k).dot((r.affine.a * s_m).exp() * z0);
          if (Crosses(glo, gm, r.directions[k])) {
            hi = s_m, ghi = gm, bracket = true;
          } else if (Crosses(gm, ghi, r.directions[k])) {
            lo = s_m, glo = gm, bracket = true;
          }
        }
      }
      if (!bracket || lo >= earliest) continue;
      when[k] = Root(r, k, z0, lo, hi, glo, ghi);
      earliest = std::min(earliest, when[k]);
    }
    if (earliest > tau) return false;
    *event = earliest;
    found->assign(roots, 0);
    const double close = 1e-12 * std::max(earliest, 1e-6);
    for (int k = 0; k < roots; ++k)
      if (when[k] >= 0 && when[k] <= earliest + close) (*found)[k] = g0(k) > 0 ? -1 : 1;
    return true;
  }

  // Where the cubic Hermite through (0, g0, d0) and (τ, g1, d1) has an extremum inside.
  static bool InteriorExtremum(double g0, double d0, double g1, double d1, double tau, double* s) {
    // p(u) = g0 + d0 τ u + c2 u² + c3 u³ on u ∈ [0, 1]
    const double c2 = 3 * (g1 - g0) - (2 * d0 + d1) * tau;
    const double c3 = 2 * (g0 - g1) + (d0 + d1) * tau;
    const double qa = 3 * c3, qb = 2 * c2, qc = d0 * tau;  // p'(u) = qa u² + qb u + qc
    double best = -1.0;
    auto consider = [&](double u) {
      if (u > 0 && u < 1 && (best < 0 || u < best)) best = u;
    };
    if (std::abs(qa) < 1e-300) {
      if (qb != 0) consider(-qc / qb);
    } else {
      const double disc = qb * qb - 4 * qa * qc;
      if (disc >= 0) {
        const double root = std::sqrt(disc);
        consider((-qb - root) / (2 * qa));
        consider((-qb + root) / (2 * qa));
      }
    }
    if (best < 0) return false;
    *s = best * tau;
    return true;
  }

  // The root of root function k in [lo, hi] (a bracket) on the exact solution: Newton steps
  // kept inside the bracket, bisection when they leave it.
  double Root(const Regime& r, int k, const VectorXd& z0, double lo, double hi, double glo,
              double ghi) const {
    const double scale = std::abs(glo) + std::abs(ghi);
    double s = lo + (hi - lo) * glo / (glo - ghi);
    for (int iteration = 0; iteration < 100; ++iteration) {
      const VectorXd z = (r.affine.a * s).exp() * z0;
      const double g = r.affine.roots.row(k).dot(z), d = r.roots_rate.row(k).dot(z);
      if (std::abs(g) <= 1e-15 * scale) return s;  // at the root to rounding
      if ((g > 0) == (glo > 0)) {
        lo = s;
        glo = g;
      } else {
        hi = s;
      }
      if (hi - lo <= 4e-16 * std::max(hi, 1e-300)) break;
      const double newton = s - g / d;
      s = (d != 0 && newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
    }
    return hi;  // the side past the crossing: the event has happened there
  }

  void Accumulate(Regime& r, const VectorXd& zeta, double tau, bool full) {
    if (tau <= 0) return;
    if (full) {
      r.sum += zeta;
      r.sum_outer.noalias() += zeta * zeta.transpose();
      ++r.full_steps;
      return;
    }
    const MatrixXd& out = r.affine.outputs;
    s1_ += out * (IntegralOfExp(r.affine.a, tau) * zeta);
    const MatrixXd gram = Gramian(r.affine.a, zeta * zeta.transpose(), tau);
    s2_ += (out * gram * out.transpose()).diagonal();
  }

  void Finish() {
    for (auto& [key, r] : cache_) {
      if (r.full_steps == 0) continue;
      const MatrixXd& out = r.affine.outputs;
      s1_ += out * (IntegralOfExp(r.affine.a, h_) * r.sum);
      s2_ += (out * Gramian(r.affine.a, r.sum_outer, h_) * out.transpose()).diagonal();
    }
  }

  HybridSystem system_;
  double start_, end_, h_;
  std::vector<double> big_omega_;
  std::map<std::vector<int>, Regime> cache_;
  VectorXd s1_, s2_;
  long events_ = 0;
};

}  // namespace

bool EventDrivenSolver::Prepare(const Network& net) {
  net_ = &net;
  return net.Physics() != NetworkPhysics::kSmooth && net.M.allFinite() && net.K.allFinite() &&
         net.C.allFinite();
}

void EventDrivenSolver::Compute(double speed_rpm, SignalStats* stats) {
  Run run(*net_, speed_rpm, start_, duration_);
  const bool ok = run.Solve();
  events_ = run.events();
  regimes_ = run.regimes();
  const auto& reference = run.system().reference();
  for (int o = 0; o < run.system().outputs(); ++o)
    stats[o] = ok ? StatsFromMoments(reference(o), run.sum()(o) / duration_,
                                     run.sum_of_squares()(o) / duration_)
                  : SignalStats{std::nan(""), std::nan("")};
}

void EventDrivenSolver::ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) {
  ComputeSpeedBySpeed(*this, static_cast<int>(net_->outputs.size()), speeds_rpm, stats);
}

}  // namespace torsion
