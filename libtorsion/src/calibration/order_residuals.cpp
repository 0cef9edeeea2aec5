#include "calibration/order_residuals.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace torsion {
namespace {

using Complex = std::complex<double>;
constexpr Complex kI(0.0, 1.0);

// The step of the assembly's differences: exact for values entering linearly, whatever it is.
double MatrixStep(double x) { return 1e-3 * (x != 0.0 ? std::abs(x) : 1.0); }
// The step of the residuals' central differences (∛ε relative: truncation and rounding balanced).
double ResidualStep(double x) { return 6e-6 * std::max(std::abs(x), 1e-3); }

const Eigen::VectorXcd* HarmonicOf(const Network& net, double order) {
  for (const auto& h : net.harmonics)
    if (h.order == order) return &h.torque;
  return nullptr;
}

}  // namespace

OrderResiduals::OrderResiduals(const Model& model, std::vector<double> base,
                               std::vector<int> fitted, std::vector<OrderPoint> points)
    : model_(model),
      base_(std::move(base)),
      fitted_(std::move(fitted)),
      points_(std::move(points)) {
  if (model_.physics() != NetworkPhysics::kLinear)
    throw std::invalid_argument(
        "fits to order responses of a model with coupling laws are not computed yet: fit its "
        "time history (--time RPM), or linear models only");
  std::map<double, int> speed_index;
  for (std::size_t p = 0; p < points_.size(); ++p) {
    const OrderPoint& point = points_[p];
    auto s = std::find(signals_.begin(), signals_.end(), point.signal);
    if (s == signals_.end()) s = signals_.insert(signals_.end(), point.signal);
    output_of_point_.push_back(static_cast<int>(s - signals_.begin()));
    first_.push_back(residual_count_);
    residual_count_ += point.has_phase ? 2 : 1;
    const auto [it, fresh] = speed_index.emplace(point.speed_rpm, static_cast<int>(speeds_.size()));
    if (fresh) speeds_.push_back({point.speed_rpm, {}});
    speeds_[it->second].points.push_back(static_cast<int>(p));
  }
}

std::vector<double> OrderResiduals::Parameters(const double* x) const {
  std::vector<double> params = base_;
  for (std::size_t j = 0; j < fitted_.size(); ++j) params[fitted_[j]] = x[j];
  return params;
}

void OrderResiduals::Solve(const double* x, std::vector<Complex>& z,
                           std::vector<std::vector<Complex>>* dz) const {
  const int np = parameter_count();
  const std::vector<double> params = Parameters(x);
  const Network net = model_.Assemble(params.data(), signals_);
  std::vector<Network> plus, minus;
  std::vector<double> step;
  if (dz) {
    for (int j = 0; j < np; ++j) {
      std::vector<double> p = params, m = params;
      step.push_back(MatrixStep(x[j]));
      p[fitted_[j]] += step[j];
      m[fitted_[j]] -= step[j];
      plus.push_back(model_.Assemble(p.data(), signals_));
      minus.push_back(model_.Assemble(m.data(), signals_));
    }
    dz->assign(points_.size(), std::vector<Complex>(np));
  }
  z.assign(points_.size(), Complex());
  const bool at_speed = net.SpeedDependent();
  for (const Speed& speed : speeds_) {
    const auto at = [&](const Network& n) { return at_speed ? n.AtSpeed(speed.rpm) : n; };
    const Network a = at(net);
    std::vector<Network> ap, am;
    for (int j = 0; dz && j < np; ++j) ap.push_back(at(plus[j])), am.push_back(at(minus[j]));
    const double omega = AngularSpeed(speed.rpm);
    std::vector<double> done;  // the orders solved at this speed
    for (int first : speed.points) {
      const double order = points_[first].order;
      if (std::find(done.begin(), done.end(), order) != done.end()) continue;
      done.push_back(order);
      const double w = order * omega;
      const auto dynamic = [&](const Network& n) -> Eigen::MatrixXcd {
        return (n.K - w * w * n.M).cast<Complex>() + kI * w * n.C.cast<Complex>();
      };
      const auto row = [&](const Network& n, int o) -> Eigen::RowVectorXcd {
        const Network::Output& out = n.outputs[o];
        return out.angle.cast<Complex>() + kI * w * out.speed.cast<Complex>();
      };
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(dynamic(a));
      const Eigen::VectorXcd X = lu.solve(*HarmonicOf(a, order));
      std::vector<Eigen::VectorXcd> dX;
      for (int j = 0; dz && j < np; ++j) {
        const double scale = 1.0 / (2.0 * step[j]);
        const Eigen::MatrixXcd dH = (dynamic(ap[j]) - dynamic(am[j])) * scale;
        const Eigen::VectorXcd dF = (*HarmonicOf(ap[j], order) - *HarmonicOf(am[j], order)) * scale;
        dX.push_back(lu.solve(dF - dH * X));
      }
      for (int p : speed.points) {
        if (points_[p].order != order) continue;
        const int o = output_of_point_[p];
        z[p] = kI * (row(a, o) * X)(0);
        for (int j = 0; dz && j < np; ++j) {
          const Eigen::RowVectorXcd drow = (row(ap[j], o) - row(am[j], o)) / (2.0 * step[j]);
          (*dz)[p][j] = kI * ((drow * X)(0) + (row(a, o) * dX[j])(0));
        }
      }
    }
  }
}

void OrderResiduals::Residuals(const std::vector<Complex>& z, double* residuals) const {
  for (std::size_t p = 0; p < points_.size(); ++p) {
    const OrderPoint& point = points_[p];
    double* r = residuals + first_[p];
    if (point.has_phase) {
      const Complex d = (z[p] - std::polar(point.amplitude, point.phase)) / point.sigma;
      r[0] = d.real(), r[1] = d.imag();
    } else {
      r[0] = (std::abs(z[p]) - point.amplitude) / point.sigma;
    }
  }
}

std::vector<Complex> OrderResiduals::Responses(const double* x) const {
  std::vector<Complex> z;
  Solve(x, z, nullptr);
  return z;
}

void OrderResiduals::Evaluate(const double* x, double* residuals, double* jacobian,
                              bool exact) const {
  const int np = parameter_count();
  std::vector<Complex> z;
  if (!jacobian || !exact) {
    Solve(x, z, nullptr);
    Residuals(z, residuals);
    if (!jacobian) return;
    std::vector<double> xs(x, x + np), up(residual_count_), down(residual_count_);
    for (int j = 0; j < np; ++j) {
      const double h = ResidualStep(x[j]);
      xs[j] = x[j] + h;
      Solve(xs.data(), z, nullptr);
      Residuals(z, up.data());
      xs[j] = x[j] - h;
      Solve(xs.data(), z, nullptr);
      Residuals(z, down.data());
      xs[j] = x[j];
      for (int r = 0; r < residual_count_; ++r)
        jacobian[r * np + j] = (up[r] - down[r]) / (2.0 * h);
    }
    return;
  }
  std::vector<std::vector<Complex>> dz;
  Solve(x, z, &dz);
  Residuals(z, residuals);
  for (std::size_t p = 0; p < points_.size(); ++p) {
    const OrderPoint& point = points_[p];
    double* row = jacobian + first_[p] * np;
    for (int j = 0; j < np; ++j) {
      const Complex d = dz[p][j] / point.sigma;
      if (point.has_phase) {
        row[j] = d.real(), row[np + j] = d.imag();
      } else {
        const double magnitude = std::abs(z[p]);
        row[j] = magnitude > 0 ? (std::conj(z[p]) * d).real() / magnitude : 0.0;
      }
    }
  }
}

}  // namespace torsion
