#include "refine/front_refinement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <stdexcept>

#include "torsion/distributed.hpp"
#include "torsion/parallel.hpp"
#include "torsion/pareto.hpp"

namespace torsion {
namespace {

// First-order optimality of a refined point: the gradient of the objective, reduced onto
// a·x = level when there is one (x_e carries the level: g_j − g_e·a_j/a_e), projected on the
// box (at a bound only the part pointing into the box counts), as max_j |g_j|·range_j / F —
// how much F could still fall, as a fraction, along one variable's whole range. NaN if the
// Jacobian fails.
double Optimality(const Problem& problem, const ParetoPoint& p, const std::vector<double>& a,
                  std::optional<double> level, const RefineOptions& options,
                  Problem::Workspace* workspace, RefineCounts* counts) {
  const int d = problem.dimension(), terms = problem.term_count(options.objective);
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  std::vector<double> t(terms), jacobian(static_cast<std::size_t>(terms) * d), g(d, 0.0);
  ++counts->jacobians;
  if (!problem.EvaluateTermsJacobian(p.x.data(), options.objective, t.data(), jacobian.data(),
                                     workspace))
    return std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < terms; ++i)
    for (int j = 0; j < d; ++j) g[j] += jacobian[static_cast<std::size_t>(i) * d + j];
  const int e = level ? LevelVariable(p.x, a, lo, hi) : -1;
  double worst = 0;
  for (int j = 0; j < d; ++j) {
    const double range = hi[j] - lo[j];
    if (j == e || !(range > 0)) continue;
    double gj = e >= 0 ? g[j] - g[e] * a[j] / a[e] : g[j];
    if (p.x[j] <= lo[j] + 1e-9 * range) gj = std::min(gj, 0.0);
    if (p.x[j] >= hi[j] - 1e-9 * range) gj = std::max(gj, 0.0);
    worst = std::max(worst, std::abs(gj) * range);
  }
  return worst / std::max(p.f[options.objective], 1e-300);
}

// The ε-constraint refinement of one front point: kept only if no worse in both objectives.
ParetoPoint RefineOne(const Problem& problem, const ParetoPoint& point,
                      const AffineForm& constraint, const RefineOptions& options,
                      const LocalSolver& solve, bool residuals, Problem::Workspace* workspace,
                      RefineCounts* counts) {
  if (options.stop && options.stop()) return {point.x, point.f, false};
  const LocalTask task{&point.x, point.f[options.objective], point.f[options.constraint]};
  auto candidate = solve(problem, task, constraint, options, workspace, counts);
  if (!candidate || !(candidate->f[options.objective] < point.f[options.objective]) ||
      candidate->f[options.constraint] > point.f[options.constraint])
    return point;
  if (residuals)
    candidate->optimality = Optimality(problem, *candidate, constraint.coefficients, task.level,
                                       options, workspace, counts);
  return *candidate;
}

// RefineOptions::progress, called one point at a time; not over MPI ranks (each rank solves a
// share of the front).
class Progress {
 public:
  Progress(const RefineOptions& options, int total, bool enabled)
      : report_(options.progress), enabled_(enabled && options.progress), total_(total) {}
  void Grow(int more) {
    std::lock_guard<std::mutex> lock(mutex_);
    total_ += more;
  }
  void Done() {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    report_(++done_, total_);
  }

 private:
  const std::function<void(int, int)>& report_;
  bool enabled_;
  std::mutex mutex_;
  int done_ = 0, total_;
};

// The anchor and the gaps' middle points (front_refinement.hpp).
std::vector<ParetoPoint> NewPoints(const Problem& problem, const std::vector<ParetoPoint>& front,
                                   const AffineForm& constraint, const RefineOptions& options,
                                   const LocalSolver& solve, bool residuals, RefineCounts* counts,
                                   Progress* progress) {
  const int obj = options.objective, con = options.constraint;
  if (front.empty()) return {};
  struct Job {
    const ParetoPoint* start;
    std::optional<double> level;
    double bar;  // the new point must lower the objective below this
  };
  std::vector<Job> jobs;
  if (options.anchor) {
    const auto lowest =
        std::min_element(front.begin(), front.end(),
                         [&](const auto& p, const auto& q) { return p.f[obj] < q.f[obj]; });
    jobs.push_back({&*lowest, std::nullopt, lowest->f[obj]});
  }
  // Gaps between neighbours along the constraint, measured in both objectives normalized by
  // the front's extent; ties go to the lower constraint value.
  std::vector<const ParetoPoint*> sorted;
  for (const auto& p : front) sorted.push_back(&p);
  std::sort(sorted.begin(), sorted.end(), [&](const auto* p, const auto* q) {
    return p->f[con] < q->f[con] || (p->f[con] == q->f[con] && p->f[obj] < q->f[obj]);
  });
  if (sorted.size() >= 2 && options.gap_points > 0) {
    const double span_obj = std::max(sorted.front()->f[obj] - sorted.back()->f[obj], 1e-300);
    const double span_con = std::max(sorted.back()->f[con] - sorted.front()->f[con], 1e-300);
    std::vector<std::pair<double, int>> gaps;
    for (std::size_t i = 0; i + 1 < sorted.size(); ++i) {
      const double d_obj = (sorted[i]->f[obj] - sorted[i + 1]->f[obj]) / span_obj;
      const double d_con = (sorted[i + 1]->f[con] - sorted[i]->f[con]) / span_con;
      gaps.push_back({-std::hypot(d_obj, d_con), static_cast<int>(i)});
    }
    std::sort(gaps.begin(), gaps.end());
    for (int k = 0; k < std::min<int>(options.gap_points, static_cast<int>(gaps.size())); ++k) {
      const ParetoPoint* left = sorted[gaps[k].second];
      const ParetoPoint* right = sorted[gaps[k].second + 1];
      if (!(right->f[con] > left->f[con])) continue;
      jobs.push_back({left, 0.5 * (left->f[con] + right->f[con]), left->f[obj]});
    }
  }
  std::vector<std::optional<ParetoPoint>> found(jobs.size());
  progress->Grow(static_cast<int>(jobs.size()));
  ParallelRanges(static_cast<int>(jobs.size()), options.threads, [&](int begin, int end) {
    auto workspace = problem.MakeWorkspace();
    for (int i = begin; i < end; ++i) {
      if (options.stop && options.stop()) continue;
      const Job& job = jobs[i];
      const LocalTask task{&job.start->x, job.start->f[obj], job.level};
      found[i] = solve(problem, task, constraint, options, workspace.get(), counts);
      if (found[i] && !(found[i]->f[obj] < job.bar)) found[i].reset();
      if (found[i] && residuals)
        found[i]->optimality = Optimality(problem, *found[i], constraint.coefficients, job.level,
                                          options, workspace.get(), counts);
      progress->Done();
    }
  });
  std::vector<ParetoPoint> points;
  for (auto& p : found)
    if (p) points.push_back(std::move(*p));
  return points;
}

}  // namespace

int LevelVariable(const std::vector<double>& x, const std::vector<double>& a,
                  const std::vector<double>& lo, const std::vector<double>& hi) {
  int e = -1;
  double best_room = -1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (a[i] == 0 || !(hi[i] > lo[i])) continue;
    const double room = std::min(x[i] - lo[i], hi[i] - x[i]) / (hi[i] - lo[i]);
    if (room > best_room) best_room = room, e = static_cast<int>(i);
  }
  return e;
}

std::optional<ParetoPoint> FinishOnLevel(const Problem& problem, std::vector<double> x,
                                         const AffineForm& constraint, std::optional<double> level,
                                         const RefineOptions& options,
                                         Problem::Workspace* workspace, RefineCounts* counts) {
  const int d = problem.dimension();
  const std::vector<double>& a = constraint.coefficients;
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  int e = -1;
  if (level) {
    e = LevelVariable(x, a, lo, hi);
    if (e < 0) return std::nullopt;
    double rest = 0;
    for (int i = 0; i < d; ++i)
      if (i != e) rest += a[i] * x[i];
    x[e] = (*level - constraint.offset - rest) / a[e];
    const double range = hi[e] - lo[e];
    if (x[e] < lo[e] - 1e-9 * range || x[e] > hi[e] + 1e-9 * range) return std::nullopt;
  }
  ParetoPoint point;
  point.x = std::move(x);
  for (int i = 0; i < d; ++i) point.x[i] = std::clamp(point.x[i], lo[i], hi[i]);
  point.f.resize(problem.objective_count());
  ++counts->evaluations;
  if (!problem.Evaluate(point.x.data(), point.f.data(), workspace)) return std::nullopt;
  // Rounding in x_e may lift the linear constraint by an ulp; step x_e down until it does not.
  for (int tries = 0; level && point.f[options.constraint] > *level && tries < 8; ++tries) {
    point.x[e] = std::nextafter(point.x[e], a[e] > 0 ? -INFINITY : INFINITY);
    ++counts->evaluations;
    if (!problem.Evaluate(point.x.data(), point.f.data(), workspace)) return std::nullopt;
  }
  for (int k = 0; k < problem.objective_count(); ++k)
    if (!std::isfinite(point.f[k])) return std::nullopt;
  if (e >= 0 && (point.x[e] < lo[e] || point.x[e] > hi[e])) return std::nullopt;
  point.refined = true;
  return point;
}

RefineResult RefineFront(const Problem& problem, const std::vector<ParetoPoint>& front,
                         const RefineOptions& options, const LocalSolver& solve, bool residuals) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const auto constraint = problem.Affine(options.constraint);
  if (!constraint)
    throw std::invalid_argument("refinement needs a constraint objective affine in the design");
  const auto start = std::chrono::steady_clock::now();
  std::vector<ParetoPoint> refined(front.size());
  RefineCounts counts;
  const int count = static_cast<int>(front.size());
  Distributor* distributor = options.ranks;
  const bool one_process = !distributor || distributor->ranks() == 1;
  Progress progress(options, count, one_process);
  if (one_process) {
    ParallelRanges(count, options.threads, [&](int begin, int end) {
      auto workspace = problem.MakeWorkspace();
      for (int i = begin; i < end; ++i) {
        refined[i] = RefineOne(problem, front[i], *constraint, options, solve, residuals,
                               workspace.get(), &counts);
        progress.Done();
      }
    });
  } else {
    // Per point: x, f, refined, its optimality, its evaluation and Jacobian counts.
    const int d = problem.dimension(), m = problem.objective_count(), width = d + m + 4;
    std::vector<double> rows(static_cast<std::size_t>(count) * width);
    distributor->For(
        count, width,
        [&](int begin, int end, double* out) {
          ParallelRanges(end - begin, options.threads, [&](int from, int to) {
            auto workspace = problem.MakeWorkspace();
            for (int i = from; i < to; ++i) {
              RefineCounts used;
              const ParetoPoint p = RefineOne(problem, front[begin + i], *constraint, options,
                                              solve, residuals, workspace.get(), &used);
              double* row = out + static_cast<std::size_t>(i) * width;
              std::copy(p.x.begin(), p.x.end(), row);
              std::copy(p.f.begin(), p.f.end(), row + d);
              row[d + m] = p.refined;
              row[d + m + 1] = p.optimality;
              row[d + m + 2] = static_cast<double>(used.evaluations.load());
              row[d + m + 3] = static_cast<double>(used.jacobians.load());
            }
          });
        },
        rows.data());
    for (int i = 0; i < count; ++i) {
      const double* row = &rows[static_cast<std::size_t>(i) * width];
      refined[i].x.assign(row, row + d);
      refined[i].f.assign(row + d, row + d + m);
      refined[i].refined = row[d + m] != 0.0;
      refined[i].optimality = row[d + m + 1];
      counts.evaluations += static_cast<long>(row[d + m + 2]);
      counts.jacobians += static_cast<long>(row[d + m + 3]);
    }
  }

  RefineResult result;
  for (const auto& p : refined) result.improved += p.refined;
  std::vector<ParetoPoint> added = NewPoints(problem, FinishedFront(refined), *constraint, options,
                                             solve, residuals, &counts, &progress);
  result.added = static_cast<int>(added.size());
  refined.insert(refined.end(), added.begin(), added.end());
  result.front = FinishedFront(refined);
  result.evaluations = counts.evaluations.load();
  result.jacobians = counts.jacobians.load();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace torsion
