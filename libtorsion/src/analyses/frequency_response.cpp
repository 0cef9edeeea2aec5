#include "torsion/frequency_response.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "solvers/nonlinear/floquet.hpp"
#include "solvers/nonlinear/piecewise_march.hpp"
#include "torsion/error.hpp"
#include "torsion/order_response.hpp"

namespace torsion {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The corrector stops when its step is this small in the scaled unknowns (the state over the
// largest orbit met so far, the speed over the range).
constexpr double kCorrectorTolerance = 1e-10;
constexpr int kMaxCorrectorIterations = 12;
// Arclength steps in the scaled unknowns: at most 1% of the range (a smooth curve).
constexpr double kFirstStep = 0.005, kMaxStep = 0.01, kMinStep = 1e-7;
// A step whose tangent turns by more than this (cosine) is retried shorter: it may have jumped
// to another part of the branch.
constexpr double kMinTangentCosine = 0.8;
// The speed's relative step for the period map's derivative by central differences.
constexpr double kSpeedDifference = 1e-6;
// A fold is located to this fraction of the step that brackets it.
constexpr double kFoldTolerance = 1e-10;
constexpr int kMaxFoldIterations = 60;
// Over a corner of the branch: at most this many periods marched, until the state repeats to
// kCornerRepeat, then as many Newton iterations at the fixed speed.
constexpr int kCornerPeriods = 500;
constexpr double kCornerRepeat = 1e-9;
constexpr int kCornerNewtonIterations = 40;
// A multiplier is real when its imaginary part is below this fraction of its modulus.
constexpr double kRealMultiplier = 1e-9;
// Φ' − I is singular along a family of orbits when its singular value is below this fraction of
// its largest (a stuck coupling's multiplier is 1 to rounding).
constexpr double kFamilyRank = 1e-10;

// The index of each order's harmonic in the network (WithOrders has one for each).
std::vector<int> Harmonics(const Network& net, const std::vector<double>& orders) {
  std::vector<int> out;
  for (double q : orders)
    for (std::size_t h = 0; h < net.harmonics.size(); ++h)
      if (net.harmonics[h].order == q) {
        out.push_back(static_cast<int>(h));
        break;
      }
  return out;
}

// One forcing period marched exactly from x at a speed: the end state, and on request the
// monodromy and the period's statistics.
template <int N>
class PeriodMap {
 public:
  // `fourier`: the harmonics whose orders' parts each period's march gives too (parts()).
  PeriodMap(const Network& net, std::vector<int> fourier)
      : net_(net), fourier_(std::move(fourier)) {}

  bool Run(double rpm, const VectorXd& x, bool monodromy) {
    const double period = internal::ForcingPeriod(net_, AngularSpeed(rpm));
    if (!(period > 0)) return false;
    if (!march_ || rpm != rpm_) {
      // A network that follows the speed (pendulums, tabled torques, an engine's oscillating
      // masses) at this one: so the speed derivative carries its change too.
      march_.reset();
      if (net_.SpeedDependent()) at_speed_ = net_.AtSpeed(rpm);
      march_.emplace(net_.SpeedDependent() ? *at_speed_ : net_, rpm, 0.0, period,
                     /*finish=*/false, 1.0);
      if (!fourier_.empty()) march_->SetFourier(fourier_);
      rpm_ = rpm;
    } else {
      march_->Rewind(0.0, period);
    }
    period_ = period;
    march_->TrackMonodromy(monodromy);
    return march_->Solve(&x) && march_->end_state().allFinite();
  }
  const VectorXd& end() const { return march_->end_state(); }
  MatrixXd monodromy() const { return march_->monodromy(); }
  std::vector<SignalStats> stats() const {
    const auto& reference = march_->system().reference();
    std::vector<SignalStats> out(march_->system().outputs());
    for (std::size_t o = 0; o < out.size(); ++o)
      out[o] = StatsFromMoments(reference(o), march_->sum()(o) / period_,
                                march_->sum_of_squares()(o) / period_);
    return out;
  }
  // outputs × orders: the period's Fourier coefficients Y = (2/P)·∫(y − r)·e^{−iωt} dt, whose
  // part is Re(Y·e^{iωt}) (as the orbit's order response).
  Eigen::MatrixXcd parts() const {
    const MatrixXd& f = march_->fourier();
    Eigen::MatrixXcd y(f.rows(), fourier_.size());
    for (Eigen::Index o = 0; o < y.rows(); ++o)
      for (Eigen::Index h = 0; h < y.cols(); ++h)
        y(o, h) = std::complex<double>(f(o, 2 * h), -f(o, 2 * h + 1)) * (2.0 / period_);
    return y;
  }
  // ∂(Φ(x) − x)/∂rpm by central differences (the forcing and the period both change).
  bool SpeedDerivative(double rpm, const VectorXd& x, VectorXd* derivative) {
    const double h = kSpeedDifference * rpm;
    if (!Run(rpm + h, x, false)) return false;
    const VectorXd up = end();
    if (!Run(rpm - h, x, false)) return false;
    *derivative = (up - end()) / (2 * h);
    return derivative->allFinite();
  }

 private:
  const Network& net_;
  std::vector<int> fourier_;
  std::optional<Network> at_speed_;  // net_ at rpm_ when it follows the speed
  std::optional<internal::PiecewiseMarch<N>> march_;
  double rpm_ = 0.0, period_ = 0.0;
};

// The branch's unknowns z = (x, rpm) in scaled form y = W z: the angles over the largest angle
// of the orbits met so far, the speeds likewise, the speed over the range.
struct Scale {
  int n = 0;
  double angle = 0.0, speed = 0.0, range = 1.0;
  void Include(const VectorXd& x) {
    angle = std::max(angle, x.head(n).cwiseAbs().maxCoeff());
    speed = std::max(speed, x.tail(n).cwiseAbs().maxCoeff());
  }
  VectorXd Weights() const {
    VectorXd w(2 * n + 1);
    w.head(n).setConstant(1.0 / (angle > 0 ? angle : 1.0));
    w.segment(n, n).setConstant(1.0 / (speed > 0 ? speed : 1.0));
    w(2 * n) = 1.0 / range;
    return w;
  }
};

VectorXd Join(const VectorXd& x, double rpm) {
  VectorXd z(x.size() + 1);
  z << x, rpm;
  return z;
}

struct Converged {
  VectorXd z;        // (x, rpm)
  VectorXd tangent;  // unit, scaled, along the branch
  MatrixXd monodromy;
  std::vector<SignalStats> stats;
  Eigen::MatrixXcd order_parts;  // outputs × ContinuationOptions::orders
  int iterations = 0;
  bool family = false;  // one of a family of orbits at its speed (a coupling stuck all period)
  Eigen::VectorXcd multipliers;  // of the elastic motion, largest modulus first
};

template <int N>
class Continuation {
 public:
  Continuation(const Network& net, const ContinuationOptions& options)
      : map_(net, Harmonics(net, options.orders)),
        options_(options),
        n_(net.dofs()),
        rigid_(internal::RigidStates(net, 2 * net.dofs())) {
    scale_.n = n_;
    scale_.range = options.to_rpm - options.from_rpm;
  }

  FrequencyResponse Trace() {
    FrequencyResponse out;
    const double up = options_.to_rpm > options_.from_rpm ? 1.0 : -1.0;
    VectorXd along = VectorXd::Zero(2 * n_ + 1);
    along(2 * n_) = up;
    std::optional<Converged> point = StartPoint(along);
    if (!point) {
      out.ended = "no period-1 orbit found at the first speed";
      return out;
    }
    Append(*point, nullptr, &out);
    if (options_.on_point) options_.on_point(out.points.back());
    double ds = kFirstStep;
    // The orbit of the shortest step whose tangent turned too far: where every step turns, the
    // branch has a corner (a friction coupling stuck all period begins to slip: the family of
    // stuck orbits ends at its edge), and the branch goes on from that orbit.
    std::optional<Converged> turned;
    while (static_cast<int>(out.points.size()) < options_.max_points) {
      const VectorXd w = scale_.Weights();
      const VectorXd y = w.cwiseProduct(point->z);
      std::optional<Converged> next;
      if (ds >= kMinStep) {
        const VectorXd guess = (y + ds * point->tangent).cwiseQuotient(w);
        next = Correct(guess, point->tangent, point->tangent, w);
      }
      if (next && next->tangent.dot(point->tangent) < kMinTangentCosine) {
        turned = std::move(next);
        next.reset();
      }
      bool corner = false;
      if (!next && (ds < kMinStep || point->family)) {
        // The family's edge at once (halving the step only walks up to it).
        if (turned && ds < kMinStep) {
          next = std::move(turned);
        } else {
          next = StepOverCorner(*point, along, w, ds);
        }
        turned.reset();
        corner = bool(next);
      }
      if (!next) {
        if (ds < kMinStep) {
          out.ended =
              "the branch could not be followed beyond " + ShortestText(point->z(2 * n_)) + " rpm";
          return out;
        }
        ds /= 2;
        continue;
      }
      turned.reset();
      const double rpm = next->z(2 * n_);
      if ((rpm - options_.to_rpm) * up > 0) {  // past the end: the orbit at the end itself
        const double t = (options_.to_rpm - point->z(2 * n_)) / (rpm - point->z(2 * n_));
        const VectorXd guess = point->z + t * (next->z - point->z);
        std::optional<Converged> last = Correct(guess, along, point->tangent, w);
        if (!last) {
          out.ended = "no orbit at the range's end";
          return out;
        }
        Append(*last, &*point, &out);
        out.complete = true;
        return out;
      }
      if ((rpm - options_.from_rpm) * up < 0) {
        Append(*next, &*point, &out);
        out.ended = "the branch turned back out of the range, below its first speed";
        return out;
      }
      Append(*next, &*point, &out);
      if (options_.on_point) options_.on_point(out.points.back());
      if (next->iterations <= 3) ds = std::min(1.5 * ds, kMaxStep);
      if (next->iterations >= 7) ds /= 2;
      if (corner) ds = std::max(ds, kFirstStep / 10);  // past the corner: smooth again
      point = std::move(next);
    }
    out.ended = "stopped after " + std::to_string(options_.max_points) + " points";
    return out;
  }

 private:
  // The orbit at the first speed: Newton from the static state, or from the motion settled over 200
  // periods if that fails.
  std::optional<Converged> StartPoint(const VectorXd& along) {
    VectorXd x = VectorXd::Zero(2 * n_);
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (attempt == 1) {
        for (int p = 0; p < 200; ++p) {
          if (!map_.Run(options_.from_rpm, x, false)) return std::nullopt;
          x = map_.end();
        }
      }
      scale_.Include(x);
      if (!map_.Run(options_.from_rpm, x, false)) return std::nullopt;
      scale_.Include(map_.end());
      const VectorXd w = scale_.Weights();
      if (auto c = Correct(Join(x, options_.from_rpm), along, along, w)) return c;
    }
    return std::nullopt;
  }

  // Where the corrector fails at every step length, the branch may have a corner that it cannot
  // bend around: a coupling stuck all period leaves a family of orbits, and where its members
  // begin to slip only the family's edge goes on (the corrector holds the family coordinate,
  // and Newton's minimum-norm step does not move along it). There, the motion a little further
  // on at a fixed speed, marched until it repeats (the slip finds its own offset), its orbit by
  // Newton, and the branch's tangent from it.
  std::optional<Converged> StepOverCorner(const Converged& from, const VectorXd& along,
                                          const VectorXd& w, double ds) {
    const int m = 2 * n_;
    const double direction = from.tangent(m) >= 0 ? 1.0 : -1.0;
    for (const double fraction : {std::max(ds, 1e-5), 1e-4, 1e-3, 1e-2, 3e-2}) {
      const double rpm = from.z(m) + direction * fraction * std::abs(scale_.range);
      VectorXd x = from.z.head(m);
      bool repeats = false;
      for (int p = 0; p < kCornerPeriods && !repeats; ++p) {
        if (!map_.Run(rpm, x, false)) return std::nullopt;
        repeats = internal::StateChange(x, map_.end(), n_) <= kCornerRepeat;
        x = map_.end();
      }
      if (auto c = Correct(Join(x, rpm), along, from.tangent, w)) return c;
      // Where the orbit grazes a switch (a stuck coupling about to slip) the period map has a
      // kink the bordered corrector stalls at: Newton at the fixed speed, as the grid sweep.
      if (repeats || FixedSpeedNewton(rpm, x)) return Finish(Join(x, rpm), 0, from.tangent, w);
    }
    return std::nullopt;
  }

  // Newton on Φ(x) − x at one speed from x: minimum-norm steps, halved until the residual falls
  // (the grid sweep's, periodic_orbit.cpp); true with x the orbit.
  bool FixedSpeedNewton(double rpm, VectorXd& x) {
    if (!map_.Run(rpm, x, true)) return false;
    VectorXd residual = map_.end() - x;
    MatrixXd jacobian = map_.monodromy();
    for (int it = 0; it < kCornerNewtonIterations; ++it) {
      const MatrixXd lhs = jacobian - MatrixXd::Identity(x.size(), x.size());
      const VectorXd step = lhs.completeOrthogonalDecomposition().solve(-residual);
      if (!step.allFinite()) return false;
      if (internal::StateChange(x, x + step, n_) <= kCorrectorTolerance) return true;
      bool reduced = false;
      for (int h = 0; h <= 8 && !reduced; ++h) {
        const VectorXd trial = x + std::ldexp(1.0, -h) * step;
        if (!map_.Run(rpm, trial, true)) continue;
        const VectorXd trial_residual = map_.end() - trial;
        reduced = trial_residual.norm() < residual.norm();
        if (reduced) x = trial, residual = trial_residual, jacobian = map_.monodromy();
      }
      if (!reduced) return false;
    }
    return false;
  }

  // Newton on [Φ(x; rpm) − x; constraintᵀ(y − y_guess)] = 0 from the guess (y = w∘z), then the
  // branch's tangent there, oriented along `previous`.
  std::optional<Converged> Correct(const VectorXd& guess, const VectorXd& constraint,
                                   const VectorXd& previous, const VectorXd& w) {
    const int m = 2 * n_;
    VectorXd z = guess;
    const VectorXd y_guess = w.cwiseProduct(guess);
    VectorXd speed_derivative;
    for (int it = 1; it <= kMaxCorrectorIterations; ++it) {
      const VectorXd x = z.head(m);
      const double rpm = z(m);
      if (!(rpm > 0) || !map_.Run(rpm, x, true)) return std::nullopt;
      const VectorXd residual = map_.end() - x;
      const MatrixXd monodromy = map_.monodromy();
      if (!map_.SpeedDerivative(rpm, x, &speed_derivative)) return std::nullopt;
      const MatrixXd a = Bordered(monodromy, speed_derivative, w, constraint);
      // The constraint, and no move along a family of orbits, from the guess.
      const int extra = static_cast<int>(a.rows()) - m;
      VectorXd rhs(a.rows());
      rhs.head(m) = -residual;
      rhs.tail(extra) = -a.bottomRows(extra) * (w.cwiseProduct(z) - y_guess);
      const VectorXd step = a.completeOrthogonalDecomposition().solve(rhs);
      if (!step.allFinite()) return std::nullopt;
      z += step.cwiseQuotient(w);
      if (step.cwiseAbs().maxCoeff() > kCorrectorTolerance) continue;
      return Finish(z, it, previous, w);
    }
    return std::nullopt;
  }

  // The converged orbit z = (x, rpm): its own period once more, for its monodromy and
  // statistics, and the branch's tangent there, oriented along `previous`.
  std::optional<Converged> Finish(const VectorXd& z, int iterations, const VectorXd& previous,
                                  const VectorXd& w) {
    const int m = 2 * n_;
    Converged c;
    c.z = z;
    c.iterations = iterations;
    VectorXd speed_derivative;
    if (!(z(m) > 0) || !map_.Run(z(m), z.head(m), true)) return std::nullopt;
    c.monodromy = map_.monodromy();
    c.multipliers = internal::ElasticMultipliers(c.monodromy, rigid_);
    c.stats = map_.stats();
    c.order_parts = map_.parts();
    if (!map_.SpeedDerivative(z(m), z.head(m), &speed_derivative)) return std::nullopt;
    const MatrixXd t = Bordered(c.monodromy, speed_derivative, w, previous);
    c.family = t.rows() > m + 1;
    VectorXd unit = VectorXd::Zero(t.rows());
    unit(m) = 1.0;
    c.tangent = t.completeOrthogonalDecomposition().solve(unit);
    if (!c.tangent.allFinite() || c.tangent.norm() == 0) return std::nullopt;
    c.tangent.normalize();
    if (c.tangent.dot(previous) < 0) c.tangent = -c.tangent;
    return c;
  }

  // [(Φ' − I)·W⁻¹, ∂R/∂rpm / w_rpm; rowᵀ; family rows] in the scaled unknowns. A coupling
  // stuck all period leaves a family of orbits at one speed (Φ' − I singular along it, μ = 1):
  // the branch is followed across the family, not along it (a row vᵀ per direction v in which
  // Φ' − I vanishes).
  MatrixXd Bordered(const MatrixXd& monodromy, const VectorXd& speed_derivative, const VectorXd& w,
                    const VectorXd& row) const {
    const int m = 2 * n_;
    const MatrixXd scaled =
        (monodromy - MatrixXd::Identity(m, m)) * w.head(m).cwiseInverse().asDiagonal();
    const Eigen::JacobiSVD<MatrixXd> svd(scaled, Eigen::ComputeFullV);
    const VectorXd& sigma = svd.singularValues();
    int family = 0;
    while (family < m && sigma(m - 1 - family) <= kFamilyRank * sigma(0)) ++family;
    MatrixXd a = MatrixXd::Zero(m + 1 + family, m + 1);
    a.topLeftCorner(m, m) = scaled;
    a.topRightCorner(m, 1) = speed_derivative / w(m);
    a.row(m) = row.transpose();
    for (int k = 0; k < family; ++k)
      a.block(m + 1 + k, 0, 1, m) = svd.matrixV().col(m - 1 - k).transpose();
    return a;
  }

  // The point of a converged orbit.
  ResponsePoint PointOf(const Converged& c) const {
    const int m = 2 * n_;
    ResponsePoint p;
    p.speed_rpm = c.z(m);
    p.stats = c.stats;
    p.start = c.z.head(m);
    p.order_parts = c.order_parts;
    const Eigen::VectorXcd& mu = c.multipliers;
    p.floquet_max = mu.size() ? std::abs(mu(0)) : 0.0;
    for (Eigen::Index k = 0; k < std::min<Eigen::Index>(mu.size(), kShownMultipliers); ++k)
      p.multipliers.push_back(mu(k));
    p.stable = p.floquet_max <= 1.0 + internal::kStableMargin;
    p.newton_iterations = c.iterations;
    return p;
  }

  void Append(Converged& c, const Converged* before, FrequencyResponse* out) {
    const int m = 2 * n_;
    ResponsePoint p = PointOf(c);
    const int after = static_cast<int>(out->points.size());
    if (before) {
      using Kind = Bifurcation::Kind;
      // The speed turns where the tangent's speed component changes sign; a multiplier crosses
      // where its test function does.
      p.fold = c.tangent(m) * before->tangent(m) < 0;
      p.period_doubling =
          (Test(Kind::kPeriodDoubling, c) > 0) != (Test(Kind::kPeriodDoubling, *before) > 0);
      p.neimark_sacker =
          (Test(Kind::kNeimarkSacker, c) > 0) != (Test(Kind::kNeimarkSacker, *before) > 0);
      for (const auto& [kind, crossed] :
           {std::pair{Kind::kFold, p.fold}, std::pair{Kind::kPeriodDoubling, p.period_doubling},
            std::pair{Kind::kNeimarkSacker, p.neimark_sacker}})
        if (crossed) out->bifurcations.push_back(Locate(kind, *before, c, after));
    }
    out->points.push_back(std::move(p));
    // The scale grows with the orbits (the tangent is rescaled with it).
    const VectorXd w_before = scale_.Weights();
    scale_.Include(c.z.head(m));
    const VectorXd w_after = scale_.Weights();
    if (w_after != w_before) {
      c.tangent = c.tangent.cwiseQuotient(w_before).cwiseProduct(w_after).normalized();
    }
  }

  // The test function that changes sign at a bifurcation of this kind: the tangent's speed
  // component (fold); |μ| − 1 of the most negative real multiplier (period doubling; −1 if
  // there is none), of the largest complex pair (Neimark–Sacker; −1 if none).
  double Test(Bifurcation::Kind kind, const Converged& c) const {
    if (kind == Bifurcation::Kind::kFold) return c.tangent(2 * n_);
    double g = -1.0;
    for (const auto& v : c.multipliers) {
      const bool real = std::abs(v.imag()) <= kRealMultiplier * std::max(1.0, std::abs(v));
      if (kind == Bifurcation::Kind::kPeriodDoubling && real && v.real() < 0)
        g = std::max(g, -v.real() - 1.0);
      if (kind == Bifurcation::Kind::kNeimarkSacker && !real) g = std::max(g, std::abs(v) - 1.0);
    }
    return g;
  }

  // Between two points whose test functions have opposite signs: the point of the branch where
  // it is zero, by regula falsi (Illinois) on the arclength from `a` (each trial a corrector
  // solve on the plane at that distance along a's tangent).
  Bifurcation Locate(Bifurcation::Kind kind, const Converged& a, const Converged& b, int after) {
    const VectorXd w = scale_.Weights();
    const VectorXd y = w.cwiseProduct(a.z);
    double s_lo = 0.0, f_lo = Test(kind, a);
    double s_hi = a.tangent.dot(w.cwiseProduct(b.z) - y), f_hi = Test(kind, b);
    std::optional<Converged> found;
    int side = 0;
    for (int it = 0;
         it < kMaxFoldIterations && s_hi - s_lo > kFoldTolerance * s_hi && (f_lo > 0) != (f_hi > 0);
         ++it) {
      const double s = s_hi - f_hi * (s_hi - s_lo) / (f_hi - f_lo);
      std::optional<Converged> trial =
          Correct((y + s * a.tangent).cwiseQuotient(w), a.tangent, a.tangent, w);
      if (!trial) break;  // the last trial (or b) stands
      found = std::move(trial);
      const double f = Test(kind, *found);
      if (f == 0.0) break;
      if ((f > 0) == (f_lo > 0)) {
        s_lo = s, f_lo = f;
        if (side == -1) f_hi /= 2;
        side = -1;
      } else {
        s_hi = s, f_hi = f;
        if (side == 1) f_lo /= 2;
        side = 1;
      }
    }
    Bifurcation out;
    out.kind = kind;
    out.after_point = after;
    out.at = PointOf(found ? *found : b);
    return out;
  }

  PeriodMap<N> map_;
  ContinuationOptions options_;
  int n_;
  MatrixXd rigid_;  // the rigid states of free parts, left out of the multipliers
  Scale scale_;
};

}  // namespace

std::string Bifurcation::Name() const {
  switch (kind) {
    case Kind::kFold: return "fold";
    case Kind::kPeriodDoubling: return "period_doubling";
    case Kind::kNeimarkSacker: return "neimark_sacker";
  }
  return "";
}

std::vector<Bifurcation> FrequencyResponse::Of(Bifurcation::Kind kind) const {
  std::vector<Bifurcation> out;
  for (const auto& b : bifurcations)
    if (b.kind == kind) out.push_back(b);
  return out;
}

FrequencyResponse TraceFrequencyResponse(const Network& net, const ContinuationOptions& options) {
  if (net.Physics() == NetworkPhysics::kSmooth)
    throw std::invalid_argument(
        "continuation shoots on the exact flow of piecewise-linear laws (stages, backlash, "
        "Coulomb friction); tanh and LuGre friction have none");
  if (!(internal::ForcingPeriod(net, AngularSpeed(options.from_rpm)) > 0))
    throw std::invalid_argument(
        "continuation follows a periodic orbit: the forcing orders have no common period");
  if (!(options.from_rpm > 0) || !(options.to_rpm > 0) || options.from_rpm == options.to_rpm)
    throw std::invalid_argument("continuation needs a speed range of positive speeds");
  if (const std::string why = WhyNoOrderResponse(net, options.orders); !why.empty())
    throw std::invalid_argument(why);
  // An order no torque excites (a superharmonic): a zero torque of that order, so that the
  // march carries its oscillator.
  const Network with = WithOrders(net, options.orders);
  FrequencyResponse out;
  internal::DispatchOnStateSize(with, [&](auto size_tag) {
    Continuation<decltype(size_tag)::value> continuation(with, options);
    out = continuation.Trace();
  });
  return out;
}

}  // namespace torsion
