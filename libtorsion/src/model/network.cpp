#include "torsion/network.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace torsion {

Eigen::MatrixXd Network::StateMatrix() const {
  const int n = dofs();
  const Eigen::MatrixXd m_inv = M.inverse();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -m_inv * K;
  a.bottomRightCorner(n, n) = -m_inv * C;
  return a;
}

Eigen::VectorXcd Network::StateInput(const Eigen::VectorXcd& torque) const {
  const int n = dofs();
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(2 * n);
  const Eigen::LLT<Eigen::MatrixXd> m(M);  // M is symmetric positive definite
  b.tail(n).real() = m.solve(torque.real());
  b.tail(n).imag() = m.solve(torque.imag());
  return b;
}

Eigen::RowVectorXd Network::OutputRow(int output) const {
  const int n = dofs();
  Eigen::RowVectorXd row(2 * n);
  row << outputs[output].angle, outputs[output].speed;
  return row;
}

Eigen::VectorXd StaticSolve(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m,
                            const Eigen::VectorXd& f, int rigid) {
  if (rigid == 0) return k.ldlt().solve(f);
  // K = M Φ Λ Φᵀ M with ΦᵀMΦ = I; the first `rigid` eigenvalues are the rigid modes' zeros.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(k, m);
  const int n = static_cast<int>(k.rows());
  const Eigen::MatrixXd elastic = eigen.eigenvectors().rightCols(n - rigid);
  const Eigen::VectorXd modal = elastic.transpose() * f;
  return elastic * modal.cwiseQuotient(eigen.eigenvalues().tail(n - rigid));
}

Eigen::VectorXd Network::StaticAngles() const {
  return StaticSolve(K, M, mean_torque, rigid_modes);
}

Eigen::MatrixXd Network::RigidModes() const {
  if (rigid_modes == 0) return Eigen::MatrixXd::Zero(dofs(), 0);
  // (Laws at their first slopes: a coupling with a gap still ties its nodes together.
  // Pendulums at some speed: the rigid modes, with every swing at 0, do not depend on it.)
  Eigen::MatrixXd k = ReferenceStiffness();
  if (K_speed.size() > 0) k += 1e4 * K_speed;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(k, M);
  return eigen.eigenvectors().leftCols(rigid_modes);
}

Eigen::VectorXd Network::RigidMeanTorque() const { return RigidModes().transpose() * mean_torque; }

bool Network::MeanTorqueBalanced() const {
  if (rigid_modes == 0) return true;
  const Eigen::MatrixXd modes = RigidModes();
  for (int k = 0; k < rigid_modes; ++k) {
    const double net = modes.col(k).dot(mean_torque);
    const double size = modes.col(k).cwiseAbs().dot(mean_torque.cwiseAbs());
    if (std::abs(net) > 1e-9 * size) return false;
  }
  return true;
}

void Network::BalanceMeanTorque() {
  if (balance_directions.empty() || rigid_modes == 0) return;
  const Eigen::MatrixXd rigid = RigidModes();
  Eigen::MatrixXd directions(dofs(), balance_directions.size());
  for (std::size_t b = 0; b < balance_directions.size(); ++b)
    directions.col(static_cast<Eigen::Index>(b)) = balance_directions[b];
  // Φᵀ(f + D·a) = 0: one equation per rigid mode, one unknown per balancing torque.
  const Eigen::MatrixXd drive = rigid.transpose() * directions;
  const Eigen::VectorXd means =
      drive.completeOrthogonalDecomposition().solve(-rigid.transpose() * mean_torque);
  mean_torque += directions * means;
  balanced_means.resize(balance_directions.size(), 0.0);
  for (std::size_t b = 0; b < balanced_means.size(); ++b) balanced_means[b] += means(b);
}

std::pair<long, long> Network::BaseOrder() const {
  constexpr long kMaxOrderDenominator = 120;
  if (harmonics.empty()) return {0, 1};
  for (long q = 1; q <= kMaxOrderDenominator; ++q) {
    long g = 0;
    bool whole = true;
    for (const auto& h : harmonics) {
      const double multiple = std::abs(h.order) * static_cast<double>(q);
      const long rounded = std::lround(multiple);
      if (rounded == 0 || std::abs(multiple - static_cast<double>(rounded)) > 1e-9 * multiple) {
        whole = false;
        break;
      }
      g = std::gcd(g, rounded);
    }
    if (whole) return {g, q};
  }
  return {0, 1};
}

NetworkPhysics Network::Physics() const {
  NetworkPhysics physics = NetworkPhysics::kLinear;
  for (const auto& law : laws)
    physics = law.IsPiecewiseLinear() ? std::max(physics, NetworkPhysics::kPiecewiseLinear)
                                      : NetworkPhysics::kSmooth;
  return physics;
}

void Network::ChangeCoordinates(const Eigen::MatrixXd& map) {
  M = map.transpose() * M * map;
  C = map.transpose() * C * map;
  K = map.transpose() * K * map;
  if (K_speed.size() > 0) K_speed = map.transpose() * K_speed * map;
  mean_torque = map.transpose() * mean_torque;
  for (auto& h : harmonics) {
    h.torque = map.transpose().cast<std::complex<double>>() * h.torque;
    if (h.torque_speed.size() > 0)
      h.torque_speed = map.transpose().cast<std::complex<double>>() * h.torque_speed;
  }
  for (auto& o : outputs) {
    o.angle = o.angle * map;
    o.speed = o.speed * map;
  }
  for (auto& law : laws) law.twist = law.twist * map;
  for (auto& t : speed_torques) t.direction = map.transpose() * t.direction;
  for (auto& t : time_torques) t.direction = map.transpose() * t.direction;
  for (auto& d : balance_directions) d = map.transpose() * d;
  node_map = map;
}

Network Network::AtSpeed(double speed_rpm) const {
  Network at = *this;
  if (!SpeedDependent()) return at;
  const double omega = AngularSpeed(speed_rpm);
  if (K_speed.size() > 0) {
    at.K += omega * omega * K_speed;
    at.K_speed.resize(0, 0);
  }
  for (auto& h : at.harmonics) {
    if (h.torque_speed.size() == 0) continue;
    h.torque += omega * omega * h.torque_speed;
    h.torque_speed.resize(0);
  }
  for (const SpeedTorque& t : speed_torques) {
    const double amplitude = t.amplitude.At(speed_rpm);
    if (t.harmonic < 0) {
      at.mean_torque += amplitude * t.direction;
    } else {  // a·sin(Ωt + φ) = Re(−i·a·e^{iφ} · e^{iΩt}), as Model::Assemble
      const std::complex<double> value =
          std::complex<double>(0.0, -amplitude) * std::polar(1.0, t.phase.At(speed_rpm));
      at.harmonics[t.harmonic].torque += value * t.direction.cast<std::complex<double>>();
    }
  }
  at.speed_torques.clear();
  at.BalanceMeanTorque();
  return at;
}

Eigen::MatrixXd Network::ReferenceStiffness() const {
  Eigen::MatrixXd k = K;
  for (const auto& law : laws) {
    StampTwist(k, law.twist, law.elastic.FirstContact().first);
  }
  return k;
}

Eigen::MatrixXd Network::OutputRows() const {
  Eigen::MatrixXd rows(outputs.size(), states());
  for (std::size_t o = 0; o < outputs.size(); ++o) rows.row(o) = OutputRow(static_cast<int>(o));
  return rows;
}

Eigen::VectorXd Network::StaticOutputs() const {
  const Eigen::VectorXd theta = StaticAngles();
  Eigen::VectorXd values(outputs.size());
  for (std::size_t o = 0; o < outputs.size(); ++o) values(o) = outputs[o].angle.dot(theta);
  return values;
}

}  // namespace torsion
