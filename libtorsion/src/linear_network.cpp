#include "torsion/linear_network.hpp"

namespace torsion {

Eigen::MatrixXd LinearNetwork::StateMatrix() const {
  const int n = dofs();
  const Eigen::MatrixXd m_inv = M.inverse();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -m_inv * K;
  a.bottomRightCorner(n, n) = -m_inv * C;
  return a;
}

Eigen::VectorXcd LinearNetwork::StateInput(const Eigen::VectorXcd& torque) const {
  const int n = dofs();
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(2 * n);
  b.tail(n) = M.cast<std::complex<double>>().inverse() * torque;
  return b;
}

Eigen::RowVectorXd LinearNetwork::OutputRow(int output) const {
  const int n = dofs();
  Eigen::RowVectorXd row(2 * n);
  row << outputs[output].angle, outputs[output].speed;
  return row;
}

Eigen::VectorXd LinearNetwork::StaticAngles() const { return K.ldlt().solve(mean_torque); }

Eigen::MatrixXd LinearNetwork::OutputRows() const {
  Eigen::MatrixXd rows(outputs.size(), states());
  for (std::size_t o = 0; o < outputs.size(); ++o) rows.row(o) = OutputRow(static_cast<int>(o));
  return rows;
}

Eigen::VectorXd LinearNetwork::StaticOutputs() const {
  const Eigen::VectorXd theta = StaticAngles();
  Eigen::VectorXd values(outputs.size());
  for (std::size_t o = 0; o < outputs.size(); ++o) values(o) = outputs[o].angle.dot(theta);
  return values;
}

}  // namespace torsion
