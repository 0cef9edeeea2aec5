#include "torsion/frequency_response.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "solvers/nonlinear/floquet.hpp"
#include "solvers/nonlinear/piecewise_march.hpp"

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
// Φ' − I is singular along a family of orbits when its singular value is below this fraction of
// its largest (a stuck coupling's multiplier is 1 to rounding).
constexpr double kFamilyRank = 1e-10;

// One forcing period marched exactly from x at a speed: the end state, and on request the
// monodromy and the period's statistics.
template <int N>
class PeriodMap {
 public:
  explicit PeriodMap(const Network& net) : net_(net) {}

  bool Run(double rpm, const VectorXd& x, bool monodromy) {
    const double period = internal::ForcingPeriod(net_, AngularSpeed(rpm));
    if (!(period > 0)) return false;
    if (!march_ || rpm != rpm_) {
      march_.emplace(net_, rpm, 0.0, period, /*finish=*/false, 1.0);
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
  int iterations = 0;
};

template <int N>
class Continuation {
 public:
  Continuation(const Network& net, const ContinuationOptions& options)
      : map_(net),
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
    while (static_cast<int>(out.points.size()) < options_.max_points) {
      const VectorXd w = scale_.Weights();
      const VectorXd y = w.cwiseProduct(point->z);
      std::optional<Converged> next;
      if (ds >= kMinStep) {
        const VectorXd guess = (y + ds * point->tangent).cwiseQuotient(w);
        next = Correct(guess, point->tangent, point->tangent, w);
      }
      if (!next || next->tangent.dot(point->tangent) < kMinTangentCosine) {
        if (ds < kMinStep) {
          out.ended = "the branch could not be followed beyond " +
                      std::to_string(point->z(2 * n_)) + " rpm";
          return out;
        }
        ds /= 2;
        continue;
      }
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
      // Converged: the orbit's own period once more, for its monodromy and statistics.
      Converged c;
      c.z = z;
      c.iterations = it;
      if (!(z(m) > 0) || !map_.Run(z(m), z.head(m), true)) return std::nullopt;
      c.monodromy = map_.monodromy();
      c.stats = map_.stats();
      if (!map_.SpeedDerivative(z(m), z.head(m), &speed_derivative)) return std::nullopt;
      const MatrixXd t = Bordered(c.monodromy, speed_derivative, w, previous);
      VectorXd unit = VectorXd::Zero(t.rows());
      unit(m) = 1.0;
      c.tangent = t.completeOrthogonalDecomposition().solve(unit);
      if (!c.tangent.allFinite() || c.tangent.norm() == 0) return std::nullopt;
      c.tangent.normalize();
      if (c.tangent.dot(previous) < 0) c.tangent = -c.tangent;
      return c;
    }
    return std::nullopt;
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

  void Append(Converged& c, const Converged* before, FrequencyResponse* out) {
    const int m = 2 * n_;
    const Eigen::VectorXcd mu = c.monodromy.eigenvalues();
    ResponsePoint p;
    p.speed_rpm = c.z(m);
    p.stats = c.stats;
    p.floquet_max = internal::ElasticFloquetMax(c.monodromy, rigid_);
    p.stable = p.floquet_max <= 1.0 + internal::kStableMargin;
    p.newton_iterations = c.iterations;
    int below_minus_one = 0;
    for (const auto& v : mu) below_minus_one += std::abs(v.imag()) <= 1e-9 && v.real() < -1.0;
    if (before) {
      p.period_doubling = below_minus_one != below_minus_one_;
      // The speed turns where the tangent's speed component changes sign.
      if (c.tangent(m) * before->tangent(m) < 0) {
        p.fold = true;
        out->folds.push_back(LocateFold(*before, c, static_cast<int>(out->points.size())));
      }
    }
    below_minus_one_ = below_minus_one;
    out->points.push_back(std::move(p));
    // The scale grows with the orbits (the tangent is rescaled with it).
    const VectorXd w_before = scale_.Weights();
    scale_.Include(c.z.head(m));
    const VectorXd w_after = scale_.Weights();
    if (w_after != w_before) {
      c.tangent = c.tangent.cwiseQuotient(w_before).cwiseProduct(w_after).normalized();
    }
  }

  // Between two points whose tangents' speed components have opposite signs: the point of the
  // branch where that component is zero, by regula falsi (Illinois) on the arclength from `a`
  // (each trial a corrector solve on the plane at that distance along a's tangent).
  Fold LocateFold(const Converged& a, const Converged& b, int after) {
    const int m = 2 * n_;
    const VectorXd w = scale_.Weights();
    const VectorXd y = w.cwiseProduct(a.z);
    double s_lo = 0.0, f_lo = a.tangent(m);
    double s_hi = a.tangent.dot(w.cwiseProduct(b.z) - y), f_hi = b.tangent(m);
    std::optional<Converged> found;
    int side = 0;
    for (int it = 0; it < kMaxFoldIterations && s_hi - s_lo > kFoldTolerance * s_hi; ++it) {
      const double s = s_hi - f_hi * (s_hi - s_lo) / (f_hi - f_lo);
      std::optional<Converged> trial =
          Correct((y + s * a.tangent).cwiseQuotient(w), a.tangent, a.tangent, w);
      if (!trial) break;  // the last trial (or b) stands
      found = std::move(trial);
      const double f = found->tangent(m);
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
    Fold fold;
    fold.after_point = after;
    const Converged& at = found ? *found : b;
    fold.speed_rpm = at.z(m);
    fold.stats = at.stats;
    return fold;
  }

  PeriodMap<N> map_;
  ContinuationOptions options_;
  int n_;
  MatrixXd rigid_;  // the rigid states of free parts, left out of the multipliers
  Scale scale_;
  int below_minus_one_ = 0;  // real multipliers below −1 at the last point
};

}  // namespace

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
  FrequencyResponse out;
  internal::DispatchOnStateSize(net, [&](auto size_tag) {
    Continuation<decltype(size_tag)::value> continuation(net, options);
    out = continuation.Trace();
  });
  return out;
}

}  // namespace torsion
