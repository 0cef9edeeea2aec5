#include "solvers/linear/van_loan.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace torsion {

bool VanLoanSolver::Prepare(const Network& net) {
  net_ = &net;
  a_ = net.StateMatrix();
  if (!a_.allFinite()) return false;
  // Eigenvalues only (no eigenvectors), robust also for defective matrices.
  decay_ = a_.eigenvalues().real().cwiseAbs().maxCoeff();
  b0_ = net.StateInput(net.mean_torque.cast<std::complex<double>>()).real();
  rows_ = net.OutputRows();
  static_output_ = net.StaticOutputs();
  return true;
}

void VanLoanSolver::Compute(double speed_rpm, SignalStats* stats) {
  const Network& net = *net_;
  const int n = net.states();
  const int nh = static_cast<int>(net.harmonics.size());
  const int size = n + 1 + 2 * nh;  // s = [x; 1; cos Ω_h t; sin Ω_h t ...]
  const double omega = AngularSpeed(speed_rpm);

  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(size, size);
  a.topLeftCorner(n, n) = a_;
  a.block(0, n, n, 1) = b0_;
  for (int h = 0; h < nh; ++h) {
    const int c = n + 1 + 2 * h, s = c + 1;
    const double big_omega = net.harmonics[h].order * omega;
    const Eigen::VectorXcd b = net.StateInput(net.harmonics[h].torque);
    // Re(b e^{iΩt}) = Re(b) cos Ωt − Im(b) sin Ωt
    a.block(0, c, n, 1) = b.real();
    a.block(0, s, n, 1) = -b.imag();
    a(c, s) = -big_omega;  // d/dt cos = −Ω sin
    a(s, c) = big_omega;   // d/dt sin =  Ω cos
  }
  Eigen::VectorXd s0 = Eigen::VectorXd::Zero(size);
  s0(n) = 1.0;
  for (int h = 0; h < nh; ++h) s0(n + 1 + 2 * h) = 1.0;

  // The augmented exponentials hold e^{−Āδ}, which overflows for the fast-decaying modes over
  // a long window. So the window is cut into J pieces of length δ with |Re λ|·δ ≤ 1; both
  // integrals are linear in what they integrate, hence with s_j = e^{Ājδ} s(t0):
  //   ∫ s dt = Ψ(δ) Σ_j s_j,   ∫ s sᵀ dt = L_δ(Σ_j s_j s_jᵀ),  L_δ(P) = ∫_0^δ e^{Āτ} P e^{Āᵀτ} dτ.
  auto pieces = [&](double length) {
    return std::max(1, static_cast<int>(std::ceil(length * std::max(decay_, 1e-12))));
  };
  Eigen::VectorXd start = s0;
  if (t0_ > 0) {
    const int j0 = pieces(t0_);
    const Eigen::MatrixXd step = (a * (t0_ / j0)).exp();
    for (int j = 0; j < j0; ++j) start = step * start;
  }
  const int pieces_d = pieces(duration_);
  const double delta = duration_ / pieces_d;
  const Eigen::MatrixXd step = (a * delta).exp();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(size);
  Eigen::MatrixXd sum_outer = Eigen::MatrixXd::Zero(size, size);
  Eigen::VectorXd s_j = start;
  for (int j = 0; j < pieces_d; ++j) {
    sum += s_j;
    sum_outer.noalias() += s_j * s_j.transpose();
    s_j = step * s_j;
  }

  // Ψ(δ) = ∫_0^δ e^{Āτ} dτ: the top-right block of exp([[Ā, I],[0, 0]] δ).
  Eigen::MatrixXd mean_block = Eigen::MatrixXd::Zero(2 * size, 2 * size);
  mean_block.topLeftCorner(size, size) = a;
  mean_block.topRightCorner(size, size).setIdentity();
  const Eigen::VectorXd integral = (mean_block * delta).exp().topRightCorner(size, size) * sum;

  // L_δ(P): exp([[−Ā, P],[0, Āᵀ]] δ) = [[·, G],[0, F]] and L_δ(P) = Fᵀ G.
  Eigen::MatrixXd square_block = Eigen::MatrixXd::Zero(2 * size, 2 * size);
  square_block.topLeftCorner(size, size) = -a;
  square_block.topRightCorner(size, size) = sum_outer;
  square_block.bottomRightCorner(size, size) = a.transpose();
  const Eigen::MatrixXd e = (square_block * delta).exp();
  const Eigen::MatrixXd gram =
      e.bottomRightCorner(size, size).transpose() * e.topRightCorner(size, size);

  for (int o = 0; o < rows_.rows(); ++o) {
    // z = y − y_static keeps the large static offset out of the variance.
    Eigen::VectorXd c = Eigen::VectorXd::Zero(size);
    c.head(n) = rows_.row(o).transpose();
    c(n) = -static_output_(o);
    stats[o] = StatsFromMoments(static_output_(o), c.dot(integral) / duration_,
                                c.dot(gram * c) / duration_);
  }
}

}  // namespace torsion
