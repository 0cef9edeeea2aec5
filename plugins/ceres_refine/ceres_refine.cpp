#include "ceres_refine/ceres_refine.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "torsion/distributed.hpp"
#include "torsion/parallel.hpp"
#include "torsion/pareto.hpp"

namespace torsion {
namespace {

// x(z): the full design from the free variables, with x_e on the constraint a·x = S.
struct Elimination {
  int eliminated = -1;
  std::vector<double> a;
  double level = 0;  // S
  void Expand(const double* z, double* x) const {
    const int d = static_cast<int>(a.size());
    double rest = 0;
    for (int i = 0, j = 0; i < d; ++i) {
      if (i == eliminated) continue;
      x[i] = z[j++];
      rest += a[i] * x[i];
    }
    x[eliminated] = (level - rest) / a[eliminated];
  }
};

// The residuals r_i = √(2 t_i) of the objective's terms and the bound penalty on x_e, with
// their Jacobian in z by the chain rule through x(z): ∂r_i/∂t_i = 1/r_i and
// ∂x_e/∂z = −a_i/a_e. The terms' Jacobian is the problem's (exact for the modal transient
// solver, central differences otherwise).
// What a refinement spent: evaluations of the terms alone, and of the terms with their Jacobian.
struct Counts {
  std::atomic<long> evaluations{0}, jacobians{0};
};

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
    mutable_parameter_block_sizes()->push_back(problem->dimension() - 1);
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
    const double xe = x[e], range = upper_e_ - lower_e_;
    const double below = lower_e_ - xe, above = xe - upper_e_;
    residuals[terms_] = penalty_scale_ * std::max({0.0, below, above}) / range;
    if (!want_jacobian) return true;

    // ∂x_j/∂z_k: 1 on the kept variables, −a_j/a_e for x_e.
    const std::vector<double>& a = elimination_->a;
    double* jac = jacobians[0];
    const int free = d - 1;
    for (int i = 0; i < terms_; ++i) {
      const double scale = residuals[i] > 0 ? 1.0 / residuals[i] : 0.0;
      const double* row = &dt[static_cast<std::size_t>(i) * d];
      for (int j = 0, k = 0; j < d; ++j) {
        if (j == e) continue;
        jac[i * free + k++] = scale * (row[j] - row[e] * a[j] / a[e]);
      }
    }
    const double side = below > 0 ? -1.0 : above > 0 ? 1.0 : 0.0;
    for (int j = 0, k = 0; j < d; ++j) {
      if (j == e) continue;
      jac[terms_ * free + k++] = side * penalty_scale_ / range * (-a[j] / a[e]);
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

// Refines one point; returns it unchanged if nothing better is found.
struct StopCallback final : ceres::IterationCallback {
  explicit StopCallback(const std::function<bool()>* stop) : stop(stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return (*stop)() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
  const std::function<bool()>* stop;
};

ParetoPoint RefineOne(const Problem& problem, const ParetoPoint& point,
                      const std::vector<double>& a, const RefineOptions& options,
                      Problem::Workspace* workspace, Counts* counts) {
  if (options.stop && options.stop()) return {point.x, point.f, false};
  const int d = problem.dimension();
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  Elimination elimination;
  elimination.a = a;
  elimination.level = 0;
  for (int i = 0; i < d; ++i) elimination.level += a[i] * point.x[i];
  double best_room = -1;
  for (int i = 0; i < d; ++i) {
    if (a[i] == 0 || !(hi[i] > lo[i])) continue;
    const double room = std::min(point.x[i] - lo[i], hi[i] - point.x[i]) / (hi[i] - lo[i]);
    if (room > best_room) best_room = room, elimination.eliminated = i;
  }
  if (elimination.eliminated < 0) return point;

  std::vector<double> z;
  for (int i = 0; i < d; ++i)
    if (i != elimination.eliminated) z.push_back(std::clamp(point.x[i], lo[i], hi[i]));
  auto* cost =
      new TermsCost(&problem, workspace, &elimination, options.objective,
                    lo[elimination.eliminated], hi[elimination.eliminated],
                    100.0 * std::sqrt(2.0 * std::max(point.f[options.objective], 1e-300)), counts);
  ceres::Problem least_squares;
  least_squares.AddResidualBlock(cost, nullptr, z.data());
  for (int i = 0, j = 0; i < d; ++i) {
    if (i == elimination.eliminated) continue;
    if (hi[i] > lo[i]) {
      least_squares.SetParameterLowerBound(z.data(), j, lo[i]);
      least_squares.SetParameterUpperBound(z.data(), j, hi[i]);
    }
    ++j;
  }
  if (!(z.size() > 0)) return point;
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
  if (summary.termination_type == ceres::USER_FAILURE) return point;

  ParetoPoint candidate;
  candidate.x.resize(d);
  elimination.Expand(z.data(), candidate.x.data());
  double& xe = candidate.x[elimination.eliminated];
  const double range = hi[elimination.eliminated] - lo[elimination.eliminated];
  if (xe < lo[elimination.eliminated] - 1e-9 * range ||
      xe > hi[elimination.eliminated] + 1e-9 * range)
    return point;
  xe = std::clamp(xe, lo[elimination.eliminated], hi[elimination.eliminated]);
  candidate.f.resize(problem.objective_count());
  ++counts->evaluations;
  if (!problem.Evaluate(candidate.x.data(), candidate.f.data(), workspace)) return point;
  // Rounding in x_e may lift the linear constraint by an ulp; step x_e down until it does not.
  for (int tries = 0; candidate.f[options.constraint] > point.f[options.constraint] && tries < 8;
       ++tries) {
    xe = std::nextafter(xe, a[elimination.eliminated] > 0 ? -INFINITY : INFINITY);
    ++counts->evaluations;
    if (!problem.Evaluate(candidate.x.data(), candidate.f.data(), workspace)) return point;
  }
  for (int k = 0; k < problem.objective_count(); ++k)
    if (!std::isfinite(candidate.f[k])) return point;
  const bool better = candidate.f[options.objective] < point.f[options.objective] &&
                      candidate.f[options.constraint] <= point.f[options.constraint] &&
                      xe >= lo[elimination.eliminated] && xe <= hi[elimination.eliminated];
  if (!better) return point;
  candidate.refined = true;
  return candidate;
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
    // Per point: x, f, refined, its evaluation and Jacobian counts.
    const int d = problem.dimension(), m = problem.objective_count(), width = d + m + 3;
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
              row[d + m + 1] = static_cast<double>(used.evaluations.load());
              row[d + m + 2] = static_cast<double>(used.jacobians.load());
            }
          });
        },
        rows.data());
    for (int i = 0; i < count; ++i) {
      const double* row = &rows[static_cast<std::size_t>(i) * width];
      refined[i].x.assign(row, row + d);
      refined[i].f.assign(row + d, row + d + m);
      refined[i].refined = row[d + m] != 0.0;
      counts.evaluations += static_cast<long>(row[d + m + 1]);
      counts.jacobians += static_cast<long>(row[d + m + 2]);
    }
  }

  RefineResult result;
  for (const auto& p : refined) result.improved += p.refined;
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
