#include "torsion/transient.hpp"

#include <cmath>

#include "solvers/linear/state_modes.hpp"
#include "solvers/linear/transient_derivatives.hpp"
#include "solvers/linear/transient_grid.hpp"
#include "solvers/linear/van_loan.hpp"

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
  // Prepare's steps: the fallback's, the representative modes (none: the fallback), the
  // modes' window integrals and inputs, the outputs' rows, the homogeneous part's Gram matrix.
  bool PrepareFallback(const Network& net);
  bool RepresentativeModes(const Network& net, const Eigen::MatrixXd& a, std::vector<int>& reps);
  void PrepareInputs(const Network& net, const std::vector<int>& reps);
  void PrepareOutputs(const Network& net, const std::vector<int>& reps);
  void PrepareGram();

  using Complex = std::complex<double>;
  double t0_, duration_;
  bool use_fallback_ = false;
  double rcond_ = 1.0;
  std::unique_ptr<VanLoanSolver> fallback_;
  const Network* net_ = nullptr;  // the prepared network and its modes, for the derivatives
  StateModes modes_;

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
  // ∫e^{iΩt}, ∫e^{i(Ω_h+Ω_g)t}, ∫e^{i(Ω_h−Ω_g)t}, for one speed (the grid's: table_).
  struct SpeedFactors {
    std::vector<Complex> rot_t0, rot_d, harmonic, sum, difference;
  };
  // ∫e^{st} over the window from e^{s·t0} and e^{s·D} (products of the modes' own: no exp),
  // or with the careful form where |s·D| is small and e^{sD} − 1 cancels.
  Complex PairWindowIntegral(Complex s, Complex exp_t0, Complex exp_d) const {
    if (std::abs(s) * duration_ < 0.5) return WindowIntegral(s, t0_, duration_);
    return exp_t0 * (exp_d - 1.0) / s;
  }
  void FillSpeedFactors(double speed_rpm, int harmonics, SpeedFactors& f) const;
  void ComputeWith(double speed_rpm, const SpeedFactors& f, SignalStats* stats);
  SpeedFactors single_;
  // The grid: the modal form as the vectorized kernel takes it, and the grid's table.
  void FillModalForm();
  TransientModalForm form_;
  std::vector<double> speeds_;  // the grid the table was made for
  TransientSpeedTable table_;
  // A new grid, or a network with other harmonics: tabulate the grid again.
  void UpdateTable(const std::vector<double>& speeds_rpm) {
    if (speeds_rpm == speeds_ && table_.orders == order_) return;
    speeds_ = speeds_rpm;
    table_.Build(speeds_rpm, order_, t0_, duration_);
  }
  std::vector<double> grid_scratch_;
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
  m.UpdateTable(speeds_rpm);
  ComputeTransientGrid(m.form_, m.table_, m.grid_scratch_, stats);
}

bool ExactTransientSolver::ComputeGridDerivatives(int output, const std::vector<Network>& tangents,
                                                  const std::vector<double>& speeds_rpm,
                                                  SignalStats* stats, double* std_derivatives) {
  Impl& m = *impl_;
  if (m.use_fallback_ || !m.net_) return false;
  m.UpdateTable(speeds_rpm);
  ExactTransientDerivatives(*m.net_, m.modes_, m.t0_, m.duration_, output, tangents, m.table_,
                            stats, std_derivatives);
  return true;
}

bool ExactTransientSolver::used_fallback() const { return impl_->use_fallback_; }

bool ExactTransientSolver::Impl::PrepareFallback(const Network& net) {
  use_fallback_ = true;
  if (!fallback_) fallback_ = std::make_unique<VanLoanSolver>(t0_, duration_);
  return fallback_->Prepare(net);
}

// One representative per real eigenvalue and per conjugate pair (Eigen returns pairs as exact
// conjugates; the one with Im > 0 is kept); false when V is ill-conditioned or a mode is missed.
bool ExactTransientSolver::Impl::RepresentativeModes(const Network& net, const Eigen::MatrixXd& a,
                                                     std::vector<int>& reps) {
  const int n_states = net.states();
  StateModes& modes = modes_;
  bool well_conditioned = DecomposeState(net, a, modes);
  rcond_ = well_conditioned ? modes.rcond : 0.0;
  well_conditioned = well_conditioned && rcond_ > kMinEigenvectorRcond;
  reps.clear();
  if (!well_conditioned) return false;
  int covered = 0;
  for (int k = 0; k < n_states; ++k) {
    const Complex lambda = modes.lambda(k);
    if (lambda.imag() > 0) reps.push_back(k), covered += 2;
    if (lambda.imag() == 0) reps.push_back(k), covered += 1;
  }
  return covered == n_states;
}

// Per representative: λ, its weight, e^{λt0}, e^{λD}, ∫e^{λt}, (w·b0)/λ; per harmonic and
// representative: β± = w·b_h, w·b̄_h.
void ExactTransientSolver::Impl::PrepareInputs(const Network& net, const std::vector<int>& reps) {
  const Eigen::VectorXcd& eigenvalues = modes_.lambda;
  const Eigen::MatrixXcd& w = modes_.w;
  const int r = reps_, nh = harmonics_;
  lambda_.resize(r);
  weight_.resize(r);
  exp_t0_.resize(r);
  exp_d_.resize(r);
  mean_integral_.resize(r);
  beta0_over_lambda_.resize(r);
  for (int i = 0; i < r; ++i) {
    const Complex lambda = eigenvalues(reps[i]);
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
}

// Per output: its static value, γ = c_o·v_k and the products γ·β±.
void ExactTransientSolver::Impl::PrepareOutputs(const Network& net, const std::vector<int>& reps) {
  const Eigen::MatrixXcd& v = modes_.v;
  const int r = reps_, nh = harmonics_, no = outputs_;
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
}

// Homogeneous part z(t) = Σ_all u_k e^{λ_k t}. Over representatives with u = a + ib:
//   ∫z² = Σ_kl (w_k w_l / 2)(Re[u_k u_l G⁺_kl] + Re[u_k ū_l G⁻_kl]),
//   G⁺ = ∫e^{(λ_k+λ_l)t}, G⁻ = ∫e^{(λ_k+λ̄_l)t},
// a real quadratic form in ξ = [a; b]: ξᵀ Φ ξ.
void ExactTransientSolver::Impl::PrepareGram() {
  const int r = reps_, m = 2 * r;
  phi_.assign(4 * r * r, 0.0);
  for (int k = 0; k < r; ++k) {
    for (int l = 0; l < r; ++l) {
      const Complex gp = PairWindowIntegral(lambda_[k] + lambda_[l], exp_t0_[k] * exp_t0_[l],
                                            exp_d_[k] * exp_d_[l]);
      const Complex gm =
          PairWindowIntegral(lambda_[k] + std::conj(lambda_[l]), exp_t0_[k] * std::conj(exp_t0_[l]),
                             exp_d_[k] * std::conj(exp_d_[l]));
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
}

bool ExactTransientSolver::Impl::Prepare(const Network& net) {
  net_ = nullptr;
  const Eigen::MatrixXd a = net.StateMatrix();
  if (!a.allFinite()) return false;
  use_fallback_ = false;
  // Rigid-body modes (free or damper-held parts): a zero eigenvalue, defective when no damper
  // holds the part, which the modal form cannot take. Van Loan's exponentials can.
  if (net.rigid_modes > 0) return PrepareFallback(net);
  net_ = &net;
  std::vector<int> reps;
  if (!RepresentativeModes(net, a, reps)) return PrepareFallback(net);

  reps_ = static_cast<int>(reps.size());
  outputs_ = static_cast<int>(net.outputs.size());
  harmonics_ = static_cast<int>(net.harmonics.size());
  PrepareInputs(net, reps);
  PrepareOutputs(net, reps);
  PrepareGram();

  // The per-speed scratch.
  const int r = reps_, nh = harmonics_;
  d_plus_.resize(nh * r);
  d_minus_.resize(nh * r);
  e_plus_.resize(nh * r);
  e_minus_.resize(nh * r);
  c_.resize(r);
  u_.resize(r);
  y_.resize(nh);
  xi_.resize(2 * r);
  FillModalForm();
  return true;
}

void ExactTransientSolver::Impl::FillModalForm() {
  const int r = reps_, nh = harmonics_, no = outputs_, m = 2 * r;
  TransientModalForm& f = form_;
  f.reps = r, f.harmonics = nh, f.outputs = no;
  f.start = t0_, f.duration = duration_;
  f.lambda = lambda_;
  f.sigma.resize(r), f.omega_d.resize(r), f.weight = weight_;
  f.exp_d_re.resize(r), f.exp_d_im.resize(r), f.exp_t0_re.resize(r), f.exp_t0_im.resize(r);
  f.c0_re.resize(r), f.c0_im.resize(r);
  for (int i = 0; i < r; ++i) {
    f.sigma[i] = lambda_[i].real(), f.omega_d[i] = lambda_[i].imag();
    f.exp_d_re[i] = exp_d_[i].real(), f.exp_d_im[i] = exp_d_[i].imag();
    f.exp_t0_re[i] = exp_t0_[i].real(), f.exp_t0_im[i] = exp_t0_[i].imag();
    f.c0_re[i] = beta0_over_lambda_[i].real(), f.c0_im[i] = beta0_over_lambda_[i].imag();
  }
  for (auto* v : {&f.half_bp_re, &f.half_bp_im, &f.half_bm_re, &f.half_bm_im}) v->resize(nh * r);
  for (int j = 0; j < nh * r; ++j) {
    f.half_bp_re[j] = 0.5 * beta_plus_[j].real(), f.half_bp_im[j] = 0.5 * beta_plus_[j].imag();
    f.half_bm_re[j] = 0.5 * beta_minus_[j].real(), f.half_bm_im[j] = 0.5 * beta_minus_[j].imag();
  }
  for (auto* v : {&f.pp_re, &f.pp_im, &f.pm_re, &f.pm_im}) v->resize(no * nh * r);
  f.gamma_re.resize(no * r), f.gamma_im.resize(no * r);
  f.mean_form.assign(no * m, 0.0);
  f.square_form.assign(no * r * (m + 1), 0.0);
  f.static_output = static_output_;
  // ξ = Lκ for u = γc: column a of L has two entries, rows i and r + i of mode i = a mod r.
  std::vector<double> l_top(m), l_bottom(m);
  for (int o = 0; o < no; ++o) {
    for (int i = 0; i < r; ++i) {
      const Complex gamma = gamma_[o * r + i];
      f.gamma_re[o * r + i] = gamma.real(), f.gamma_im[o * r + i] = gamma.imag();
      for (int h = 0; h < nh; ++h) {
        const int k = (o * nh + h) * r + i;
        const Complex pm = weight_[i] == 2.0 ? p_minus_[k] : Complex(0.0);
        f.pp_re[k] = p_plus_[k].real(), f.pp_im[k] = p_plus_[k].imag();
        f.pm_re[k] = pm.real(), f.pm_im[k] = pm.imag();
      }
      // ∫ homogeneous = Σ w Re(γ c ∫e^{λt}): Re(c·g) = Re c·Re g − Im c·Im g.
      const Complex g = weight_[i] * gamma * mean_integral_[i];
      f.mean_form[o * m + i] = g.real(), f.mean_form[o * m + r + i] = -g.imag();
      l_top[i] = gamma.real(), l_bottom[i] = gamma.imag();           // Re c_i
      l_top[r + i] = -gamma.imag(), l_bottom[r + i] = gamma.real();  // Im c_i
    }
    // Φ_o = LᵀΦL (Φ is symmetric), four terms per entry.
    for (int a = 0, p = 0; a < m; ++a)
      for (int b = a; b < m; ++b, ++p) {
        const int ia = a % r, ib = b % r;
        const double* top = &phi_[ia * m];
        const double* bottom = &phi_[(r + ia) * m];
        const double phi_ab = l_top[a] * (l_top[b] * top[ib] + l_bottom[b] * top[r + ib]) +
                              l_bottom[a] * (l_top[b] * bottom[ib] + l_bottom[b] * bottom[r + ib]);
        f.square_form[o * r * (m + 1) + p] = (a == b ? 1.0 : 2.0) * phi_ab;
      }
  }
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
