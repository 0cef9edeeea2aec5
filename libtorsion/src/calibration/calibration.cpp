#include "torsion/calibration.hpp"

#include <ceres/ceres.h>
#include <ceres/covariance.h>

#include <Eigen/SVD>
#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <boost/random/sobol.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "calibration/order_residuals.hpp"
#include "calibration/time_residuals.hpp"
#include "torsion/parallel.hpp"

namespace torsion {
namespace {

// Ceres sees u = x / scale, each parameter over the magnitude of its bounds, so that a
// stiffness of 1e4 N·m/rad and a damping of 30 N·m·s/rad are steps of one size to the solver
// and the covariance's condition check compares like with like.
struct Scaling {
  std::vector<double> scale;
  explicit Scaling(const FitResult& r) {
    for (std::size_t j = 0; j < r.lower.size(); ++j)
      scale.push_back(std::max({std::abs(r.lower[j]), std::abs(r.upper[j]), 1e-300}));
  }
  std::vector<double> ToX(const double* u) const {
    std::vector<double> x(scale.size());
    for (std::size_t j = 0; j < scale.size(); ++j) x[j] = u[j] * scale[j];
    return x;
  }
};

// One evaluation of every residual, shared by the points' residual blocks: the first block
// asked at a new u evaluates all (one solve per speed and order), the others read it.
class SharedEvaluation {
 public:
  SharedEvaluation(const FitResiduals& residuals, const Scaling& scaling, bool exact)
      : residuals_(residuals),
        scaling_(scaling),
        exact_(exact),
        r_(residuals.residual_count()),
        jacobian_(static_cast<std::size_t>(residuals.residual_count()) *
                  residuals.parameter_count()) {}

  // False where the model cannot be evaluated (an exception, a value not finite).
  bool At(const double* u, bool jacobian) {
    const int np = residuals_.parameter_count();
    if (valid_ && std::equal(u, u + np, u_.begin()) && (has_jacobian_ || !jacobian)) return ok_;
    u_.assign(u, u + np);
    valid_ = true, has_jacobian_ = jacobian;
    try {
      const std::vector<double> x = scaling_.ToX(u);
      residuals_.Evaluate(x.data(), r_.data(), jacobian ? jacobian_.data() : nullptr, exact_);
      ok_ = std::all_of(r_.begin(), r_.end(), [](double v) { return std::isfinite(v); });
      if (jacobian)
        for (int i = 0; i < residuals_.residual_count(); ++i)
          for (int j = 0; j < np; ++j) {
            double& d = jacobian_[static_cast<std::size_t>(i) * np + j];
            d *= scaling_.scale[j];
            ok_ = ok_ && std::isfinite(d);
          }
    } catch (const std::exception&) {
      ok_ = false;
    }
    return ok_;
  }
  const double* residuals() const { return r_.data(); }
  const double* jacobian() const { return jacobian_.data(); }

 private:
  const FitResiduals& residuals_;
  const Scaling& scaling_;
  bool exact_;
  std::vector<double> u_, r_, jacobian_;
  bool valid_ = false, has_jacobian_ = false, ok_ = false;
};

class PointCost final : public ceres::CostFunction {
 public:
  PointCost(SharedEvaluation* shared, int first, int count, int np)
      : shared_(shared), first_(first), np_(np) {
    set_num_residuals(count);
    mutable_parameter_block_sizes()->push_back(np);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const bool jacobian = jacobians && jacobians[0];
    if (!shared_->At(parameters[0], jacobian)) return false;
    std::copy_n(shared_->residuals() + first_, num_residuals(), residuals);
    if (jacobian)
      std::copy_n(shared_->jacobian() + static_cast<std::size_t>(first_) * np_,
                  num_residuals() * np_, jacobians[0]);
    return true;
  }

 private:
  SharedEvaluation* shared_;
  int first_, np_;
};

std::unique_ptr<ceres::LossFunction> MakeLoss(const FitOptions& options) {
  switch (options.loss) {
    case FitOptions::Loss::kHuber: return std::make_unique<ceres::HuberLoss>(options.loss_scale);
    case FitOptions::Loss::kCauchy: return std::make_unique<ceres::CauchyLoss>(options.loss_scale);
    case FitOptions::Loss::kNone: break;
  }
  return nullptr;
}

// The least-squares problem over u (in `u`'s storage), its blocks reading `shared`.
std::unique_ptr<ceres::Problem> MakeProblem(const FitResiduals& residuals, const FitResult& r,
                                            const Scaling& scaling, SharedEvaluation* shared,
                                            ceres::LossFunction* loss, std::vector<double>& u) {
  ceres::Problem::Options options;
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  auto problem = std::make_unique<ceres::Problem>(options);
  const int np = residuals.parameter_count();
  int first = 0;
  for (int count : residuals.blocks()) {
    problem->AddResidualBlock(new PointCost(shared, first, count, np), loss, u.data());
    first += count;
  }
  for (int j = 0; j < np; ++j) {
    problem->SetParameterLowerBound(u.data(), j, r.lower[j] / scaling.scale[j]);
    problem->SetParameterUpperBound(u.data(), j, r.upper[j] / scaling.scale[j]);
  }
  return problem;
}

FitStart RunStart(const FitResiduals& residuals, const FitResult& r, const Scaling& scaling,
                  const FitOptions& options, const std::vector<double>& from) {
  const int np = residuals.parameter_count();
  std::vector<double> u(np);
  for (int j = 0; j < np; ++j) u[j] = from[j] / scaling.scale[j];
  SharedEvaluation shared(residuals, scaling, options.exact_jacobian);
  const std::unique_ptr<ceres::LossFunction> loss = MakeLoss(options);
  const auto problem = MakeProblem(residuals, r, scaling, &shared, loss.get(), u);
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  // Tight where the residuals are exact: a noise-free fit should end at the true values to
  // ~1e-10, not at Ceres' 1e-6.
  solver.function_tolerance = residuals.tolerance();
  solver.gradient_tolerance = 1e-16;
  solver.parameter_tolerance = 10 * residuals.tolerance();
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, problem.get(), &summary);
  FitStart start;
  start.from = from;
  start.to = scaling.ToX(u.data());
  start.cost = summary.final_cost;
  start.iterations = static_cast<int>(summary.iterations.size()) - 1;
  start.converged = summary.termination_type == ceres::CONVERGENCE;
  start.termination = summary.message;
  if (!std::isfinite(start.cost) || summary.termination_type == ceres::FAILURE)
    start.cost = std::numeric_limits<double>::infinity();
  return start;
}

std::string Number3(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// The covariance at the best end point, or what the data leave undetermined.
void Uncertainty(const FitResiduals& residuals, const Scaling& scaling, const FitOptions& options,
                 FitResult& r) {
  const int np = residuals.parameter_count();
  const int nr = residuals.residual_count();
  std::vector<double> u(np);
  for (int j = 0; j < np; ++j) u[j] = r.estimates[j] / scaling.scale[j];

  // The weighted residuals' Jacobian in relative changes of each parameter: its singular
  // values say what the data determine.
  std::vector<double> res(nr), jac(static_cast<std::size_t>(nr) * np);
  residuals.Evaluate(r.estimates.data(), res.data(), jac.data(), true);
  double squares = 0;
  for (double v : res) squares += v * v;
  r.residual_rms = std::sqrt(squares / nr);
  Eigen::MatrixXd relative =
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jac.data(),
                                                                                         nr, np);
  for (int j = 0; j < np; ++j) relative.col(j) *= scaling.scale[j];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(relative, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  r.condition = s(np - 1) > 0 ? s(0) / s(np - 1) : std::numeric_limits<double>::infinity();

  SharedEvaluation shared(residuals, scaling, true);
  const std::unique_ptr<ceres::LossFunction> loss = MakeLoss(options);
  const auto problem = MakeProblem(residuals, r, scaling, &shared, loss.get(), u);
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{u.data(), u.data()}};
  std::vector<double> cu(static_cast<std::size_t>(np) * np);
  const bool computed = r.condition < 1e7 && covariance.Compute(blocks, problem.get()) &&
                        covariance.GetCovarianceBlock(u.data(), u.data(), cu.data());
  if (!computed) {
    // The direction along which the residuals do not change, as relative changes of each
    // parameter (scaled to a largest component of 1, that one positive).
    const Eigen::VectorXd v = svd.matrixV().col(np - 1);
    Eigen::VectorXd d(np);
    for (int j = 0; j < np; ++j)
      d(j) = v(j) * scaling.scale[j] / (r.estimates[j] != 0 ? std::abs(r.estimates[j]) : 1.0);
    Eigen::Index big = 0;
    d.cwiseAbs().maxCoeff(&big);
    d /= d(big);
    r.direction.assign(d.data(), d.data() + np);
    std::vector<int> involved;
    for (int j = 0; j < np; ++j)
      if (std::abs(d(j)) >= 1e-3) involved.push_back(j);
    std::string names, ratio;
    for (std::size_t k = 0; k < involved.size(); ++k) {
      names += (k == 0 ? "" : k + 1 == involved.size() ? " and " : ", ") + r.names[involved[k]];
      ratio += (k == 0 ? "" : " : ") + Number3(d(involved[k]));
    }
    r.unidentified = "the data do not separate " + names + ": relative changes in the ratio " +
                     ratio + " leave the fit unchanged (the Jacobian's condition " +
                     Number3(r.condition) +
                     "); fix all but one of them, or add data that "
                     "tell them apart";
    return;
  }
  const int dof = nr - np;
  r.residual_scale = r.sigma_given ? 1.0 : std::sqrt(2.0 * r.cost / dof);
  const double factor = r.residual_scale * r.residual_scale;
  // 95%: the normal quantile with known sigmas, Student's t when s is estimated.
  const double quantile = r.sigma_given
                              ? 1.959963984540054
                              : boost::math::quantile(boost::math::students_t(dof), 0.975);
  r.covariance.assign(np, std::vector<double>(np));
  for (int i = 0; i < np; ++i)
    for (int j = 0; j < np; ++j)
      r.covariance[i][j] = cu[i * np + j] * factor * scaling.scale[i] * scaling.scale[j];
  r.correlation = r.covariance;
  for (int i = 0; i < np; ++i) {
    r.standard_errors.push_back(std::sqrt(r.covariance[i][i]));
    r.intervals.push_back({r.estimates[i] - quantile * r.standard_errors[i],
                           r.estimates[i] + quantile * r.standard_errors[i]});
  }
  for (int i = 0; i < np; ++i)
    for (int j = 0; j < np; ++j) r.correlation[i][j] /= r.standard_errors[i] * r.standard_errors[j];
}

// The fitted parameters' names, bounds and first start (the model's values within the bounds: a
// nominal outside them, which the model warns of, starts on the bound).
FitResult Prepared(const Model& model, const std::vector<double>& base,
                   const std::vector<int>& fitted, const FitOptions& options) {
  std::string invalid;
  if (!options.IsValid(&invalid)) throw std::invalid_argument(invalid);
  const DesignSpace& design = model.design_space();
  FitResult r;
  if (fitted.empty()) throw std::invalid_argument("no parameter to fit");
  for (int index : fitted) {
    if (index < 0 || index >= design.size())
      throw std::invalid_argument(
          "'" + (index >= 0 ? model.parameter_names()[index] : std::string("?")) +
          "' is not a design parameter: a fitted value needs bounds (give it under `design:`)");
    r.names.push_back(design.names[index]);
    r.lower.push_back(design.lower[index]);
    r.upper.push_back(design.upper[index]);
    r.initial.push_back(std::clamp(base[index], design.lower[index], design.upper[index]));
  }
  return r;
}

// The multi-start fit of `residuals` and the uncertainty at its best end point.
void Fit(const FitResiduals& residuals, const FitOptions& options, const FitProgress& progress,
         FitResult& r) {
  const int np = residuals.parameter_count();
  r.residuals = residuals.residual_count();
  if (r.residuals <= np)
    throw std::invalid_argument(std::to_string(r.residuals) + " residuals for " +
                                std::to_string(np) +
                                " parameters: a fit needs more measured values than unknowns");
  const Scaling scaling(r);

  // The starts: the model's values, then a Sobol sequence over the bounds (its all-zero first
  // point skipped).
  std::vector<std::vector<double>> from = {r.initial};
  boost::random::sobol sequence(np);
  sequence.discard(np);
  const double unit = 1.0 / (static_cast<double>(sequence.max()) + 1.0);
  while (static_cast<int>(from.size()) < options.starts) {
    std::vector<double> x(np);
    for (int j = 0; j < np; ++j)
      x[j] = r.lower[j] + (r.upper[j] - r.lower[j]) * (sequence() * unit);
    from.push_back(x);
  }
  r.starts.resize(from.size());
  std::mutex reporting;
  int ended = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  ParallelRanges(static_cast<int>(from.size()), options.threads, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      r.starts[k] = RunStart(residuals, r, scaling, options, from[k]);
      if (!progress) continue;
      const std::lock_guard<std::mutex> lock(reporting);
      best_cost = std::min(best_cost, r.starts[k].cost);
      progress(++ended, static_cast<int>(from.size()), best_cost);
    }
  });
  for (std::size_t k = 1; k < r.starts.size(); ++k)
    if (r.starts[k].cost < r.starts[r.best_start].cost) r.best_start = static_cast<int>(k);
  const FitStart& best = r.starts[r.best_start];
  if (!std::isfinite(best.cost))
    throw std::invalid_argument("no start ended at a finite cost: " + best.termination);
  r.estimates = best.to;
  r.cost = best.cost;
  r.converged = best.converged;
  r.exact_jacobian = options.exact_jacobian && residuals.HasExactJacobian();
  for (int j = 0; j < np; ++j) {
    const double tolerance = 1e-9 * (r.upper[j] - r.lower[j]);
    r.at_bound.push_back(r.estimates[j] <= r.lower[j] + tolerance ||
                         r.estimates[j] >= r.upper[j] - tolerance);
  }
  Uncertainty(residuals, scaling, options, r);
}

}  // namespace

std::vector<double> WithFitted(std::vector<double> base, const std::vector<int>& fitted,
                               const double* x) {
  for (std::size_t j = 0; j < fitted.size(); ++j) base[fitted[j]] = x[j];
  return base;
}

FitResult FitOrderResponses(const Model& model, const std::vector<double>& base,
                            const std::vector<int>& fitted, const std::vector<OrderPoint>& points,
                            const FitOptions& options, const FitProgress& progress) {
  FitResult r = Prepared(model, base, fitted, options);
  const int given = static_cast<int>(
      std::count_if(points.begin(), points.end(), [](const OrderPoint& p) { return p.has_sigma; }));
  if (given != 0 && given != static_cast<int>(points.size()))
    throw std::invalid_argument("sigma is given for " + std::to_string(given) + " of the " +
                                std::to_string(points.size()) +
                                " points: give it for every point or for none");
  r.sigma_given = given != 0;
  const OrderResiduals residuals(model, base, fitted, points);
  Fit(residuals, options, progress, r);
  r.aperiodic_rpm = residuals.AperiodicSpeeds(r.estimates.data());
  return r;
}

FitResult FitTimeHistory(const Model& model, const std::vector<double>& base,
                         const std::vector<int>& fitted, const TimeData& data, double speed_rpm,
                         const FitOptions& options, const FitProgress& progress) {
  FitResult r = Prepared(model, base, fitted, options);
  Fit(TimeResiduals(model, base, fitted, data, speed_rpm, r.lower, r.upper), options, progress, r);
  return r;
}

std::vector<std::vector<double>> TimeHistoryAt(const Model& model,
                                               const std::vector<double>& params,
                                               const TimeData& data, double speed_rpm) {
  return TimeResiduals(model, params, {}, data, speed_rpm, {}, {}).Simulated(nullptr);
}

std::vector<std::array<double, 2>> OrderResponsesAt(const Model& model,
                                                    const std::vector<double>& params,
                                                    const std::vector<OrderPoint>& points) {
  const OrderResiduals residuals(model, params, {}, points);
  std::vector<std::array<double, 2>> out;
  for (const std::complex<double>& z : residuals.Responses(nullptr))
    out.push_back({std::abs(z), std::arg(z)});
  return out;
}

}  // namespace torsion
