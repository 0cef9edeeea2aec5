#include "torsion/modes.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace torsion {

std::vector<Mode> ComputeModes(const LinearNetwork& net) {
  const int n = net.dofs();
  const double two_pi = 2.0 * 3.14159265358979323846;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> undamped(net.K, net.M);
  Eigen::EigenSolver<Eigen::MatrixXd> damped(net.StateMatrix());

  std::vector<Mode> modes(n);
  std::vector<bool> taken(2 * n, false);
  for (int i = 0; i < n; ++i) {
    Mode& mode = modes[i];
    const double omega = std::sqrt(std::max(undamped.eigenvalues()(i), 0.0));
    mode.frequency_hz = omega / two_pi;
    Eigen::VectorXd shape = undamped.eigenvectors().col(i);
    Eigen::Index largest;
    shape.cwiseAbs().maxCoeff(&largest);
    mode.shape = shape / shape(largest);

    // The oscillatory state-space mode whose angle part is most like this shape (MAC).
    int best = -1;
    double best_mac = 0.0;
    for (int k = 0; k < 2 * n; ++k) {
      const std::complex<double> lambda = damped.eigenvalues()(k);
      if (taken[k] || lambda.imag() <= 0) continue;
      const Eigen::VectorXcd phi = damped.eigenvectors().col(k).head(n);
      const double mac = std::norm(phi.dot(shape.cast<std::complex<double>>())) /
                         (phi.squaredNorm() * shape.squaredNorm());
      if (mac > best_mac) best_mac = mac, best = k;
    }
    if (best >= 0 && best_mac > 0.5) {
      taken[best] = true;
      const std::complex<double> lambda = damped.eigenvalues()(best);
      mode.damped_frequency_hz = lambda.imag() / two_pi;
      mode.damping_ratio = -lambda.real() / std::abs(lambda);
    } else {
      // Overdamped: two real roots with λ1·λ2 = ω_n², λ1 + λ2 = −2ζω_n (modal estimate of the sum).
      mode.overdamped = true;
      const Eigen::VectorXd phi = undamped.eigenvectors().col(i);  // mass-normalized
      mode.damping_ratio = omega > 0 ? phi.dot(net.C * phi) / (2.0 * omega) : 0.0;
    }
  }
  return modes;
}

}  // namespace torsion
