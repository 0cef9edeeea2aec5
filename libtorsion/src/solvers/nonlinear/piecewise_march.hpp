// PiecewiseMarch (internal): the exact march of a network with piecewise-linear laws over a
// window, the engine of the event-driven solver (event_driven.hpp says how: matrix exponentials
// per regime, events by dyadic descent, closed-form finish, repeated periods copied) and of the
// periodic orbits (periodic_orbit.hpp). It may start from any state instead of rest, and carry
// the state's derivative with respect to that start — the product of the pieces' transition
// matrices and, at every event, the saltation matrix I + (f⁺ − f⁻)·nᵀ/(nᵀf⁻) (f the vector
// field before and after, n the event function's gradient): over one forcing period, the
// monodromy matrix of the orbit. On request it integrates the outputs against the forcing's own
// cos and sin states as well: a window's Fourier coefficients at those orders, exact as its
// sums are (Gram integrals of the pieces, the same recurrences).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "solvers/nonlinear/hybrid_system.hpp"
#include "solvers/nonlinear/regime_bound.hpp"
#include "torsion/network.hpp"

namespace torsion::internal {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr long kMaxEvents = 1'000'000;
// A step h is cut into 2^kLevels units δ: event times and partial steps are whole numbers of
// units (δ ≈ 1e-15 s for the usual steps of about a millisecond).
constexpr int kLevels = 40;
using Units = std::int64_t;
constexpr Units kFullStep = Units{1} << kLevels;
// Levels above a step (pieces of 2^j steps) serve the closed-form finish of a window.
constexpr int kMaxLevels = 62;
// How many quiet steps (no event) between two attempts to prove that no event will come.
constexpr int kStepsPerProof = 8;
// A forcing period repeats when the state after it is the state before it to this fraction
// (of the largest angle and of the largest speed), once the distance still to go to the
// periodic orbit — the change over a period times 1/(1 − ρ), ρ the change's ratio over two
// periods — is below kPeriodicTolerance; or at once when the change is at rounding level.
constexpr double kPeriodicTolerance = 1e-12;
constexpr double kRoundingChange = 1e-14;
// Until the change over a period falls below this, the periods' sums are not kept apart.
constexpr double kTakeBelowChange = 1e-6;

// Per level j, the sums of the start states of the pieces of 2^j units a regime took inside the
// window: Σ ζ and Σ ζ ζᵀ (the pieces' integrals are applied to them once, at the end), and the
// levels that have any (a forcing period's end visits only those).
template <int N>
struct PieceSums {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  std::vector<Vec> sum;
  std::vector<Mat> outer;
  std::vector<bool> used;
  std::vector<int> used_levels;
  void AddLevel(int size) {
    sum.push_back(Vec::Zero(size));
    outer.push_back(Mat::Zero(size, size));
    used.push_back(false);
  }
  void Add(int j, const Vec& z) {
    sum[j] += z;
    outer[j].noalias() += z * z.transpose();
    Use(j);
  }
  void Use(int j) {
    if (used[j]) return;
    used[j] = true;
    used_levels.push_back(j);
  }
  void Clear() {
    for (int j : used_levels) {
      sum[j].setZero();
      outer[j].setZero();
      used[j] = false;
    }
    used_levels.clear();
  }
  // this += times·part, and part emptied.
  void Take(PieceSums& part, double times) {
    for (int j : part.used_levels) {
      sum[j] += times * part.sum[j];
      outer[j] += times * part.outer[j];
      Use(j);
      part.sum[j].setZero();
      part.outer[j].setZero();
      part.used[j] = false;
    }
    part.used_levels.clear();
  }
};

// A walk of pieces: each piece's level and start state. Cleared and refilled at every event, so
// its states are kept (no allocation when ζ has a dynamic size).
template <int N>
struct PiecePath {
  using Vec = Eigen::Matrix<double, N, 1>;
  std::vector<int> level;
  std::vector<Vec> start;
  int size = 0;
  void Clear() { size = 0; }
  void Push(int j, const Vec& z) {
    if (size == static_cast<int>(start.size())) {
      level.push_back(j);
      start.push_back(z);
    } else {
      level[size] = j;
      start[size] = z;
    }
    ++size;
  }
};

// A regime met at this speed: its linear system and, for every level j (a piece of 2^j units),
// the propagator e^{a·2^j·δ} − I (kept apart from I, so that doubling keeps its digits), the
// window integrals of the outputs over such a piece, and its piece sums: those since the last
// forcing period's end (`part`) and those before (`total`). Levels 0…kLevels always, the higher
// ones when a finish needs them.
template <int N>
struct Regime {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, N>;
  Mat a;                        // ζ̇ = a ζ
  Rows roots;                   // root functions = roots·ζ
  Rows outputs;                 // outputs − reference = outputs·ζ
  Rows roots_rate;              // roots·a: the slopes of the root functions
  Eigen::MatrixXd constraints;  // rows over [θ; θ̇] the regime keeps constant
  std::vector<int> directions;
  std::vector<int> active;             // the root functions that are not constant
  std::vector<Mat> e;                  // e[j] = e^{a·2^j·δ} − I
  std::vector<Rows> roots_after;       // roots_after[j] = roots·(I + e[j]), j ≤ kLevels
  std::vector<Rows> mean;              // mean[j] = outputs·∫ e^{as} ds over a piece
  std::vector<std::vector<Mat>> gram;  // gram[j][o] = ∫ e^{aᵀs} c_oᵀ c_o e^{as} ds
  // fourier[j][2·(o·F + f) + c] = ∫ e^{aᵀs} c_oᵀ e_fcᵀ e^{as} ds, e_fc picking the cos (c = 0)
  // or sin (c = 1) state of the f-th harmonic asked for (SetFourier): the Fourier integrals.
  std::vector<std::vector<Mat>> fourier;
  PieceSums<N> part, total;
  std::unique_ptr<RegimeBound> bound;  // built at the first attempt to finish in this regime
};

// The change from state a to b ([θ; θ̇], or [θ; θ̇; z] with `dofs` angles): of the angles as a
// fraction of the largest angle, of the speeds as a fraction of the largest speed, of the LuGre
// bristles likewise; the largest of these.
inline double StateChange(const VectorXd& a, const VectorXd& b, int dofs = -1) {
  const int n = dofs >= 0 ? dofs : static_cast<int>(a.size()) / 2;
  double change = 0.0;
  for (int part = 0; part < 3; ++part) {
    const int size = part < 2 ? n : static_cast<int>(a.size()) - 2 * n;
    if (size <= 0) continue;
    const auto x = a.segment(part * n, size), y = b.segment(part * n, size);
    const double diff = (x - y).cwiseAbs().maxCoeff();
    if (diff > 0)
      change = std::max(change, diff / std::max(x.cwiseAbs().maxCoeff(), y.cwiseAbs().maxCoeff()));
  }
  return change;
}

// Does g cross zero the way `direction` counts (−1 falling, +1 rising, 0 either) from a to b?
inline bool Crosses(double a, double b, int direction) {
  const bool falling = a > 0 && b <= 0, rising = a < 0 && b >= 0;
  return direction < 0 ? falling : direction > 0 ? rising : falling || rising;
}

// Where the cubic Hermite through (0, g0, d0) and (τ, g1, d1) has its first interior extremum.
inline bool InteriorExtremum(double g0, double d0, double g1, double d1, double tau, double* s) {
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

// The common period of the harmonics: 2π/ω over their base order g/q (Network::BaseOrder). 0 if
// there are none, or no base order.
inline double ForcingPeriod(const Network& net, double omega) {
  const auto [g, q] = net.BaseOrder();
  if (g == 0 || !(omega > 0)) return 0.0;
  return 2.0 * 3.14159265358979323846 * static_cast<double>(q) / (g * omega);
}

// N: the size of ζ when known at compile time (fixed-size Eigen products), else Dynamic.
template <int N>
class PiecewiseMarch {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  using R = Regime<N>;

 public:
  PiecewiseMarch(const Network& net, double speed_rpm, double start, double duration, bool finish,
                 double step_scale)
      : system_(net), start_(start), end_(start + duration), finish_(finish), settled_at_(end_) {
    system_.SetSpeed(speed_rpm);
    origin_ = system_.reference_state();
    for (const auto& h : net.harmonics) big_omega_.push_back(h.order * AngularSpeed(speed_rpm));
    h_ = system_.MaxStep(speed_rpm) * step_scale;
    unit_ = h_ / static_cast<double>(kFullStep);
    if (finish_) period_ = ForcingPeriod(net, AngularSpeed(speed_rpm));
    next_period_end_ = period_ > 0 ? period_ : std::numeric_limits<double>::infinity();
    const int no = system_.outputs();
    s1_ = VectorXd::Zero(no);
    s2_ = VectorXd::Zero(no);
  }

  // From `x0` at t = 0 (rest if null) to the window's end. States are deviations
  // x = [θ; θ̇] − [θ_r; 0] from the reference state θ_r (static under the mean torque at the
  // laws' first slopes): a large static twist and a small vibration keep their digits, in the
  // march and in its sums. With TrackMonodromy(), monodromy() is then ∂x(end)/∂x0.
  bool Solve(const VectorXd* x0 = nullptr) {
    const int size = system_.augmented_size(), states = 2 * system_.dofs();
    Vec zeta = Vec::Zero(size);
    if (x0) {
      zeta.head(states) = *x0;
    } else {
      zeta.head(states) = -origin_;
    }
    std::vector<double> y(states);
    ToSystem(zeta, y);
    system_.StartRegime(0.0, y.data());
    FromSystem(y, zeta);
    double t = 0.0;
    SetForcingStates(t, zeta);
    R* regime = &Find();
    if (track_) {  // the start's own projection onto the stuck couplings' constraints first
      const int n = system_.dofs();
      jacobian_.setZero(size, states);
      jacobian_.topLeftCorner(n, n).setIdentity();
      jacobian_.block(n, n, n, n) = system_.VelocityProjection();
    }
    bool after_event = true;  // the start is like an event: functions may start at zero
    bool known = false;       // g0_, d0_ hold the root functions and slopes at ζ
    int quiet = 0;            // steps since the last event or attempt to finish
    while (end_ - t > 0.5 * unit_) {
      if (t >= next_period_end_ - 0.5 * unit_) {
        if (AtPeriodEnd(t, zeta)) {
          known = false;
          continue;
        }
      }
      // (A window longer than 2^kMaxLevels units — 4e6 steps — is walked: units are int64.)
      if (finish_ && quiet++ % kStepsPerProof == 0 &&
          (end_ - t) / unit_ < std::ldexp(1.0, kMaxLevels) && NeverLeaves(*regime, zeta)) {
        FinishInClosedForm(*regime, zeta, t);
        settled_at_ = std::min(settled_at_, t);
        break;
      }
      // The step: h, or what is left to the window's start or end, in whole units.
      double limit = end_ - t;
      if (t < start_ - 0.5 * unit_) limit = start_ - t;
      limit = std::min(limit, next_period_end_ - t);
      const Units units = limit >= h_ ? kFullStep : std::max<Units>(1, std::llround(limit / unit_));
      const bool inside = t >= start_ - 0.5 * unit_;
      if (units == kFullStep) {
        next_.noalias() = regime->e[kLevels] * zeta;
        next_ += zeta;
      } else {
        next_ = Walk(*regime, zeta, units);
      }
      if (!known) {
        g0_.noalias() = regime->roots * zeta;
        d0_.noalias() = regime->roots_rate * zeta;
      }
      g1_.noalias() = regime->roots * next_;
      d1_.noalias() = regime->roots_rate * next_;
      Units event = 0;
      if (!FindEvent(*regime, zeta, units, after_event, &event)) {
        if (track_) AdvanceJacobian(*regime, units);
        if (inside && units == kFullStep) {
          regime->part.Add(kLevels, zeta);
        } else if (inside) {
          Walk(*regime, zeta, units, regime);
        }
        zeta.swap(next_);
        g0_.swap(g1_);
        d0_.swap(d1_);
        known = true;
        t += units == kFullStep ? h_ : static_cast<double>(units) * unit_;
        after_event = false;
        continue;
      }
      if (++events_ > kMaxEvents) return false;
      if (inside)
        for (int i = 0; i < path_.size; ++i) regime->part.Add(path_.level[i], path_.start[i]);
      zeta = event_state_;
      t += static_cast<double>(event) * unit_;
      if (track_)
        for (int i = 0; i < path_.size; ++i) jacobian_ += regime->e[path_.level[i]] * jacobian_;
      const R* before = regime;
      ToSystem(zeta, y);
      system_.Switch(t, y.data(), found_.data());
      FromSystem(y, zeta);
      SetForcingStates(t, zeta);
      regime = &Find();
      if (track_) Saltation(*before, *regime, zeta);
      after_event = true;
      known = false;
      quiet = 0;
    }
    Finish();
    end_state_ = zeta.head(states);
    return true;
  }

  // The same speed, a new window: the regimes' exponentials are kept, the sums and counts
  // start again (a periodic orbit's Newton iterations march the same period again and again).
  void Rewind(double start, double duration) {
    start_ = start, end_ = start + duration, settled_at_ = end_;
    for (auto& [key, r] : cache_) r.part.Clear(), r.total.Clear();
    s1_.setZero(), s2_.setZero(), fourier_.setZero();
    events_ = periods_ = periods_repeated_ = part_periods_ = 0;
    last_end_.reset();
    next_period_end_ = period_ > 0 ? period_ : std::numeric_limits<double>::infinity();
  }
  // Only for a march that walks every step (finish = false): the closed-form finish and the
  // copied periods do not carry it.
  void TrackMonodromy(bool track) { track_ = track; }
  // Before the first Solve(): fourier() then holds ∫ (y_o − r_o)·cos(Ω_h t) and ·sin(Ω_h t)
  // over the window for these harmonics h (indices into the network's harmonics).
  void SetFourier(std::vector<int> harmonics) {
    fourier_harmonics_ = std::move(harmonics);
    fourier_ = MatrixXd::Zero(system_.outputs(), 2 * fourier_harmonics_.size());
  }
  // [output][2f + c]: c = 0 the cos integral, 1 the sin integral of the f-th harmonic asked for.
  const MatrixXd& fourier() const { return fourier_; }
  // The deviation from the origin at the window's end, and its derivative with respect to the
  // start.
  const VectorXd& end_state() const { return end_state_; }
  MatrixXd monodromy() const { return jacobian_.topRows(2 * system_.dofs()); }

  const VectorXd& sum() const { return s1_; }
  const VectorXd& sum_of_squares() const { return s2_; }
  long events() const { return events_; }
  double settled_at() const { return settled_at_; }
  long periods_repeated() const { return periods_repeated_; }
  long regimes() const { return static_cast<long>(cache_.size()); }
  const HybridSystem& system() const { return system_; }

 private:
  // The system's state y = x + origin, and back: only what the system changed (a stick
  // event's velocities) is taken back, so the deviations keep their digits.
  void ToSystem(const Vec& zeta, std::vector<double>& y) {
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = zeta(i) + origin_(i);
    handed_ = y;
  }
  void FromSystem(const std::vector<double>& y, Vec& zeta) const {
    for (std::size_t i = 0; i < y.size(); ++i)
      if (y[i] != handed_[i]) zeta(i) = y[i] - origin_(i);
  }

  // J ← e^{a·units·δ} J, piece by piece (the pieces of one regime commute).
  void AdvanceJacobian(const R& r, Units units) {
    for (int j = static_cast<int>(r.e.size()) - 1; j >= 0; --j)
      if ((units >> j) & 1) jacobian_ += r.e[j] * jacobian_;
  }
  // J ← (I + (f⁺ − f⁻)·nᵀ/(nᵀf⁻)) J at an event at ζ: f = a·ζ before and after, n the gradient
  // of the first event function that fired (simultaneous ones share the time to rounding).
  // A stick event needs no projection beside it: nᵀf⁺ = 0 there, so nᵀJ⁺ = 0.
  void Saltation(const R& before, const R& after, const Vec& zeta) {
    int k = 0;
    while (k < static_cast<int>(found_.size()) && found_[k] == 0) ++k;
    if (k == static_cast<int>(found_.size())) return;
    const Vec f_before = before.a * zeta, f_after = after.a * zeta;
    const double rate = before.roots.row(k).dot(f_before);
    if (rate == 0.0) return;  // a grazing touch: the time does not move to first order
    const Eigen::RowVectorXd n_j = before.roots.row(k) * jacobian_;
    jacobian_.noalias() += ((f_after - f_before) / rate) * n_j;
  }

  // The forcing states from t itself at every event, so they carry no rounding drift.
  void SetForcingStates(double t, Vec& zeta) const {
    const int one = 2 * system_.dofs();
    zeta(one) = 1.0;
    for (std::size_t h = 0; h < big_omega_.size(); ++h) {
      zeta(one + 1 + 2 * h) = std::cos(big_omega_[h] * t);
      zeta(one + 2 + 2 * h) = std::sin(big_omega_[h] * t);
    }
  }

  // At the end of a forcing period: the period's piece sums go into the totals and, if the state
  // repeats (kPeriodicTolerance), so do those of the periods that still fit before the window's
  // start or end, as copies of this one; t then moves past them. True if it did.
  bool AtPeriodEnd(double& t, Vec& zeta) {
    const int states = 2 * system_.dofs();
    ++part_periods_;
    PeriodEnd now{zeta.head(states), system_.RegimeKey(), events_, t >= start_ - 0.5 * unit_,
                  std::numeric_limits<double>::infinity()};
    long copies = 0;
    if (last_end_ && last_end_->key == now.key && last_end_->inside == now.inside) {
      now.change = StateChange(last_end_->state, now.state);
      const double ratio = now.change / last_end_->change;  // 0 if the last was the first
      const bool converged =
          now.change <= kRoundingChange || (std::isfinite(last_end_->change) && ratio < 1.0 &&
                                            now.change / (1.0 - ratio) <= kPeriodicTolerance);
      // Copies need the piece sums of this period alone.
      if (converged && part_periods_ == 1)
        copies = static_cast<long>(
            std::floor(((now.inside ? end_ : start_) - t + 0.5 * unit_) / period_));
    }
    // Far from repeating, the piece sums stay in `part` over several periods (moving them into
    // the totals every period cost as much as the events).
    if (copies > 0 || !(now.change > kTakeBelowChange)) {
      for (auto& [key, r] : cache_) r.total.Take(r.part, 1.0 + static_cast<double>(copies));
      part_periods_ = 0;
    }
    ++periods_;
    if (copies > 0) {
      if (now.inside) settled_at_ = std::min(settled_at_, t);
      events_ += copies * (events_ - last_end_->events);
      periods_ += copies;
      periods_repeated_ += copies;
      t += static_cast<double>(copies) * period_;
      SetForcingStates(t, zeta);
      last_end_.reset();
    } else {
      last_end_ = std::move(now);
    }
    next_period_end_ = static_cast<double>(periods_ + 1) * period_;
    return copies > 0;
  }

  bool NeverLeaves(R& r, const Vec& zeta) {
    if (!r.bound) r.bound = std::make_unique<RegimeBound>(r.a, r.roots, r.constraints);
    return r.bound->NeverLeaves(zeta, r.active);
  }

  // The rest of the window from ζ at t, in this regime, with no event: up to the window's
  // start without sums, then to its end in pieces of up to 2^kMaxLevels units.
  void FinishInClosedForm(R& r, Vec zeta, double t) {
    if (t < start_ - 0.5 * unit_) {
      const Units units = std::llround((start_ - t) / unit_);
      AddLevels(r, units);
      zeta = Walk(r, zeta, units);
      t += static_cast<double>(units) * unit_;
    }
    const Units units = std::llround((end_ - t) / unit_);
    AddLevels(r, units);
    Walk(r, zeta, units, &r);
  }

  // Levels up to the highest piece of `units` (at most 2^kMaxLevels units).
  void AddLevels(R& r, Units units) {
    while (static_cast<int>(r.e.size()) <= kMaxLevels && (units >> r.e.size()) != 0) AddLevel(r);
  }
  // The next level from the last one by doubling: e(2s) = 2e + e², ∫₀^{2s} = ∫₀^s (2I + e),
  // G(2s) = G + (I + e)ᵀ G (I + e).
  void AddLevel(R& r) {
    const int size = system_.augmented_size(), no = system_.outputs();
    const Mat id = Mat::Identity(size, size);
    const Mat e = r.e.back();
    const Mat phi = id + e;
    r.e.push_back(2 * e + e * e);
    r.mean.push_back(r.mean.back() * (2 * id + e));
    std::vector<Mat> gram(no);
    for (int o = 0; o < no; ++o)
      gram[o] = r.gram.back()[o] + phi.transpose() * r.gram.back()[o] * phi;
    r.gram.push_back(std::move(gram));
    std::vector<Mat> fourier(r.fourier.back().size());
    for (std::size_t k = 0; k < fourier.size(); ++k)
      fourier[k] = r.fourier.back()[k] + phi.transpose() * r.fourier.back()[k] * phi;
    r.fourier.push_back(std::move(fourier));
    r.part.AddLevel(size);
    r.total.AddLevel(size);
  }

  R& Find() {
    auto [it, inserted] = cache_.try_emplace(system_.RegimeKey());
    R& r = it->second;
    if (!inserted) return r;
    const HybridSystem::AffineRegime affine = system_.Affine();
    // In the deviation from the origin: ζ = T ζ', T = I but T[y, 1] = origin. The constant's
    // row of a is zero, so a' = T⁻¹aT = aT: the origin moves into the constant's column.
    const int one = 2 * system_.dofs();
    auto shifted = [&](const Eigen::MatrixXd& m) {
      Eigen::MatrixXd out = m;
      out.col(one) += m.leftCols(one) * origin_;
      return out;
    };
    r.a = shifted(affine.a);
    r.roots = shifted(affine.roots);
    r.outputs = shifted(affine.outputs);
    r.constraints = affine.constraints;
    const Mat& a = r.a;
    r.roots_rate = r.roots * a;
    r.directions.resize(system_.roots());
    system_.RootDirections(r.directions.data());
    for (int k = 0; k < system_.roots(); ++k) {
      Eigen::RowVectorXd row = r.roots.row(k);
      row(one) = 0.0;
      if (row.cwiseAbs().maxCoeff() > 0.0) r.active.push_back(k);
    }
    // Level 0 by its Taylor series (‖a‖δ ≈ 1e-10: three terms are exact to rounding), then
    // the others by doubling.
    const int size = system_.augmented_size(), no = system_.outputs();
    const double d = unit_;
    const Mat id = Mat::Identity(size, size);
    const Mat a2 = a * a;
    r.e = {a * d + a2 * (d * d / 2) + a2 * a * (d * d * d / 6)};
    r.mean = {r.outputs * (id * d + a * (d * d / 2) + a2 * (d * d * d / 6))};
    r.gram.assign(1, std::vector<Mat>(no));
    for (int o = 0; o < no; ++o) {
      const Mat q = r.outputs.row(o).transpose() * r.outputs.row(o);
      r.gram[0][o] = q * d + (a.transpose() * q + q * a) * (d * d / 2);
    }
    r.fourier.assign(1, {});
    for (int o = 0; o < no; ++o)
      for (int h : fourier_harmonics_)
        for (int c = 0; c < 2; ++c) {
          Mat q = Mat::Zero(size, size);
          q.col(one + 1 + 2 * h + c) = r.outputs.row(o).transpose();
          r.fourier[0].push_back(q * d + (a.transpose() * q + q * a) * (d * d / 2));
        }
    r.part.AddLevel(size);
    r.total.AddLevel(size);
    while (static_cast<int>(r.e.size()) <= kLevels) AddLevel(r);
    for (int j = 0; j <= kLevels; ++j) r.roots_after.push_back(r.roots + r.roots * r.e[j]);
    return r;
  }

  // ζ after `units` from ζ0, piece by piece (largest first); with `sums`, each piece's start
  // state goes into that regime's sums (the window integrals are taken from them at the end).
  Vec Walk(const R& r, const Vec& z0, Units units, R* sums = nullptr) {
    Vec z = z0;
    for (int j = static_cast<int>(r.e.size()) - 1; j >= 0; --j) {
      if (!((units >> j) & 1)) continue;
      if (sums) sums->part.Add(j, z);
      Advance(r, j, z);
    }
    return z;
  }
  // z ← e^{a·2^j·δ} z.
  void Advance(const R& r, int j, Vec& z) {
    piece_.noalias() = r.e[j] * z;
    z += piece_;
  }

  // The earliest root within the step of the root functions along ζ(s), in units, and which
  // functions have it. False if none crosses in the step.
  bool FindEvent(const R& r, const Vec& z0, Units units, bool after_event, Units* event) {
    const VectorXd &g0 = g0_, &g1 = g1_, &d0 = d0_, &d1 = d1_;
    const double tau = static_cast<double>(units) * unit_;
    const int roots = system_.roots();
    bool any = false;
    Units earliest = units + 1;
    Units walked = -1;  // the interior point walked to last (the stage and gap edges of one
                        // twist share their extremum)
    for (int k : r.active) {
      // Right after an event, a function at zero to rounding (the one of that event) starts at
      // zero: only a crossing after it has left zero counts.
      const double start =
          after_event && std::abs(g0(k)) <= 1e-12 * (std::abs(g1(k)) + std::abs(d0(k)) * tau)
              ? 0.0
              : g0(k);
      // Brackets: the step, or one side of the extremum of the cubic through the end values
      // and slopes (a crossing and back within the step).
      Units lo = 0, hi = units;
      double glo = start, ghi = g1(k);
      bool bracket = Crosses(glo, ghi, r.directions[k]);
      double s_m = 0.0;
      if (!bracket && InteriorExtremum(start, d0(k), g1(k), d1(k), tau, &s_m)) {
        const Units m = std::clamp<Units>(std::llround(s_m / unit_), 1, units - 1);
        if (m != walked) {
          interior_ = Walk(r, z0, m);
          walked = m;
        }
        const double gm = r.roots.row(k).dot(interior_);
        if (Crosses(glo, gm, r.directions[k])) {
          hi = m, ghi = gm, bracket = true;
        } else if (Crosses(gm, ghi, r.directions[k])) {
          lo = m, glo = gm, bracket = true;
        }
      }
      if (!bracket || lo >= earliest) continue;
      if (!any) when_.assign(roots, -1);
      any = true;
      when_[k] = Root(r, k, z0, lo, hi, glo);
      if (when_[k] < earliest) {
        earliest = when_[k];
        std::swap(path_, root_path_);
        event_state_ = root_state_;
      }
    }
    if (!any || earliest > units) return false;
    *event = earliest;
    found_.assign(roots, 0);
    for (int k = 0; k < roots; ++k)
      if (when_[k] >= 0 && when_[k] <= earliest + 1) found_[k] = g0(k) > 0 ? -1 : 1;
    return true;
  }

  // The first unit past the root of function k in (lo, hi] (a bracket: g(lo) before, g(hi)
  // past the crossing), by dyadic descent from lo: one piece of 2^j units after the other,
  // taken while the function is still before the crossing — a row product to test a piece, a
  // matrix–vector product to take it. The pieces taken, with their start states, and the state
  // one unit past the root are left in root_path_ and root_state_ (the walk to the event).
  Units Root(const R& r, int k, const Vec& z0, Units lo, Units hi, double glo) {
    root_path_.Clear();
    Vec& z = root_state_;
    z = z0;
    for (int j = static_cast<int>(r.e.size()) - 1; j >= 0; --j) {
      if (!((lo >> j) & 1)) continue;
      root_path_.Push(j, z);
      Advance(r, j, z);
    }
    for (int j = kLevels; j >= 0; --j) {
      const Units next = lo + (Units{1} << j);
      if (next >= hi) continue;
      const double g = r.roots_after[j].row(k).dot(z);
      if ((g > 0) == (glo > 0) && g != 0) {
        lo = next;
        root_path_.Push(j, z);
        Advance(r, j, z);
      }
    }
    root_path_.Push(0, z);
    Advance(r, 0, z);
    return lo + 1;
  }

  void Finish() {
    const int no = system_.outputs();
    for (auto& [key, r] : cache_) {
      r.total.Take(r.part, 1.0);
      for (std::size_t j = 0; j < r.e.size(); ++j) {
        if (!r.total.used[j]) continue;
        s1_ += r.mean[j] * r.total.sum[j];
        for (int o = 0; o < no; ++o) s2_(o) += r.gram[j][o].cwiseProduct(r.total.outer[j]).sum();
        for (Eigen::Index k = 0; k < fourier_.size(); ++k)
          fourier_(k / fourier_.cols(), k % fourier_.cols()) +=
              r.fourier[j][k].cwiseProduct(r.total.outer[j]).sum();
      }
    }
  }

  HybridSystem system_;
  double start_, end_, h_, unit_;
  bool finish_;
  double settled_at_;
  // The forcing's period (0: none, or walking every step) and the last period's end.
  struct PeriodEnd {
    VectorXd state;  // [θ; θ̇]
    std::vector<int> key;
    long events;
    bool inside;
    double change;  // from the period's start
  };
  double period_ = 0.0, next_period_end_;
  long periods_ = 0, periods_repeated_ = 0;
  long part_periods_ = 0;  // forcing periods whose piece sums are in the regimes' `part`
  std::optional<PeriodEnd> last_end_;
  std::vector<double> big_omega_;
  std::map<std::vector<int>, R> cache_;
  VectorXd s1_, s2_;
  std::vector<int> fourier_harmonics_;
  MatrixXd fourier_;  // outputs × 2·fourier_harmonics_
  long events_ = 0;
  bool track_ = false;
  Eigen::Matrix<double, N, Eigen::Dynamic> jacobian_;  // ∂ζ/∂y0
  VectorXd end_state_;
  VectorXd origin_;             // [θ_r; 0]: the states are deviations from it
  std::vector<double> handed_;  // the system state last handed to the system (ToSystem)
  // Scratch of the step loop: the next state, root functions and slopes at both ends.
  Vec next_, piece_, interior_;
  // The walk to the event found last: its pieces (level, start state) and the state after them.
  PiecePath<N> path_, root_path_;
  Vec event_state_, root_state_;
  VectorXd g0_, g1_, d0_, d1_;
  std::vector<Units> when_;
  std::vector<int> found_;
};

// solve(std::integral_constant<int, N>()) with N the size of ζ = [θ; θ̇; 1; cos, sin per
// harmonic] for the common small networks (fixed-size Eigen products), else Eigen::Dynamic.
// Sanitized builds take Dynamic alone: the march's code is the same template, and the fixed
// sizes' unrolled products took two minutes of each instrumented compile.
template <class Solve>
void DispatchOnStateSize(const Network& net, Solve&& solve) {
#ifdef TORSION_SANITIZED
  (void)net;
  solve(std::integral_constant<int, Eigen::Dynamic>());
#else
  switch (2 * net.dofs() + 1 + 2 * static_cast<int>(net.harmonics.size())) {
    case 5: solve(std::integral_constant<int, 5>()); break;
    case 7: solve(std::integral_constant<int, 7>()); break;
    case 9: solve(std::integral_constant<int, 9>()); break;
    case 11: solve(std::integral_constant<int, 11>()); break;
    default: solve(std::integral_constant<int, Eigen::Dynamic>()); break;
  }
#endif
}

}  // namespace torsion::internal
