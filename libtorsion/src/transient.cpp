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

// Everything the solver keeps between Prepare() and Compute(): the modal products of the
// design, the tables of the speed grid and the scratch of the per-speed sums.
struct ExactTransientSolver::Impl {
  Impl(double start_s, double duration_s) : t0_(start_s), duration_(duration_s) {}
  bool Prepare(const Network& net);
  void Compute(double speed_rpm, SignalStats* stats);
  void ComputeGrid(SignalStats* stats);  // at speeds_

  using Complex = std::complex<double>;
  double t0_, duration_;
  bool use_fallback_ = false;
  double rcond_ = 1.0;
  std::unique_ptr<VanLoanSolver> fallback_;

  int reps_ = 0, outputs_ = 0, harmonics_ = 0;
  std::vector<Complex> lambda_;                  // representative eigenvalues (Im ≥ 0)
  std::vector<double> weight_;                   // 2 for a conjugate pair, 1 for a real eigenvalue
  std::vector<Complex> exp_t0_, exp_d_;          // e^{λ t0}, e^{λ D}
  std::vector<Complex> mean_integral_;           // ∫ e^{λt} over the window
  std::vector<Complex> beta0_over_lambda_;       // (w_k·b0)/λ_k
  std::vector<Complex> beta_plus_, beta_minus_;  // [h][k]: w_k·b_h, w_k·conj(b_h)
  std::vector<Complex> gamma_;                   // [o][k]: c_o·v_k
  std::vector<Complex> p_plus_, p_minus_;        // [o][h][k]: γ_ok·β±_hk
  std::vector<double> order_;                    // harmonic orders
  std::vector<double> phi_;  // [2R×2R] real Gram matrix of the homogeneous part
  std::vector<double> static_output_;
  // Per-speed scratch (sized in Prepare, so Compute() never allocates).
  std::vector<Complex> d_plus_, d_minus_, e_plus_, e_minus_, c_, u_, y_;
  std::vector<double> xi_;
  // What depends on the speed and the window only, per harmonic: e^{iΩt0}, e^{iΩD},
  // ∫e^{iΩt}, ∫e^{i(Ω_h+Ω_g)t}, ∫e^{i(Ω_h−Ω_g)t}: for one speed by Compute(), for the
  // whole grid (as arrays_) by ComputeGrid().
  struct SpeedFactors {
    std::vector<Complex> rot_t0, rot_d, harmonic, sum, difference;
  };
  void FillSpeedFactors(double speed_rpm, int harmonics, SpeedFactors& f) const;
  void ComputeWith(double speed_rpm, const SpeedFactors& f, SignalStats* stats);
  std::vector<double> speeds_;       // the grid of ComputeGrid()
  std::vector<double> grid_orders_;  // the orders arrays_ was made for
  SpeedFactors single_;
  void EnsureGridTable();
  // The speed factors of the grid as arrays over the speeds ([h][speed] or [h·H + g][speed]).
  struct GridArrays {
    std::vector<double> omega, rot_t0_re, rot_t0_im, rot_d_re, rot_d_im, harmonic_re, harmonic_im;
    std::vector<double> sum_re, sum_im, difference_re, difference_im;
  } arrays_;
  // Scratch of ComputeGrid, sized once per grid and network shape.
  std::vector<double> c_re_, c_im_, dp_re_, dp_im_, dm_re_, dm_im_, ep_re_, ep_im_, em_re_, em_im_;
  std::vector<double> u_re_, u_im_, y_re_, y_im_, integral_, integral_sq_;
};

ExactTransientSolver::ExactTransientSolver(double start_s, double duration_s)
    : impl_(std::make_unique<Impl>(start_s, duration_s)) {}

ExactTransientSolver::~ExactTransientSolver() = default;

bool ExactTransientSolver::Prepare(const Network& net) { return impl_->Prepare(net); }

void ExactTransientSolver::Compute(double speed_rpm, SignalStats* stats) {
  impl_->Compute(speed_rpm, stats);
}

void ExactTransientSolver::ComputeGrid(const std::vector<double>& speeds_rpm, SignalStats* stats) {
  Impl& m = *impl_;
  if (m.use_fallback_) return m.fallback_->ComputeGrid(speeds_rpm, stats);
  if (speeds_rpm != m.speeds_) {  // a new grid: tabulate it again
    m.speeds_ = speeds_rpm;
    m.grid_orders_.clear();
  }
  m.ComputeGrid(stats);
}

bool ExactTransientSolver::used_fallback() const { return impl_->use_fallback_; }

bool ExactTransientSolver::Impl::Prepare(const Network& net) {
  const int n_states = net.states();
  const Eigen::MatrixXd a = net.StateMatrix();
  if (!a.allFinite()) return false;
  use_fallback_ = false;
  // Rigid-body modes (free or damper-held parts): a zero eigenvalue, defective when no damper
  // holds the part, which the modal form cannot take. Van Loan's exponentials can.
  if (net.rigid_modes > 0) {
    use_fallback_ = true;
    if (!fallback_) fallback_ = std::make_unique<VanLoanSolver>(t0_, duration_);
    return fallback_->Prepare(net);
  }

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
  const Eigen::VectorXd static_outputs = net.StaticOutputs();
  static_output_.assign(static_outputs.data(), static_outputs.data() + no);
  for (int o = 0; o < no; ++o) {
    const Eigen::RowVectorXcd row = net.OutputRow(o).cast<Complex>();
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
      phi_[k * m + l] = f * (gp.real() + gm.real());              // a_k a_l
      phi_[(r + k) * m + (r + l)] = f * (gm.real() - gp.real());  // b_k b_l
      phi_[k * m + (r + l)] = f * (gm.imag() - gp.imag());        // a_k b_l
      phi_[(r + k) * m + l] = f * (-gp.imag() - gm.imag());       // b_k a_l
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

void ExactTransientSolver::Impl::FillSpeedFactors(double speed_rpm, int harmonics,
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

void ExactTransientSolver::Impl::Compute(double speed_rpm, SignalStats* stats) {
  if (use_fallback_) return fallback_->Compute(speed_rpm, stats);
  FillSpeedFactors(speed_rpm, harmonics_, single_);
  ComputeWith(speed_rpm, single_, stats);
}

void ExactTransientSolver::Impl::EnsureGridTable() {
  const int ns = static_cast<int>(speeds_.size()), nh = harmonics_;
  if (grid_orders_ == order_ && arrays_.omega.size() == static_cast<std::size_t>(nh) * ns) return;
  // First design, or a network with other harmonics: tabulate the grid.
  grid_orders_ = order_;
  GridArrays& a = arrays_;
  for (auto* v : {&a.omega, &a.rot_t0_re, &a.rot_t0_im, &a.rot_d_re, &a.rot_d_im, &a.harmonic_re,
                  &a.harmonic_im})
    v->assign(static_cast<std::size_t>(nh) * ns, 0.0);
  for (auto* v : {&a.sum_re, &a.sum_im, &a.difference_re, &a.difference_im})
    v->assign(static_cast<std::size_t>(nh) * nh * ns, 0.0);
  SpeedFactors f;
  for (int i = 0; i < ns; ++i) {
    FillSpeedFactors(speeds_[i], nh, f);
    for (int h = 0; h < nh; ++h) {
      const std::size_t j = static_cast<std::size_t>(h) * ns + i;
      a.omega[j] = order_[h] * AngularSpeed(speeds_[i]);
      a.rot_t0_re[j] = f.rot_t0[h].real(), a.rot_t0_im[j] = f.rot_t0[h].imag();
      a.rot_d_re[j] = f.rot_d[h].real(), a.rot_d_im[j] = f.rot_d[h].imag();
      a.harmonic_re[j] = f.harmonic[h].real(), a.harmonic_im[j] = f.harmonic[h].imag();
      for (int g = 0; g < nh; ++g) {
        const std::size_t k = (static_cast<std::size_t>(h) * nh + g) * ns + i;
        a.sum_re[k] = f.sum[h * nh + g].real(), a.sum_im[k] = f.sum[h * nh + g].imag();
        a.difference_re[k] = f.difference[h * nh + g].real();
        a.difference_im[k] = f.difference[h * nh + g].imag();
      }
    }
  }
}

// The same sums as ComputeWith(), reorganized: every quantity is an array over the speeds and
// every loop runs over the speeds innermost, with real arithmetic on split real/imaginary
// parts, which GCC vectorizes. (ComputeWith() stays the reference for single speeds; the tests
// compare the two.)
void ExactTransientSolver::Impl::ComputeGrid(SignalStats* stats) {
  EnsureGridTable();
  const int ns = static_cast<int>(speeds_.size()), r = reps_, nh = harmonics_, no = outputs_;
  const std::size_t rs = static_cast<std::size_t>(r) * ns, hrs = static_cast<std::size_t>(nh) * rs;
  for (auto* v : {&c_re_, &c_im_, &u_re_, &u_im_}) v->resize(rs);
  for (auto* v : {&dp_re_, &dp_im_, &dm_re_, &dm_im_, &ep_re_, &ep_im_, &em_re_, &em_im_})
    v->resize(hrs);
  for (auto* v : {&y_re_, &y_im_}) v->resize(static_cast<std::size_t>(nh) * ns);
  integral_.resize(ns);
  integral_sq_.resize(ns);
  const GridArrays& g = arrays_;
  const double d2 = duration_ * duration_;

  // Shared by all outputs: c_k (x(0) = 0), d± = 1/(±iΩ − λ), e± = ∫e^{(λ ± iΩ)t}.
  for (int i = 0; i < r; ++i) {
    double* __restrict cr = &c_re_[i * ns];
    double* __restrict ci = &c_im_[i * ns];
    for (int s = 0; s < ns; ++s)
      cr[s] = beta0_over_lambda_[i].real(), ci[s] = beta0_over_lambda_[i].imag();
  }
  for (int h = 0; h < nh; ++h) {
    const double* __restrict omega = &g.omega[h * ns];
    const double* __restrict t0r = &g.rot_t0_re[h * ns];
    const double* __restrict t0i = &g.rot_t0_im[h * ns];
    const double* __restrict rdr = &g.rot_d_re[h * ns];
    const double* __restrict rdi = &g.rot_d_im[h * ns];
    for (int i = 0; i < r; ++i) {
      const std::size_t j = (static_cast<std::size_t>(h) * r + i) * ns;
      double* __restrict dpr = &dp_re_[j];
      double* __restrict dpi = &dp_im_[j];
      double* __restrict dmr = &dm_re_[j];
      double* __restrict dmi = &dm_im_[j];
      double* __restrict epr = &ep_re_[j];
      double* __restrict epi = &ep_im_[j];
      double* __restrict emr = &em_re_[j];
      double* __restrict emi = &em_im_[j];
      double* __restrict cr = &c_re_[i * ns];
      double* __restrict ci = &c_im_[i * ns];
      const double sigma = lambda_[i].real(), wd = lambda_[i].imag();
      const Complex bp = beta_plus_[h * r + i], bm = beta_minus_[h * r + i];
      const double xdr = exp_d_[i].real(), xdi = exp_d_[i].imag();
      const double x0r = exp_t0_[i].real(), x0i = exp_t0_[i].imag();
      const bool at_zero = t0_ == 0.0;
      for (int s = 0; s < ns; ++s) {
        const double a = -sigma, b1 = omega[s] - wd, b2 = -omega[s] - wd;
        const double n1 = 1.0 / (a * a + b1 * b1), n2 = 1.0 / (a * a + b2 * b2);
        dpr[s] = a * n1, dpi[s] = -b1 * n1;
        dmr[s] = a * n2, dmi[s] = -b2 * n2;
        cr[s] -= 0.5 * (bp.real() * dpr[s] - bp.imag() * dpi[s] + bm.real() * dmr[s] -
                        bm.imag() * dmi[s]);
        ci[s] -= 0.5 * (bp.real() * dpi[s] + bp.imag() * dpr[s] + bm.real() * dmi[s] +
                        bm.imag() * dmr[s]);
        // e⁺ = −e^{λt0}e^{iΩt0}(e^{λD}e^{iΩD} − 1)·d⁻;  e⁻ the same with −Ω and d⁺.
        const double s0r = at_zero ? 1.0 : x0r * t0r[s] - x0i * t0i[s];
        const double s0i = at_zero ? 0.0 : x0r * t0i[s] + x0i * t0r[s];
        const double qr = xdr * rdr[s] - xdi * rdi[s] - 1.0, qi = xdr * rdi[s] + xdi * rdr[s];
        const double pr = s0r * qr - s0i * qi, pi = s0r * qi + s0i * qr;
        epr[s] = -(pr * dmr[s] - pi * dmi[s]), epi[s] = -(pr * dmi[s] + pi * dmr[s]);
        const double m0r = at_zero ? 1.0 : x0r * t0r[s] + x0i * t0i[s];
        const double m0i = at_zero ? 0.0 : -x0r * t0i[s] + x0i * t0r[s];
        const double wr = xdr * rdr[s] + xdi * rdi[s] - 1.0, wi = -xdr * rdi[s] + xdi * rdr[s];
        const double mr = m0r * wr - m0i * wi, mi = m0r * wi + m0i * wr;
        emr[s] = -(mr * dpr[s] - mi * dpi[s]), emi[s] = -(mr * dpi[s] + mi * dpr[s]);
      }
      // Where |λ ± iΩ|·D is small, e^{sD} − 1 cancels: the careful form (rare, near an
      // undamped resonance).
      for (int s = 0; s < ns; ++s) {
        const double a = -sigma, b1 = omega[s] - wd, b2 = -omega[s] - wd;
        if (d2 * (a * a + b2 * b2) <= 0.25) {
          const Complex e = WindowIntegral(lambda_[i] + Complex(0.0, omega[s]), t0_, duration_);
          epr[s] = e.real(), epi[s] = e.imag();
        }
        if (d2 * (a * a + b1 * b1) <= 0.25) {
          const Complex e = WindowIntegral(lambda_[i] - Complex(0.0, omega[s]), t0_, duration_);
          emr[s] = e.real(), emi[s] = e.imag();
        }
      }
    }
  }

  const int m = 2 * r;
  for (int o = 0; o < no; ++o) {
    double* __restrict in = integral_.data();
    double* __restrict sq = integral_sq_.data();
    for (int s = 0; s < ns; ++s) in[s] = 0.0, sq[s] = 0.0;
    for (int i = 0; i < r; ++i) {
      const double gr = gamma_[o * r + i].real(), gi = gamma_[o * r + i].imag();
      const double mr = weight_[i] * mean_integral_[i].real(),
                   mi = weight_[i] * mean_integral_[i].imag();
      const double* __restrict cr = &c_re_[i * ns];
      const double* __restrict ci = &c_im_[i * ns];
      double* __restrict ur = &u_re_[i * ns];
      double* __restrict ui = &u_im_[i * ns];
      for (int s = 0; s < ns; ++s) {
        ur[s] = gr * cr[s] - gi * ci[s];
        ui[s] = gr * ci[s] + gi * cr[s];
        in[s] += ur[s] * mr - ui[s] * mi;
      }
    }
    // ξᵀΦξ with ξ = [Re u; Im u].
    for (int a = 0; a < m; ++a) {
      const double* __restrict xa = a < r ? &u_re_[a * ns] : &u_im_[(a - r) * ns];
      for (int b = a; b < m; ++b) {
        const double f = (a == b ? 1.0 : 2.0) * phi_[a * m + b];
        if (f == 0.0) continue;
        const double* __restrict xb = b < r ? &u_re_[b * ns] : &u_im_[(b - r) * ns];
        for (int s = 0; s < ns; ++s) sq[s] += f * xa[s] * xb[s];
      }
    }
    for (int h = 0; h < nh; ++h) {
      double* __restrict yr = &y_re_[h * ns];
      double* __restrict yi = &y_im_[h * ns];
      for (int s = 0; s < ns; ++s) yr[s] = 0.0, yi[s] = 0.0;
      for (int i = 0; i < r; ++i) {
        const std::size_t j = (static_cast<std::size_t>(h) * r + i) * ns;
        const Complex pp = p_plus_[(o * nh + h) * r + i];
        const Complex pm = weight_[i] == 2.0 ? p_minus_[(o * nh + h) * r + i] : Complex(0.0);
        const double* __restrict dpr = &dp_re_[j];
        const double* __restrict dpi = &dp_im_[j];
        const double* __restrict dmr = &dm_re_[j];
        const double* __restrict dmi = &dm_im_[j];
        for (int s = 0; s < ns; ++s) {
          // y += P⁺d⁺ + conj(P⁻d⁻)
          yr[s] +=
              pp.real() * dpr[s] - pp.imag() * dpi[s] + pm.real() * dmr[s] - pm.imag() * dmi[s];
          yi[s] +=
              pp.real() * dpi[s] + pp.imag() * dpr[s] - pm.real() * dmi[s] - pm.imag() * dmr[s];
        }
      }
      const double* __restrict hr = &g.harmonic_re[h * ns];
      const double* __restrict hi = &g.harmonic_im[h * ns];
      for (int s = 0; s < ns; ++s) in[s] += yr[s] * hr[s] - yi[s] * hi[s];
      for (int i = 0; i < r; ++i) {
        const std::size_t j = (static_cast<std::size_t>(h) * r + i) * ns;
        const double w = weight_[i];
        const double* __restrict ur = &u_re_[i * ns];
        const double* __restrict ui = &u_im_[i * ns];
        const double* __restrict epr = &ep_re_[j];
        const double* __restrict epi = &ep_im_[j];
        const double* __restrict emr = &em_re_[j];
        const double* __restrict emi = &em_im_[j];
        for (int s = 0; s < ns; ++s) {
          // t = y e⁺ + ȳ e⁻;  ∫ 2·hom·harm += w Re(u t)
          const double tr = yr[s] * epr[s] - yi[s] * epi[s] + yr[s] * emr[s] + yi[s] * emi[s];
          const double ti = yr[s] * epi[s] + yi[s] * epr[s] + yr[s] * emi[s] - yi[s] * emr[s];
          sq[s] += w * (ur[s] * tr - ui[s] * ti);
        }
      }
    }
    for (int h = 0; h < nh; ++h)
      for (int k = 0; k < nh; ++k) {
        const std::size_t j = (static_cast<std::size_t>(h) * nh + k) * ns;
        const double* __restrict ahr = &y_re_[h * ns];
        const double* __restrict ahi = &y_im_[h * ns];
        const double* __restrict akr = &y_re_[k * ns];
        const double* __restrict aki = &y_im_[k * ns];
        const double* __restrict sr = &g.sum_re[j];
        const double* __restrict si = &g.sum_im[j];
        const double* __restrict dr = &g.difference_re[j];
        const double* __restrict di = &g.difference_im[j];
        for (int s = 0; s < ns; ++s) {
          // ½Re[Y_h Y_k Σ + Y_h Ȳ_k Δ]
          const double pr = ahr[s] * akr[s] - ahi[s] * aki[s],
                       pi = ahr[s] * aki[s] + ahi[s] * akr[s];
          const double qr = ahr[s] * akr[s] + ahi[s] * aki[s],
                       qi = ahi[s] * akr[s] - ahr[s] * aki[s];
          sq[s] += 0.5 * (pr * sr[s] - pi * si[s] + qr * dr[s] - qi * di[s]);
        }
      }
    const double inv_d = 1.0 / duration_;
    for (int s = 0; s < ns; ++s) {
      stats[static_cast<std::size_t>(s) * no + o] =
          StatsFromMoments(static_output_[o], in[s] * inv_d, sq[s] * inv_d);
    }
  }
}

void ExactTransientSolver::Impl::ComputeWith(double speed_rpm, const SpeedFactors& f,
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
    // Harmonic × harmonic: ∫Re(Y_h e^{iΩ_h t})Re(Y_g e^{iΩ_g t}) = ½Re[Y_hY_g E(i(Ω_h+Ω_g)) +
    // Y_hȲ_g E(i(Ω_h−Ω_g))].
    for (int h = 0; h < nh; ++h)
      for (int g = 0; g < nh; ++g)
        integral_sq += 0.5 * (y_[h] * y_[g] * f.sum[h * nh + g] +
                              y_[h] * std::conj(y_[g]) * f.difference[h * nh + g])
                                 .real();
    stats[o] = StatsFromMoments(static_output_[o], integral / duration_, integral_sq / duration_);
  }
}

}  // namespace torsion
