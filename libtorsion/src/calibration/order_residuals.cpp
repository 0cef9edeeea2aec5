#include "calibration/order_residuals.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "torsion/calibration.hpp"
#include "torsion/order_response.hpp"

namespace torsion {
namespace {

using Complex = std::complex<double>;
constexpr Complex kI(0.0, 1.0);

// The step of the assembly's differences: exact for values entering linearly, whatever it is.
double MatrixStep(double x) { return 1e-3 * (x != 0.0 ? std::abs(x) : 1.0); }

std::vector<int> BlockSizes(const std::vector<OrderPoint>& points) {
  std::vector<int> sizes;
  for (const OrderPoint& p : points) sizes.push_back(p.has_phase ? 2 : 1);
  return sizes;
}

}  // namespace

OrderResiduals::OrderResiduals(const Model& model, std::vector<double> base,
                               std::vector<int> fitted, std::vector<OrderPoint> points)
    : FitResiduals(static_cast<int>(fitted.size()), BlockSizes(points)),
      model_(model),
      base_(std::move(base)),
      fitted_(std::move(fitted)),
      points_(std::move(points)),
      linear_(model_.physics() == NetworkPhysics::kLinear) {
  std::map<double, int> speed_index;
  for (std::size_t p = 0; p < points_.size(); ++p) {
    const OrderPoint& point = points_[p];
    auto s = std::find(signals_.begin(), signals_.end(), point.signal);
    if (s == signals_.end()) s = signals_.insert(signals_.end(), point.signal);
    output_of_point_.push_back(static_cast<int>(s - signals_.begin()));
    first_.push_back(p == 0 ? 0 : first_.back() + blocks()[p - 1]);
    const auto [it, fresh] = speed_index.emplace(point.speed_rpm, static_cast<int>(speeds_.size()));
    if (fresh) speeds_.push_back({point.speed_rpm, {}});
    speeds_[it->second].points.push_back(static_cast<int>(p));
    if (std::find(orders_.begin(), orders_.end(), point.order) == orders_.end())
      orders_.push_back(point.order);
  }
  // Ascending: the periodic orbits of coupling laws are continued from speed to speed.
  std::sort(speeds_.begin(), speeds_.end(),
            [](const Speed& a, const Speed& b) { return a.rpm < b.rpm; });
}

namespace {

// The derivatives of a network's matrices, torques and output rows along one parameter, from
// the network assembled at x + h and at x − h.
struct NetworkDerivative {
  Eigen::MatrixXd K, M, C;
  std::vector<Eigen::VectorXcd> harmonics;
  std::vector<Eigen::RowVectorXd> angle, speed;

  NetworkDerivative(const Network& plus, const Network& minus, double h) {
    const double scale = 1.0 / (2.0 * h);
    K = (plus.K - minus.K) * scale, M = (plus.M - minus.M) * scale, C = (plus.C - minus.C) * scale;
    for (std::size_t k = 0; k < plus.harmonics.size(); ++k)
      harmonics.push_back((plus.harmonics[k].torque - minus.harmonics[k].torque) * scale);
    for (std::size_t o = 0; o < plus.outputs.size(); ++o) {
      angle.push_back((plus.outputs[o].angle - minus.outputs[o].angle) * scale);
      speed.push_back((plus.outputs[o].speed - minus.outputs[o].speed) * scale);
    }
  }
};

// The torques of one order, on every node they act on (an engine's throws add as phasors).
Eigen::VectorXcd OrderTorque(const Network& net, double order,
                             const std::vector<Eigen::VectorXcd>& torques) {
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(net.dofs());
  for (std::size_t k = 0; k < net.harmonics.size(); ++k)
    if (net.harmonics[k].order == order) f += torques[k];
  return f;
}

}  // namespace

std::vector<double> OrderResiduals::Rpm() const {
  std::vector<double> rpm;
  for (const Speed& speed : speeds_) rpm.push_back(speed.rpm);
  return rpm;
}

std::vector<double> OrderResiduals::AperiodicSpeeds(const double* x) const {
  if (linear_) return {};
  const std::vector<double> params = WithFitted(base_, fitted_, x);
  const OrderResponse r = ComputeOrderResponse(model_.Assemble(params.data(), signals_), Rpm(),
                                               orders_, kOrbitTolerance);
  std::vector<double> out;
  for (std::size_t i = 0; i < speeds_.size(); ++i)
    if (r.orbits[i].kind == OrbitStatus::Kind::kAperiodic) out.push_back(speeds_[i].rpm);
  return out;
}

void OrderResiduals::SolveOrbits(const Network& net, std::vector<Complex>& z) const {
  const OrderResponse r = ComputeOrderResponse(net, Rpm(), orders_, kOrbitTolerance);
  z.assign(points_.size(), Complex());
  for (std::size_t i = 0; i < speeds_.size(); ++i)
    for (int p : speeds_[i].points) {
      const std::size_t q =
          std::find(orders_.begin(), orders_.end(), points_[p].order) - orders_.begin();
      const int o = output_of_point_[p];
      z[p] = std::polar(r.amplitude[o][q][i], r.phase[o][q][i]);
    }
}

void OrderResiduals::Solve(const double* x, std::vector<Complex>& z,
                           std::vector<std::vector<Complex>>* dz) const {
  const int np = parameter_count();
  const std::vector<double> params = WithFitted(base_, fitted_, x);
  const Network net = model_.Assemble(params.data(), signals_);
  if (!net.IsLinear()) return SolveOrbits(net, z);  // differentiated by differences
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
  // Pendulums and tabled torques make every matrix a function of the speed: then the networks
  // and their derivatives are made at each speed, else once.
  const bool at_speed = net.SpeedDependent();
  const auto derivatives = [&](double rpm) {
    std::vector<NetworkDerivative> d;
    for (int j = 0; dz && j < np; ++j)
      d.push_back(at_speed ? NetworkDerivative(plus[j].AtSpeed(rpm), minus[j].AtSpeed(rpm), step[j])
                           : NetworkDerivative(plus[j], minus[j], step[j]));
    return d;
  };
  std::vector<NetworkDerivative> d = at_speed ? std::vector<NetworkDerivative>() : derivatives(0);
  for (const Speed& speed : speeds_) {
    const Network speed_net = at_speed ? net.AtSpeed(speed.rpm) : Network();
    const Network& a = at_speed ? speed_net : net;
    if (at_speed) d = derivatives(speed.rpm);
    const double omega = AngularSpeed(speed.rpm);
    std::vector<double> done;  // the orders solved at this speed
    for (int first : speed.points) {
      const double order = points_[first].order;
      if (std::find(done.begin(), done.end(), order) != done.end()) continue;
      done.push_back(order);
      const double w = order * omega;
      std::vector<Eigen::VectorXcd> torques;
      for (const auto& harmonic : a.harmonics) torques.push_back(harmonic.torque);
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu((a.K - w * w * a.M).cast<Complex>() +
                                                     kI * w * a.C.cast<Complex>());
      const Eigen::VectorXcd X = lu.solve(OrderTorque(a, order, torques));
      std::vector<Eigen::VectorXcd> dX;
      for (int j = 0; dz && j < np; ++j) {
        const Eigen::MatrixXcd dH =
            (d[j].K - w * w * d[j].M).cast<Complex>() + kI * w * d[j].C.cast<Complex>();
        dX.push_back(lu.solve(OrderTorque(a, order, d[j].harmonics) - dH * X));
      }
      for (int p : speed.points) {
        if (points_[p].order != order) continue;
        const int o = output_of_point_[p];
        const Eigen::RowVectorXcd row =
            a.outputs[o].angle.cast<Complex>() + kI * w * a.outputs[o].speed.cast<Complex>();
        z[p] = kI * (row * X)(0);
        for (int j = 0; dz && j < np; ++j) {
          const Eigen::RowVectorXcd drow =
              d[j].angle[o].cast<Complex>() + kI * w * d[j].speed[o].cast<Complex>();
          (*dz)[p][j] = kI * ((drow * X)(0) + (row * dX[j])(0));
        }
      }
    }
  }
}

void OrderResiduals::Weighted(const std::vector<Complex>& z, double* residuals) const {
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

double OrderResiduals::DifferenceStep(int, double x) const {
  return (linear_ ? 6e-6 : kOrbitStep) * std::max(std::abs(x), 1e-3);
}

void OrderResiduals::Residuals(const double* x, double* residuals) const {
  std::vector<Complex> z;
  Solve(x, z, nullptr);
  Weighted(z, residuals);
}

bool OrderResiduals::ExactJacobian(const double* x, double* residuals, double* jacobian) const {
  if (!linear_) return false;
  const int np = parameter_count();
  std::vector<Complex> z;
  std::vector<std::vector<Complex>> dz;
  Solve(x, z, &dz);
  Weighted(z, residuals);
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
  return true;
}

}  // namespace torsion
