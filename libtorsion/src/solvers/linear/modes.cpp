#include "torsion/modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace torsion {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// How well oscillatory eigenvalue k belongs to undamped mode i: the shape correlation (MAC of
// the angle part) times the closeness of |λ| to ω_n (|λ| = ω_n exactly for one degree of
// freedom). Shape alone is not enough: a heavily damped rigid-like mode and the lightly damped
// mode above it can have nearly the same shape.
double PairScore(double mac, double omega, double magnitude) {
  const double hi = std::max(omega, magnitude), lo = std::min(omega, magnitude);
  return hi > 0 ? mac * lo / hi : mac;
}

}  // namespace

std::vector<Mode> ComputeModes(const Network& net, int rigid_modes) {
  if (net.SpeedDependent())
    throw std::invalid_argument(
        "the modes of a network with centrifugal pendulums depend on the engine speed: compute "
        "them at one speed (Network::AtSpeed)");
  const int n = net.dofs();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> undamped(net.K, net.M);
  const Eigen::MatrixXd& phi = undamped.eigenvectors();  // mass-normalized shapes
  // The damped modes from the state matrix in the undamped modal coordinates η (q = Φη), each
  // displacement scaled by its own ω_k: z = [ω∘η; η̇], ż = [[0, Ω], [−Ω, −ΦᵀCΦ]]·z. Without
  // damping that matrix is skew-symmetric, so its eigenvalues are ±iω_k to rounding of the
  // largest ω; the plain state matrix [[0, I], [−M⁻¹K, −M⁻¹C]], unbalanced, lost about five
  // digits (ζ = 2.7e-8 for an undamped chain). A rigid mode (ω = 0) keeps the scale 1.
  Eigen::VectorXd scale(n), omega2(n);
  for (int i = 0; i < n; ++i) {
    omega2(i) = i < rigid_modes ? 0.0 : std::max(undamped.eigenvalues()(i), 0.0);
    scale(i) = omega2(i) > 0 ? std::sqrt(omega2(i)) : 1.0;
  }
  Eigen::MatrixXd state = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  state.topRightCorner(n, n) = scale.asDiagonal();
  state.bottomLeftCorner(n, n) = (-omega2.cwiseQuotient(scale)).asDiagonal();
  state.bottomRightCorner(n, n) = -phi.transpose() * net.C * phi;
  Eigen::EigenSolver<Eigen::MatrixXd> damped(state);
  // Both are computed once: EigenSolver rebuilds the complex eigenvectors on every call.
  const Eigen::VectorXcd lambda = damped.eigenvalues();
  const Eigen::MatrixXcd vectors = damped.eigenvectors();

  std::vector<int> oscillatory;  // one eigenvalue of each conjugate pair: Im λ > 0
  for (int k = 0; k < 2 * n; ++k)
    if (lambda(k).imag() > 0) oscillatory.push_back(k);
  const int p = static_cast<int>(oscillatory.size());
  Eigen::MatrixXcd angles(n, p);  // q = Φ·η, η = z_top / scale
  for (int j = 0; j < p; ++j)
    angles.col(j) =
        phi.cast<std::complex<double>>() *
        vectors.col(oscillatory[j]).head(n).cwiseQuotient(scale.cast<std::complex<double>>());

  // MAC of every undamped shape with every oscillatory angle part, by one matrix product.
  const Eigen::MatrixXcd overlap = phi.cast<std::complex<double>>().transpose() * angles;
  const Eigen::VectorXd shape_norms = phi.colwise().squaredNorm().transpose();
  const Eigen::VectorXd angle_norms = angles.colwise().squaredNorm().transpose();

  std::vector<Mode> modes(n);
  std::vector<double> omega(n);
  for (int i = 0; i < n; ++i) {
    omega[i] = i < rigid_modes ? 0.0 : std::sqrt(std::max(undamped.eigenvalues()(i), 0.0));
    modes[i].frequency_hz = omega[i] / kTwoPi;
    // Per inertia node (through gears and condensed massless nodes), largest component +1.
    const Eigen::VectorXd nodes = net.node_map.size() ? Eigen::VectorXd(net.node_map * phi.col(i))
                                                      : Eigen::VectorXd(phi.col(i));
    Eigen::Index largest;
    nodes.cwiseAbs().maxCoeff(&largest);
    modes[i].shape = nodes / nodes(largest);
  }

  // Every oscillatory pair belongs to exactly one mode: assign all pairs at once, best score
  // first (greedy on the assignment problem); the modes left without a pair are overdamped.
  std::vector<std::tuple<double, int, int>> candidates;  // (score, mode, pair)
  candidates.reserve(static_cast<std::size_t>(n) * p);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < p; ++j) {
      const double mac = std::norm(overlap(i, j)) / (shape_norms(i) * angle_norms(j));
      candidates.emplace_back(PairScore(mac, omega[i], std::abs(lambda(oscillatory[j]))), i, j);
    }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) > std::get<0>(b);
    return std::make_pair(std::get<1>(a), std::get<2>(a)) <
           std::make_pair(std::get<1>(b), std::get<2>(b));
  });
  std::vector<int> pair_of(n, -1);
  std::vector<bool> pair_taken(p, false);
  for (const auto& [score, i, j] : candidates) {
    if (pair_of[i] >= 0 || pair_taken[j]) continue;
    pair_of[i] = j;
    pair_taken[j] = true;
  }

  for (int i = 0; i < n; ++i) {
    Mode& mode = modes[i];
    if (i < rigid_modes) {
      mode.rigid_body = true;
      mode.frequency_hz = 0.0;
    } else if (pair_of[i] >= 0) {
      const std::complex<double> l = lambda(oscillatory[pair_of[i]]);
      mode.damped_frequency_hz = l.imag() / kTwoPi;
      mode.damping_ratio = -l.real() / std::abs(l);
    } else {
      // Overdamped: two real roots with λ1·λ2 = ω_n², λ1 + λ2 = −2ζω_n (modal estimate of the sum).
      mode.overdamped = true;
      mode.damping_ratio =
          omega[i] > 0 ? phi.col(i).dot(net.C * phi.col(i)) / (2.0 * omega[i]) : 0.0;
    }
  }
  return modes;
}

}  // namespace torsion
