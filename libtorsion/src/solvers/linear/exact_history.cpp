#include "solvers/linear/exact_history.hpp"

#include <cmath>
#include <complex>

#include "solvers/linear/state_modes.hpp"
#include "torsion/transient.hpp"

namespace torsion {
namespace {

using Complex = std::complex<double>;

// ∫₀ᵀ e^{λ(T−u)}·u du = (e^{λT} − 1 − λT)/λ², by its series where λT is small.
Complex RampResponse(Complex lambda, double t) {
  const Complex x = lambda * t;
  if (std::abs(x) < 0.5) {
    Complex sum = 0.0, term = t * t / 2.0;  // Σ_k x^k T²/(k+2)!
    for (int k = 0; k < 30 && std::abs(term) > 1e-18 * std::abs(sum); ++k) {
      sum += term;
      term *= x / double(k + 3);
    }
    return sum;
  }
  return (std::exp(x) - 1.0 - x) / (lambda * lambda);
}

// ∫₀ᵗ e^{λ(t−s)} e^{iΩs} ds = (e^{iΩt} − e^{λt})/(iΩ − λ), without overflow or cancellation.
Complex HarmonicResponse(Complex lambda, double omega, double t) {
  const Complex a = Complex(0.0, omega) - lambda;
  if (std::abs(a) * t < 0.5) return std::exp(lambda * t) * WindowIntegral(a, 0.0, t);
  return (std::polar(1.0, omega * t) - std::exp(lambda * t)) / a;
}

// A profile as v₀ from t = 0 plus steps J and slope changes Δσ at its row times.
struct ProfileEvent {
  double time, jump, slope_change;
};
std::vector<ProfileEvent> Events(const TimeProfile& p) {
  std::vector<ProfileEvent> events;
  double slope_before = 0.0;
  for (std::size_t i = 0; i < p.time_s.size();) {
    std::size_t j = i;
    while (j + 1 < p.time_s.size() && p.time_s[j + 1] == p.time_s[i]) ++j;
    const double slope_after = j + 1 < p.time_s.size()
                                   ? (p.value[j + 1] - p.value[j]) / (p.time_s[j + 1] - p.time_s[j])
                                   : 0.0;
    events.push_back({p.time_s[i], p.value[j] - p.value[i], slope_after - slope_before});
    slope_before = slope_after;
    i = j + 1;
  }
  return events;
}

}  // namespace

std::optional<TimeHistory> ExactTimeHistory(const Network& network, double speed_rpm, double end_s,
                                            double step_s) {
  // (A free part's rigid mode is a double zero: a Jordan block, no eigenvector basis.)
  if (!network.IsLinear() || network.rigid_modes > 0) return std::nullopt;
  const Network net = network.AtSpeed(speed_rpm);
  const Eigen::MatrixXd a = net.StateMatrix();
  StateModes modes;
  if (!DecomposeState(net, a, modes) ||
      !(modes.rcond >= ExactTransientSolver::kMinEigenvectorRcond))
    return std::nullopt;
  const int m = static_cast<int>(modes.lambda.size());
  auto modal = [&](const Eigen::VectorXcd& torque) -> Eigen::VectorXcd {
    return modes.w * net.StateInput(torque);
  };
  const Eigen::VectorXcd mean = modal(net.mean_torque.cast<Complex>());
  // Re(f·e^{iΩt}) = (f·e^{iΩt} + f̄·e^{−iΩt})/2: both halves, each through every mode.
  std::vector<double> omega;
  std::vector<Eigen::VectorXcd> plus, minus;
  for (const auto& h : net.harmonics) {
    omega.push_back(h.order * AngularSpeed(speed_rpm));
    plus.push_back(0.5 * modal(h.torque));
    minus.push_back(0.5 * modal(h.torque.conjugate()));
  }
  std::vector<Eigen::VectorXcd> profile_input;
  std::vector<std::vector<ProfileEvent>> events;
  for (const auto& t : net.time_torques) {
    profile_input.push_back(modal(t.direction.cast<Complex>()));
    events.push_back(Events(t.profile));
  }
  const Eigen::MatrixXcd rows = net.OutputRows().cast<Complex>() * modes.v;

  TimeHistory history;
  history.outputs.resize(net.outputs.size());
  Eigen::VectorXcd z(m);
  for (long i = 0; i * step_s <= end_s * (1 + 1e-12); ++i) {
    const double t = i * step_s;
    for (int k = 0; k < m; ++k) {
      const Complex lambda = modes.lambda(k);
      const Complex e = WindowIntegral(lambda, 0.0, t);  // the response to a unit step at 0
      Complex sum = mean(k) * e;
      for (std::size_t h = 0; h < omega.size(); ++h)
        sum += plus[h](k) * HarmonicResponse(lambda, omega[h], t) +
               minus[h](k) * HarmonicResponse(lambda, -omega[h], t);
      for (std::size_t p = 0; p < events.size(); ++p) {
        Complex response = net.time_torques[p].profile.value.front() * e;
        for (const ProfileEvent& ev : events[p]) {
          if (t <= ev.time) continue;
          response += ev.jump * WindowIntegral(lambda, 0.0, t - ev.time) +
                      ev.slope_change * RampResponse(lambda, t - ev.time);
        }
        sum += profile_input[p](k) * response;
      }
      z(k) = sum;
    }
    history.time_s.push_back(t);
    const Eigen::VectorXcd y = rows * z;
    for (Eigen::Index o = 0; o < y.size(); ++o) history.outputs[o].push_back(y(o).real());
  }
  return history;
}

}  // namespace torsion
