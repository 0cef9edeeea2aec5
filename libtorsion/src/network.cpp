#include "torsion/network.hpp"

#include <algorithm>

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
  b.tail(n) = M.cast<std::complex<double>>().inverse() * torque;
  return b;
}

Eigen::RowVectorXd Network::OutputRow(int output) const {
  const int n = dofs();
  Eigen::RowVectorXd row(2 * n);
  row << outputs[output].angle, outputs[output].speed;
  return row;
}

Eigen::VectorXd Network::StaticAngles() const { return K.ldlt().solve(mean_torque); }

NetworkPhysics Network::Physics() const {
  NetworkPhysics physics = NetworkPhysics::kLinear;
  for (const auto& law : laws)
    physics = law.IsPiecewiseLinear() ? std::max(physics, NetworkPhysics::kPiecewiseLinear)
                                      : NetworkPhysics::kSmooth;
  return physics;
}

Eigen::MatrixXd Network::ReferenceStiffness() const {
  Eigen::MatrixXd k = K;
  for (const auto& law : laws) {
    StampCoupling(k, law.from, law.to, law.elastic.FirstContact().first);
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

Network Network::Linearized() const {
  Network linear = *this;
  linear.K = ReferenceStiffness();
  for (auto& output : linear.outputs) {
    if (output.law < 0) continue;
    const CouplingLaw& law = laws[output.law];
    const auto [k, c] = law.elastic.FirstContact();
    if (law.from >= 0) output.angle(law.from) += k, output.speed(law.from) += c;
    if (law.to >= 0) output.angle(law.to) -= k, output.speed(law.to) -= c;
    output.law = -1;
  }
  for (const auto& law : laws) {
    StampCoupling(linear.C, law.from, law.to, law.elastic.FirstContact().second);
  }
  linear.laws.clear();
  return linear;
}

}  // namespace torsion
