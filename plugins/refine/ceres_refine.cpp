#include "refine/ceres_refine.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>

#include "refine/front_refinement.hpp"

namespace torsion {
namespace {

// x(z): the full design from the free variables, with x_e on the constraint a·x + b = S; with no
// variable eliminated (eliminated < 0, an anchor's unconstrained solve), x = z.
struct Elimination {
  int eliminated = -1;
  std::vector<double> a;
  double offset = 0;  // b
  double level = 0;   // S
  int free(int d) const { return eliminated < 0 ? d : d - 1; }
  void Expand(const double* z, double* x) const {
    const int d = static_cast<int>(a.size());
    double rest = 0;
    for (int i = 0, j = 0; i < d; ++i) {
      if (i == eliminated) continue;
      x[i] = z[j++];
      rest += a[i] * x[i];
    }
    if (eliminated >= 0) x[eliminated] = (level - offset - rest) / a[eliminated];
  }
};

// The residuals r_i = √(2 t_i) of the objective's terms and the bound penalty on x_e, with
// their Jacobian in z by the chain rule through x(z): ∂r_i/∂t_i = 1/r_i and
// ∂x_e/∂z = −a_i/a_e. The terms' Jacobian is the problem's (exact for the modal transient
// solver, central differences otherwise).
class TermsCost final : public ceres::CostFunction {
 public:
  TermsCost(const Problem* problem, Problem::Workspace* workspace, const Elimination* elimination,
            int objective, double lower_e, double upper_e, double penalty_scale,
            RefineCounts* counts)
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
  RefineCounts* counts_;
};

struct StopCallback final : ceres::IterationCallback {
  explicit StopCallback(const std::function<bool()>* stop) : stop(stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return (*stop)() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
  const std::function<bool()>* stop;
};

// Levenberg–Marquardt from the task's start on ½‖r‖² (= the objective inside the box), with
// x_e eliminated on the level (or nothing eliminated for an anchor).
std::optional<ParetoPoint> CeresLocalMinimum(const Problem& problem, const LocalTask& task,
                                             const AffineForm& constraint,
                                             const RefineOptions& options,
                                             Problem::Workspace* workspace, RefineCounts* counts) {
  const int d = problem.dimension();
  const std::vector<double>& start = *task.start;
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  const std::vector<double>& a = constraint.coefficients;
  Elimination elimination;
  elimination.a = a;
  elimination.offset = constraint.offset;
  if (task.level) {
    elimination.level = *task.level;
    elimination.eliminated = LevelVariable(start, a, lo, hi);
    if (elimination.eliminated < 0) return std::nullopt;
  }
  const int e = elimination.eliminated;
  std::vector<double> z;
  for (int i = 0; i < d; ++i)
    if (i != e) z.push_back(std::clamp(start[i], lo[i], hi[i]));
  if (z.empty()) return std::nullopt;
  auto* cost =
      new TermsCost(&problem, workspace, &elimination, options.objective, e >= 0 ? lo[e] : 0.0,
                    e >= 0 ? hi[e] : 1.0,
                    100.0 * std::sqrt(2.0 * std::max(task.start_objective, 1e-300)), counts);
  ceres::Problem least_squares;
  least_squares.AddResidualBlock(cost, nullptr, z.data());
  for (int i = 0, j = 0; i < d; ++i) {
    if (i == e) continue;
    if (hi[i] > lo[i]) {
      least_squares.SetParameterLowerBound(z.data(), j, lo[i]);
      least_squares.SetParameterUpperBound(z.data(), j, hi[i]);
    }
    ++j;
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
  std::vector<double> x(d);
  elimination.Expand(z.data(), x.data());
  return FinishOnLevel(problem, std::move(x), constraint, task.level, options, workspace, counts);
}

}  // namespace

RefineResult CeresRefiner::Refine(const Problem& problem, const std::vector<ParetoPoint>& front,
                                  const RefineOptions& options) const {
  return RefineFront(problem, front, options, CeresLocalMinimum);
}

void RegisterCeresRefine(PluginRegistry& registry) {
  registry.AddRefiner("ceres", [] { return std::make_unique<CeresRefiner>(); });
}

}  // namespace torsion
