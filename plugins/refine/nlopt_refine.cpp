#include "refine/nlopt_refine.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "refine/front_refinement.hpp"

namespace torsion {
namespace {

// COBYLA's first trust region: this fraction of each variable's range (a front point of the
// search is near a local optimum already).
constexpr double kCobylaStep = 0.05;

// What NLopt's callbacks see: x = lo + range·u, F scaled by the start's value, the level of
// a·x by its own size, so every quantity the solver compares is of order one.
struct Scaled {
  const Problem* problem;
  Problem::Workspace* workspace;
  const RefineOptions* options;
  const AffineForm* constraint;
  std::vector<double> lo, range;
  double level = 0, objective_scale = 1;
  RefineCounts* counts;
  bool failed = false;

  std::vector<double> Design(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (std::size_t j = 0; j < u.size(); ++j) x[j] = lo[j] + range[j] * u[j];
    return x;
  }
};

double Objective(const std::vector<double>& u, std::vector<double>& grad, void* data) {
  auto* s = static_cast<Scaled*>(data);
  if (s->options->stop && s->options->stop()) throw nlopt::forced_stop();
  const int d = static_cast<int>(u.size()), m = s->options->objective;
  const int terms = s->problem->term_count(m);
  const std::vector<double> x = s->Design(u);
  std::vector<double> t(terms), jacobian;
  bool ok;
  if (!grad.empty()) {
    ++s->counts->jacobians;
    jacobian.resize(static_cast<std::size_t>(terms) * d);
    ok = s->problem->EvaluateTermsJacobian(x.data(), m, t.data(), jacobian.data(), s->workspace);
  } else {
    ++s->counts->evaluations;
    ok = s->problem->EvaluateTerms(x.data(), m, t.data(), s->workspace);
  }
  if (!ok) {
    s->failed = true;
    throw nlopt::forced_stop();
  }
  double f = 0;
  for (int i = 0; i < terms; ++i) f += t[i];
  for (int j = 0; j < static_cast<int>(grad.size()); ++j) {
    double g = 0;
    for (int i = 0; i < terms; ++i) g += jacobian[static_cast<std::size_t>(i) * d + j];
    grad[j] = g * s->range[j] / s->objective_scale;
  }
  return f / s->objective_scale;
}

double Level(const std::vector<double>& u, std::vector<double>& grad, void* data) {
  const auto* s = static_cast<const Scaled*>(data);
  // a·x = S − b, scaled by the size of its side (the design's part of the level).
  const std::vector<double>& a = s->constraint->coefficients;
  const double linear_level = s->level - s->constraint->offset;
  const double scale = std::max(std::abs(linear_level), 1e-300);
  double value = -linear_level;
  for (std::size_t j = 0; j < u.size(); ++j) {
    value += a[j] * (s->lo[j] + s->range[j] * u[j]);
    if (!grad.empty()) grad[j] = a[j] * s->range[j] / scale;
  }
  return value / scale;
}

std::optional<ParetoPoint> LocalMinimum(NloptRefiner::Method method, const Problem& problem,
                                        const LocalTask& task, const AffineForm& constraint,
                                        const RefineOptions& options, Problem::Workspace* workspace,
                                        RefineCounts* counts) {
  const int d = problem.dimension();
  const std::vector<double> lo = problem.lower(), hi = problem.upper();
  Scaled scaled{&problem,
                workspace,
                &options,
                &constraint,
                lo,
                std::vector<double>(d),
                task.level.value_or(0.0),
                std::max(task.start_objective, 1e-300),
                counts};
  std::vector<double> u(d), upper(d, 1.0);
  for (int j = 0; j < d; ++j) {
    scaled.range[j] = hi[j] > lo[j] ? hi[j] - lo[j] : 1.0;
    if (!(hi[j] > lo[j])) upper[j] = 0.0;  // a fixed variable
    u[j] = std::clamp(((*task.start)[j] - lo[j]) / scaled.range[j], 0.0, upper[j]);
  }
  const bool slsqp = method == NloptRefiner::Method::kSlsqp;
  nlopt::opt solver(slsqp ? nlopt::LD_SLSQP : nlopt::LN_COBYLA, d);
  solver.set_lower_bounds(std::vector<double>(d, 0.0));
  solver.set_upper_bounds(upper);
  solver.set_min_objective(Objective, &scaled);
  if (task.level) solver.add_equality_constraint(Level, &scaled, 1e-12);
  solver.set_ftol_rel(options.function_tolerance);
  solver.set_xtol_rel(1e-10);
  // A budget of objective calls: SLSQP's line searches take a few per iteration, COBYLA takes
  // one (its first d + 1 build the linear model around the start).
  if (slsqp) {
    solver.set_maxeval(4 * options.max_iterations);
  } else {
    solver.set_maxeval(options.max_iterations);
    solver.set_initial_step(std::vector<double>(d, kCobylaStep));
  }
  double value = 0;
  try {
    solver.optimize(u, value);
  } catch (const nlopt::roundoff_limited&) {
    // Ends where rounding stops progress: u is the best point found.
  } catch (const nlopt::forced_stop&) {
    return std::nullopt;  // a stop request, or a failed evaluation
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return FinishOnLevel(problem, scaled.Design(u), constraint, task.level, options, workspace,
                       counts);
}

}  // namespace

RefineResult NloptRefiner::Refine(const Problem& problem, const std::vector<ParetoPoint>& front,
                                  const RefineOptions& options) const {
  const Method method = method_;
  return RefineFront(
      problem, front, options,
      [method](const Problem& p, const LocalTask& task, const AffineForm& constraint,
               const RefineOptions& o, Problem::Workspace* ws,
               RefineCounts* c) { return LocalMinimum(method, p, task, constraint, o, ws, c); },
      method == Method::kSlsqp);
}

void RegisterNloptRefine(PluginRegistry& registry) {
  registry.AddRefiner("slsqp",
                      [] { return std::make_unique<NloptRefiner>(NloptRefiner::Method::kSlsqp); });
  registry.AddRefiner("cobyla",
                      [] { return std::make_unique<NloptRefiner>(NloptRefiner::Method::kCobyla); });
}

}  // namespace torsion
