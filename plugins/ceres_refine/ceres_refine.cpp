#include "ceres_refine/ceres_refine.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>

#include "torsion/distributed.hpp"
#include "torsion/parallel.hpp"
#include "torsion/pareto.hpp"

namespace torsion {
namespace {

// x(z): the full design from the free variables, with x_e on the constraint a·x = S; with no
// variable eliminated (eliminated < 0, an anchor's unconstrained solve), x = z.
struct Elimination {
  int eliminated = -1;
  std::vector<double> a;
  double level = 0;  // S
  int free(int d) const { return eliminated < 0 ? d : d - 1; }
  void Expand(const double* z, double* x) const {
    const int d = static_cast<int>(a.size());
    double rest = 0;
    for (int i = 0, j = 0; i < d; ++i) {
      if (i == eliminated) continue;
      x[i] = z[j++];
      rest += a[i] * x[i];
    }
    if (eliminated >= 0) x[eliminated] = (level - rest) / a[eliminated];
  }
};

// What a refinement spent: evaluations of the terms alone, and of the terms with their Jacobian.
struct Counts {
  std::atomic<long> evaluations{0}, jacobians{0};
};

// The residuals r_i = √(2 t_i) of the objective's terms and the bound penalty on x_e, with
// their Jacobian in z by the chain rule through x(z): ∂r_i/∂t_i = 1/r_i and
// ∂x_e/∂z = −a_i/a_e. The terms' Jacobian is the problem's (exact for the modal transient
// solver, central differences otherwise).
class TermsCost final : public ceres::CostFunction {
 public:
  TermsCost(const Problem* problem, Problem::Workspace* workspace, const Elimination* elimination,
            int objective, double lower_e, double upper_e, double penalty_scale, Counts* counts)
      : problem_(problem),
        workspace_(workspace),
        elimination_(elimination),
        objective_(objective),
        terms_(problem->term_count(objective)),
        lower_e_(lower_e),
        upper_e_(upper_e),
        penalty_scale_(penalty_scale),
        counts_(counts) {
    set_num_residuals(terms_ + 1);
    mutable_parameter_block_sizes()->push_back(elimination->free(problem->dimension()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int d = problem_->dimension(), e = elimination_->eliminated;
    std::vector<double> x(d);
    elimination_->Expand(parameters[0], x.data());
    const bool want_jacobian = jacobians && jacobians[0];
    std::vector<double> dt;  // ∂t_i/∂x_j
    if (want_jacobian) {
      ++counts_->jacobians;
      dt.resize(static_cast<std::size_t>(terms_) * d);
      if (!problem_->EvaluateTermsJacobian(x.data(), objective_, residuals, dt.data(), workspace_))
        return false;
    } else {
      ++counts_->evaluations;
      if (!problem_->EvaluateTerms(x.data(), objective_, residuals, workspace_)) return false;
    }
    for (int i = 0; i < terms_; ++i) residuals[i] = std::sqrt(2.0 * std::max(residuals[i], 0.0));
    double below = 0, above = 0, range = 1;
    if (e >= 0) {
      range = upper_e_ - lower_e_;
      below = lower_e_ - x[e], above = x[e] - upper_e_;
    }
    residuals[terms_] = penalty_scale_ * std::max({0.0, below, above}) / range;
    if (!want_jacobian) return true;

    // ∂x_j/∂z_k: 1 on the kept variables, −a_j/a_e for x_e.
    const std::vector<double>& a = elimination_->a;
    double* jac = jacobians[0];
    const int free = elimination_->free(d);
    for (int i = 0; i < terms_; ++i) {
      const double scale = residuals[i] > 0 ? 1.0 / residuals[i] : 0.0;
      const double* row = &dt[static_cast<std::size_t>(i) * d];
      for (int j = 0, k = 0; j < d; ++j) {
        if (j == e) continue;
        jac[i * free + k++] = scale * (e >= 0 ? row[j] - row[e] * a[j] / a[e] : row[j]);
      }
    }
    const double side = below > 0 ? -1.0 : above > 0 ? 1.0 : 0.0;
    for (int j = 0, k = 0; j < d; ++j) {
      if (j == e) continue;
      jac[terms_ * free + k++] = e >= 0 ? side * penalty_scale_ / range * (-a[j] / a[e]) : 0.0;
    }
    return true;
  }

 private:
  const Problem* problem_;
  Problem::Workspace* workspace_;
  const Elimination* elimination_;
  int objective_, terms_;
  double lower_e_, upper_e_;  // bounds of the eliminated variable
  double penalty_scale_;
  Counts* counts_;
};

struct StopCallback final : ceres::IterationCallback {
  explicit StopCallback(const std::function<bool()>* stop) : stop(stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return (*stop)() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
  const std::function<bool()>* stop;
};

// A local minimum of the objective from `start`: on a·x = level when a level is given (the
// ε-constraint), else anywhere in the box (an anchor). The result is evaluated, within the box
// and, with a level, on or below it; nullopt if the solve failed or left the box. Its
// `optimality` is the projected gradient at the end, max_j |∂F/∂z_j|·range_j / F: how much F
// could still fall, as a fraction, along one free variable's whole range.
std::optional<ParetoPoint> LocalMinimum(const Problem& problem, const std::vector<double>& start,
                                        double start_objective, const std::vector<double>& a,
                                        std::optional<double> level, const RefineOptions& options,
                                        Problem::Workspace* workspace, Counts* counts) {
  const int d = problem.dimension();
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  Elimination elimination;
  elimination.a = a;
  if (level) {
    elimination.level = *level;
    double best_room = -1;
    for (int i = 0; i < d; ++i) {
      if (a[i] == 0 || !(hi[i] > lo[i])) continue;
      const double room = std::min(start[i] - lo[i], hi[i] - start[i]) / (hi[i] - lo[i]);
      if (room > best_room) best_room = room, elimination.eliminated = i;
    }
    if (elimination.eliminated < 0) return std::nullopt;
  }
  const int e = elimination.eliminated;
  std::vector<double> z;
  for (int i = 0; i < d; ++i)
    if (i != e) z.push_back(std::clamp(start[i], lo[i], hi[i]));
  if (z.empty()) return std::nullopt;
  auto* cost = new TermsCost(&problem, workspace, &elimination, options.objective,
                             e >= 0 ? lo[e] : 0.0, e >= 0 ? hi[e] : 1.0,
                             100.0 * std::sqrt(2.0 * std::max(start_objective, 1e-300)), counts);
  ceres::Problem least_squares;
  least_squares.AddResidualBlock(cost, nullptr, z.data());
  std::vector<double> z_lo, z_hi;
  for (int i = 0; i < d; ++i) {
    if (i == e) continue;
    z_lo.push_back(lo[i]), z_hi.push_back(hi[i]);
    if (hi[i] > lo[i]) {
      least_squares.SetParameterLowerBound(z.data(), static_cast<int>(z_lo.size()) - 1, lo[i]);
      least_squares.SetParameterUpperBound(z.data(), static_cast<int>(z_lo.size()) - 1, hi[i]);
    }
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  // A stop request ends the point between two iterations (costly models: an iteration is one
  // Jacobian, a point many); the point then stays as it was.
  StopCallback stop_callback{&options.stop};
  if (options.stop) solver.callbacks.push_back(&stop_callback);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &least_squares, &summary);
  if (summary.termination_type == ceres::USER_FAILURE) return std::nullopt;

  ParetoPoint candidate;
  candidate.x.resize(d);
  elimination.Expand(z.data(), candidate.x.data());
  if (e >= 0) {
    double& xe = candidate.x[e];
    const double range = hi[e] - lo[e];
    if (xe < lo[e] - 1e-9 * range || xe > hi[e] + 1e-9 * range) return std::nullopt;
    xe = std::clamp(xe, lo[e], hi[e]);
  }
  candidate.f.resize(problem.objective_count());
  ++counts->evaluations;
  if (!problem.Evaluate(candidate.x.data(), candidate.f.data(), workspace)) return std::nullopt;
  // Rounding in x_e may lift the linear constraint by an ulp; step x_e down until it does not.
  for (int tries = 0; level && candidate.f[options.constraint] > *level && tries < 8; ++tries) {
    double& xe = candidate.x[e];
    xe = std::nextafter(xe, a[e] > 0 ? -INFINITY : INFINITY);
    ++counts->evaluations;
    if (!problem.Evaluate(candidate.x.data(), candidate.f.data(), workspace)) return std::nullopt;
  }
  for (int k = 0; k < problem.objective_count(); ++k)
    if (!std::isfinite(candidate.f[k])) return std::nullopt;
  if (e >= 0 && (candidate.x[e] < lo[e] || candidate.x[e] > hi[e])) return std::nullopt;

  // First-order optimality at the end: the gradient of ½‖r‖² (= F inside the box), projected
  // on the box (at a bound, only the part pointing out of it counts as met).
  std::vector<double> gradient;
  double cost_value = 0;
  if (least_squares.Evaluate(ceres::Problem::EvaluateOptions(), &cost_value, nullptr, &gradient,
                             nullptr)) {
    double worst = 0;
    for (std::size_t j = 0; j < z.size(); ++j) {
      const double range = z_hi[j] - z_lo[j];
      if (!(range > 0)) continue;
      double g = gradient[j];
      if (z[j] <= z_lo[j] + 1e-9 * range) g = std::min(g, 0.0);
      if (z[j] >= z_hi[j] - 1e-9 * range) g = std::max(g, 0.0);
      worst = std::max(worst, std::abs(g) * range);
    }
    candidate.optimality = worst / std::max(candidate.f[options.objective], 1e-300);
  }
  candidate.refined = true;
  return candidate;
}

// The ε-constraint refinement of one front point: kept only if no worse in both objectives.
ParetoPoint RefineOne(const Problem& problem, const ParetoPoint& point,
                      const std::vector<double>& a, const RefineOptions& options,
                      Problem::Workspace* workspace, Counts* counts) {
  if (options.stop && options.stop()) return {point.x, point.f, false};
  const auto candidate = LocalMinimum(problem, point.x, point.f[options.objective], a,
                                      point.f[options.constraint], options, workspace, counts);
  if (!candidate || !(candidate->f[options.objective] < point.f[options.objective]) ||
      candidate->f[options.constraint] > point.f[options.constraint])
    return point;
  return *candidate;
}

// Where the search is weakest, new points: the anchor (the objective's own minimum, with the
// constraint free: the ε-constraint at a point's own level can never reach it) and points at
// the middle levels of the largest gaps of the front. Each is solved on its own, so the result
// does not depend on the thread count; under MPI every rank solves the same few points.
std::vector<ParetoPoint> NewPoints(const Problem& problem, const std::vector<ParetoPoint>& front,
                                   const std::vector<double>& a, const RefineOptions& options,
                                   Counts* counts) {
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
    if (lowest != front.end()) jobs.push_back({&*lowest, std::nullopt, lowest->f[obj]});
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
  ParallelRanges(static_cast<int>(jobs.size()), options.threads, [&](int begin, int end) {
    auto workspace = problem.MakeWorkspace();
    for (int i = begin; i < end; ++i) {
      if (options.stop && options.stop()) continue;
      const Job& job = jobs[i];
      found[i] = LocalMinimum(problem, job.start->x, job.start->f[obj], a, job.level, options,
                              workspace.get(), counts);
      if (found[i] && !(found[i]->f[obj] < job.bar)) found[i].reset();
    }
  });
  std::vector<ParetoPoint> points;
  for (auto& p : found)
    if (p) points.push_back(std::move(*p));
  return points;
}

}  // namespace

RefineResult CeresRefiner::Refine(const Problem& problem, const std::vector<ParetoPoint>& front,
                                  const RefineOptions& options) const {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const auto a = problem.LinearCoefficients(options.constraint);
  if (!a)
    throw std::invalid_argument(
        "Ceres refinement needs a constraint objective linear in the design");
  const auto start = std::chrono::steady_clock::now();
  std::vector<ParetoPoint> refined(front.size());
  Counts counts;
  const int count = static_cast<int>(front.size());
  // Each point is refined on its own by one thread: the result does not depend on `threads`
  // (nor, across processes, on which process refined it).
  Distributor* distributor = CurrentDistributor();
  if (!distributor || distributor->ranks() == 1) {
    ParallelRanges(count, options.threads, [&](int begin, int end) {
      auto workspace = problem.MakeWorkspace();
      for (int i = begin; i < end; ++i)
        refined[i] = RefineOne(problem, front[i], *a, options, workspace.get(), &counts);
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
              Counts used;
              const ParetoPoint p =
                  RefineOne(problem, front[begin + i], *a, options, workspace.get(), &used);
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
  std::vector<ParetoPoint> added = NewPoints(problem, FinishedFront(refined), *a, options, &counts);
  result.added = static_cast<int>(added.size());
  refined.insert(refined.end(), added.begin(), added.end());
  result.front = FinishedFront(refined);
  result.evaluations = counts.evaluations.load();
  result.jacobians = counts.jacobians.load();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void RegisterCeresRefine(PluginRegistry& registry) {
  registry.AddRefiner("ceres", [] { return std::make_unique<CeresRefiner>(); });
}

}  // namespace torsion
