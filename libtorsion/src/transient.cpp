#include "torsion/transient.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "torsion/van_loan.hpp"

namespace torsion {
namespace {

using Complex = std::complex<double>;

// e^{z} − 1 without cancellation for small |z|.
Complex ExpM1(Complex z) {
  if (std::abs(z) < 1e-5) return z * (1.0 + z * (0.5 + z / 6.0));
  const double half_sin = std::sin(0.5 * z.imag());
  return {std::expm1(z.real()) * std::cos(z.imag()) - 2.0 * half_sin * half_sin,
          std::exp(z.real()) * std::sin(z.imag())};
}

}  // namespace

Complex WindowIntegral(Complex s, double t0, double duration) {
  if (s == Complex(0.0)) return duration;
  const Complex integral = ExpM1(s * duration) / s;
  return t0 == 0.0 ? integral : integral * std::exp(s * t0);
}

ExactTransientSolver::ExactTransientSolver(double start_s, double duration_s)
    : t0_(start_s), duration_(duration_s) {}

ExactTransientSolver::~ExactTransientSolver() = default;

bool ExactTransientSolver::Prepare(const LinearNetwork& net) {
  const int n_states = net.states();
  const Eigen::MatrixXd a = net.StateMatrix();
  if (!a.allFinite()) return false;
  use_fallback_ = false;

  Eigen::EigenSolver<Eigen::MatrixXd> eigen(a, /*computeEigenvectors=*/true);
  bool well_conditioned = eigen.info() == Eigen::Success;
  Eigen::MatrixXcd w;
  if (well_conditioned) {
    const Eigen::MatrixXcd v = eigen.eigenvectors();
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(v);
    rcond_ = lu.rcond();
    well_conditioned = std::isfinite(rcond_) && rcond_ > kMinEigenvectorRcond;
    if (well_conditioned) w = lu.inverse();
  } else {
    rcond_ = 0.0;
  }
  // Eigen returns conjugate pairs as exact conjugates; keep the one with Im > 0.
  std::vector<int> reps;
  if (well_conditioned) {
    int covered = 0;
    for (int k = 0; k < n_states; ++k) {
      const Complex lambda = eigen.eigenvalues()(k);
      if (lambda.imag() > 0) reps.push_back(k), covered += 2;
      if (lambda.imag() == 0) reps.push_back(k), covered += 1;
    }
    well_conditioned = covered == n_states;
  }
  if (!well_conditioned) {
    use_fallback_ = true;
    if (!fallback_) fallback_ = std::make_unique<VanLoanSolver>(t0_, duration_);
    return fallback_->Prepare(net);
  }

  const Eigen::MatrixXcd& v = eigen.eigenvectors();
  reps_ = static_cast<int>(reps.size());
  outputs_ = static_cast<int>(net.outputs.size());
  harmonics_ = static_cast<int>(net.harmonics.size());
  const int r = reps_, nh = harmonics_, no = outputs_;

  lambda_.resize(r);
  weight_.resize(r);
  exp_t0_.resize(r);
  exp_d_.resize(r);
  mean_integral_.resize(r);
  beta0_over_lambda_.resize(r);
  for (int i = 0; i < r; ++i) {
    const Complex lambda = eigen.eigenvalues()(reps[i]);
    lambda_[i] = lambda;
    weight_[i] = lambda.imag() > 0 ? 2.0 : 1.0;
    exp_t0_[i] = std::exp(lambda * t0_);
    exp_d_[i] = std::exp(lambda * duration_);
    mean_integral_[i] = WindowIntegral(lambda, t0_, duration_);
  }
  const Eigen::VectorXcd b0 = net.StateInput(net.mean_torque.cast<Complex>());
  for (int i = 0; i < r; ++i) beta0_over_lambda_[i] = (w.row(reps[i]) * b0)(0) / lambda_[i];

  order_.resize(nh);
  beta_plus_.resize(nh * r);
  beta_minus_.resize(nh * r);
  for (int h = 0; h < nh; ++h) {
    order_[h] = net.harmonics[h].order;
    const Eigen::VectorXcd b = net.StateInput(net.harmonics[h].torque);
    const Eigen::VectorXcd b_conj = b.conjugate();
    for (int i = 0; i < r; ++i) {
      beta_plus_[h * r + i] = (w.row(reps[i]) * b)(0);
      beta_minus_[h * r + i] = (w.row(reps[i]) * b_conj)(0);
    }
  }

  gamma_.resize(no * r);
  p_plus_.resize(no * nh * r);
  p_minus_.resize(no * nh * r);
  static_output_.resize(no);
  const Eigen::VectorXd theta_static = net.StaticAngles();
  for (int o = 0; o < no; ++o) {
    const Eigen::RowVectorXcd row = net.OutputRow(o).cast<Complex>();
    static_output_[o] = net.outputs[o].angle.dot(theta_static);
    for (int i = 0; i < r; ++i) {
      const Complex gamma = (row * v.col(reps[i]))(0);
      gamma_[o * r + i] = gamma;
      for (int h = 0; h < nh; ++h) {
        p_plus_[(o * nh + h) * r + i] = gamma * beta_plus_[h * r + i];
        p_minus_[(o * nh + h) * r + i] = gamma * beta_minus_[h * r + i];
      }
    }
  }

  // Homogeneous part z(t) = Σ_all u_k e^{λ_k t}. Over representatives with u = a + ib:
  //   ∫z² = Σ_kl (w_k w_l / 2)(Re[u_k u_l G⁺_kl] + Re[u_k ū_l G⁻_kl]),
  //   G⁺ = ∫e^{(λ_k+λ_l)t}, G⁻ = ∫e^{(λ_k+λ̄_l)t},
  // a real quadratic form in ξ = [a; b]: ξᵀ Φ ξ.
  phi_.assign(4 * r * r, 0.0);
  const int m = 2 * r;
  for (int k = 0; k < r; ++k) {
    for (int l = 0; l < r; ++l) {
      const Complex gp = WindowIntegral(lambda_[k] + lambda_[l], t0_, duration_);
      const Complex gm = WindowIntegral(lambda_[k] + std::conj(lambda_[l]), t0_, duration_);
      const double f = 0.5 * weight_[k] * weight_[l];
      phi_[k * m + l] = f * (gp.real() + gm.real());                  // a_k a_l
      phi_[(r + k) * m + (r + l)] = f * (gm.real() - gp.real());      // b_k b_l
      phi_[k * m + (r + l)] = f * (gm.imag() - gp.imag());            // a_k b_l
      phi_[(r + k) * m + l] = f * (-gp.imag() - gm.imag());           // b_k a_l
    }
  }
  // Symmetrize: only ξᵀΦξ matters.
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      const double s = 0.5 * (phi_[i * m + j] + phi_[j * m + i]);
      phi_[i * m + j] = phi_[j * m + i] = s;
    }

  d_plus_.resize(nh * r);
  d_minus_.resize(nh * r);
  e_plus_.resize(nh * r);
  e_minus_.resize(nh * r);
  c_.resize(r);
  u_.resize(r);
  y_.resize(nh);
  xi_.resize(m);
  return true;
}

void ExactTransientSolver::FillSpeedFactors(double speed_rpm, int harmonics,
                                            SpeedFactors& f) const {
  const double omega = AngularSpeed(speed_rpm);
  f.rot_t0.resize(harmonics);
  f.rot_d.resize(harmonics);
  f.harmonic.resize(harmonics);
  f.sum.resize(harmonics * harmonics);
  f.difference.resize(harmonics * harmonics);
  for (int h = 0; h < harmonics; ++h) {
    const double big_omega = order_[h] * omega;
    f.rot_t0[h] = std::polar(1.0, big_omega * t0_);
    f.rot_d[h] = std::polar(1.0, big_omega * duration_);
    f.harmonic[h] = WindowIntegral(Complex(0.0, big_omega), t0_, duration_);
    for (int g = 0; g < harmonics; ++g) {
      const double other = order_[g] * omega;
      f.sum[h * harmonics + g] = WindowIntegral(Complex(0.0, big_omega + other), t0_, duration_);
      f.difference[h * harmonics + g] =
          WindowIntegral(Complex(0.0, big_omega - other), t0_, duration_);
    }
  }
}

void ExactTransientSolver::SetSpeedGrid(const std::vector<double>& speeds_rpm) {
  ResponseSolver::SetSpeedGrid(speeds_rpm);
  grid_.clear();
  grid_orders_.clear();
}

void ExactTransientSolver::Compute(double speed_rpm, SignalStats* stats) {
  if (use_fallback_) return fallback_->Compute(speed_rpm, stats);
  FillSpeedFactors(speed_rpm, harmonics_, single_);
  ComputeWith(speed_rpm, single_, stats);
}

void ExactTransientSolver::ComputeAt(int index, SignalStats* stats) {
  if (use_fallback_) return fallback_->Compute(speeds_[index], stats);
  if (grid_orders_ != order_ || grid_.size() != speeds_.size()) {
    // First design, or a network with other harmonics: tabulate the grid.
    grid_orders_ = order_;
    grid_.resize(speeds_.size());
    for (std::size_t i = 0; i < speeds_.size(); ++i)
      FillSpeedFactors(speeds_[i], harmonics_, grid_[i]);
  }
  ComputeWith(speeds_[index], grid_[index], stats);
}

void ExactTransientSolver::ComputeWith(double speed_rpm, const SpeedFactors& f,
                                       SignalStats* stats) {
  const int r = reps_, nh = harmonics_, m = 2 * r;
  const double omega = AngularSpeed(speed_rpm);
  const double d2 = duration_ * duration_;

  // Shared by all outputs: harmonic factors, homogeneous coefficients, window integrals.
  for (int i = 0; i < r; ++i) c_[i] = beta0_over_lambda_[i];
  for (int h = 0; h < nh; ++h) {
    const double big_omega = order_[h] * omega;
    const Complex rot_t0 = f.rot_t0[h], rot_d = f.rot_d[h];
    for (int i = 0; i < r; ++i) {
      const int j = h * r + i;
      const double sigma = lambda_[i].real(), omega_d = lambda_[i].imag();
      // d⁺ = 1/(iΩ − λ), d⁻ = 1/(−iΩ − λ), written out (no library complex division).
      const double ap = -sigma, bp = big_omega - omega_d, am = -sigma, bm = -big_omega - omega_d;
      const double np = 1.0 / (ap * ap + bp * bp), nm = 1.0 / (am * am + bm * bm);
      d_plus_[j] = Complex(ap * np, -bp * np);
      d_minus_[j] = Complex(am * nm, -bm * nm);
      // C_k = β0_k/λ_k − ½ Σ_h (β⁺ d⁺ + β⁻ d⁻) makes x(0) = 0.
      c_[i] -= 0.5 * (beta_plus_[j] * d_plus_[j] + beta_minus_[j] * d_minus_[j]);
      // ∫ e^{(λ ± iΩ)t} = e^{s t0}(e^{sD} − 1)/s with 1/(λ + iΩ) = −d⁻ and 1/(λ − iΩ) = −d⁺;
      // where |sD| is small, e^{sD} − 1 cancels and the careful form is used.
      if (d2 > 0.25 * nm) {  // |λ + iΩ|²·D² > 0.25, as |λ + iΩ|² = 1/nm
        const Complex start = t0_ == 0.0 ? Complex(1.0) : exp_t0_[i] * rot_t0;
        e_plus_[j] = -start * (exp_d_[i] * rot_d - 1.0) * d_minus_[j];
      } else {
        e_plus_[j] = WindowIntegral(lambda_[i] + Complex(0.0, big_omega), t0_, duration_);
      }
      if (d2 > 0.25 * np) {  // |λ − iΩ|² = 1/np
        const Complex start = t0_ == 0.0 ? Complex(1.0) : exp_t0_[i] * std::conj(rot_t0);
        e_minus_[j] = -start * (exp_d_[i] * std::conj(rot_d) - 1.0) * d_plus_[j];
      } else {
        e_minus_[j] = WindowIntegral(lambda_[i] - Complex(0.0, big_omega), t0_, duration_);
      }
    }
  }

  for (int o = 0; o < outputs_; ++o) {
    const Complex* gamma = &gamma_[o * r];
    double integral = 0.0, integral_sq = 0.0;
    for (int i = 0; i < r; ++i) {
      u_[i] = gamma[i] * c_[i];
      xi_[i] = u_[i].real();
      xi_[r + i] = u_[i].imag();
      integral += weight_[i] * (u_[i] * mean_integral_[i]).real();
    }
    for (int a = 0; a < m; ++a) {
      const double* row = &phi_[a * m];
      double s = 0.5 * row[a] * xi_[a];
      for (int b = a + 1; b < m; ++b) s += row[b] * xi_[b];
      integral_sq += 2.0 * xi_[a] * s;
    }
    for (int h = 0; h < nh; ++h) {
      const Complex* pp = &p_plus_[(o * nh + h) * r];
      const Complex* pm = &p_minus_[(o * nh + h) * r];
      Complex y = 0.0;
      for (int i = 0; i < r; ++i) {
        const int j = h * r + i;
        y += pp[i] * d_plus_[j];
        if (weight_[i] == 2.0) y += std::conj(pm[i] * d_minus_[j]);
      }
      y_[h] = y;
      integral += (y * f.harmonic[h]).real();
      for (int i = 0; i < r; ++i) {
        const int j = h * r + i;
        integral_sq += weight_[i] * (u_[i] * (y * e_plus_[j] + std::conj(y) * e_minus_[j])).real();
      }
    }
    // Harmonic × harmonic: ∫Re(Y_h e^{iΩ_h t})Re(Y_g e^{iΩ_g t}) = ½Re[Y_hY_g E(i(Ω_h+Ω_g)) + Y_hȲ_g E(i(Ω_h−Ω_g))].
    for (int h = 0; h < nh; ++h)
      for (int g = 0; g < nh; ++g)
        integral_sq += 0.5 * (y_[h] * y_[g] * f.sum[h * nh + g] +
                              y_[h] * std::conj(y_[g]) * f.difference[h * nh + g])
                                 .real();
    const double mean = integral / duration_;
    const double variance = integral_sq / duration_ - mean * mean;
    stats[o].mean = static_output_[o] + mean;
    stats[o].std = std::sqrt(std::max(variance, 0.0));
  }
}

}  // namespace torsion
