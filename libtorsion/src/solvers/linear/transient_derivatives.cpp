#include "solvers/linear/transient_derivatives.hpp"

#include <cmath>

namespace torsion {
namespace {

using Complex = std::complex<double>;

// ∫e^{st} over [t0, t0 + D] and its derivative in s, ∫t·e^{st}, from e0 = e^{s·t0},
// e_d = e^{s·D} and 1/s (formed by the callers from per-mode and per-speed factors: no exp
// and no division per speed).
struct WindowValue {
  Complex integral, moment;
};
WindowValue Window(Complex s, Complex e0, Complex e_d, Complex inverse_s, double t0,
                   double duration) {
  const Complex z = s * duration;
  if (std::norm(z) < 0.25) {  // |sD| < 0.5
    // Series of ∫₀ᴰe^{sτ} = D·Σ zⁿ/(n+1)! and ∫₀ᴰτe^{sτ} = D²·Σ zⁿ/(n!(n+2)).
    Complex power = 1.0, first = 0.0, second = 0.0;
    double factorial = 1.0;
    for (int k = 0; k < 20; ++k) {
      first += power / (factorial * (k + 1));
      second += power / (factorial * (k + 2));
      power *= z;
      factorial *= k + 1;
    }
    return {e0 * duration * first, e0 * (t0 * duration * first + duration * duration * second)};
  }
  const Complex e1 = e0 * e_d;
  const Complex integral = (e1 - e0) * inverse_s;
  return {integral, ((t0 + duration) * e1 - t0 * e0 - integral) * inverse_s};
}

// The modal quantities of one design the statistics at every speed are built from, in this
// order per representative i: λ_i, c0_i = (w_i·b0)/λ_i, γ_i = c_o·v_i; then per harmonic h
// and representative i: β⁺_hi = w_i·b_h, β⁻_hi = w_i·b̄_h.
struct ModalInputs {
  int reps = 0, harmonics = 0;
  std::vector<Complex> values;
  int count() const { return 3 * reps + 2 * harmonics * reps; }
  int lambda(int i) const { return 3 * i; }
  int c0(int i) const { return 3 * i + 1; }
  int gamma(int i) const { return 3 * i + 2; }
  int beta_plus(int h, int i) const { return 3 * reps + 2 * (h * reps + i); }
  int beta_minus(int h, int i) const { return beta_plus(h, i) + 1; }
};

// One representative of each real mode and each conjugate pair, and its weight (2 for a pair,
// 1 for a real mode): the statistics are sums over them.
struct Representatives {
  std::vector<int> modes;
  std::vector<double> weight;
  int count() const { return static_cast<int>(modes.size()); }
};
Representatives RepresentativesOf(const StateModes& modes, int states) {
  Representatives out;
  for (int k = 0; k < states; ++k) {
    const double im = modes.lambda(k).imag();
    if (im > 0) out.modes.push_back(k), out.weight.push_back(2.0);
    if (im == 0) out.modes.push_back(k), out.weight.push_back(1.0);
  }
  return out;
}

// The accelerations the loads give (M⁻¹f) and the output's row: what the modal inputs are made
// of.
struct Loads {
  Eigen::LLT<Eigen::MatrixXd> mass;
  Eigen::VectorXcd mean_acceleration;
  std::vector<Eigen::VectorXcd> harmonic_acceleration;
  Eigen::RowVectorXcd row;
};
Loads LoadsOf(const Network& net, int output) {
  const int n = net.dofs(), nh = static_cast<int>(net.harmonics.size());
  Loads loads{Eigen::LLT<Eigen::MatrixXd>(net.M), {}, std::vector<Eigen::VectorXcd>(nh), {}};
  loads.mean_acceleration = loads.mass.solve(net.mean_torque).cast<Complex>();
  for (int h = 0; h < nh; ++h) {
    Eigen::VectorXcd& a = loads.harmonic_acceleration[h];
    a.resize(n);
    a.real() = loads.mass.solve(Eigen::VectorXd(net.harmonics[h].torque.real()));
    a.imag() = loads.mass.solve(Eigen::VectorXd(net.harmonics[h].torque.imag()));
  }
  loads.row = net.OutputRow(output).cast<Complex>();
  return loads;
}

// The values of the modal inputs.
ModalInputs InputValues(const Network& net, const StateModes& modes, const Representatives& reps,
                        const Loads& loads) {
  const int n = net.dofs(), nh = static_cast<int>(net.harmonics.size()), r = reps.count();
  const Eigen::MatrixXcd &v = modes.v, &w = modes.w;
  ModalInputs in;
  in.reps = r, in.harmonics = nh;
  in.values.resize(in.count());
  for (int i = 0; i < r; ++i) {
    const int k = reps.modes[i];
    in.values[in.lambda(i)] = modes.lambda(k);
    in.values[in.c0(i)] = (w.row(k).tail(n) * loads.mean_acceleration)(0) / modes.lambda(k);
    in.values[in.gamma(i)] = (loads.row * v.col(k))(0);
    for (int h = 0; h < nh; ++h) {
      in.values[in.beta_plus(h, i)] = (w.row(k).tail(n) * loads.harmonic_acceleration[h])(0);
      in.values[in.beta_minus(h, i)] =
          (w.row(k).tail(n) * loads.harmonic_acceleration[h].conjugate())(0);
    }
  }
  return in;
}

// The modal inputs' derivatives along each direction, as real columns [Re dz; Im dz]. The
// eigenpairs by perturbation: G = W·dA·V, dλ_k = G_kk, dv_k = Σ_l v_l G_lk/(λ_k − λ_l),
// dw_k = −Σ_l G_kl/(λ_l − λ_k)·w_l; dA has only its lower block row
// −M⁻¹(dK + dM·A₂₁, dC + dM·A₂₂).
Eigen::MatrixXd InputTangents(const Network& net, const StateModes& modes,
                              const Representatives& reps, const Loads& loads,
                              const ModalInputs& in, int output,
                              const std::vector<Network>& tangents) {
  const int n = net.dofs(), ns = net.states(), nh = static_cast<int>(net.harmonics.size());
  const int directions = static_cast<int>(tangents.size()), r = reps.count();
  const Eigen::MatrixXcd &v = modes.v, &w = modes.w;
  const Eigen::LLT<Eigen::MatrixXd>& mass = loads.mass;
  const Eigen::VectorXcd& mean_acceleration = loads.mean_acceleration;
  const std::vector<Eigen::VectorXcd>& harmonic_acceleration = loads.harmonic_acceleration;
  const Eigen::RowVectorXcd& row = loads.row;
  const int inputs = in.count();
  Eigen::MatrixXd input_tangents(2 * inputs, directions);
  Eigen::MatrixXd a_bottom(n, ns);
  a_bottom.leftCols(n) = -mass.solve(net.K);
  a_bottom.rightCols(n) = -mass.solve(net.C);
  for (int j = 0; j < directions; ++j) {
    const Network& t = tangents[j];
    Eigen::MatrixXd d_bottom(n, ns);
    d_bottom.leftCols(n) = t.K + t.M * a_bottom.leftCols(n);
    d_bottom.rightCols(n) = t.C + t.M * a_bottom.rightCols(n);
    d_bottom = -mass.solve(d_bottom);
    const Eigen::MatrixXcd dav = d_bottom.cast<Complex>() * v;  // lower rows of dA·V
    // The accelerations' derivatives M⁻¹(df − dM·M⁻¹f).
    const Eigen::VectorXcd d_mean =
        mass.solve(t.mean_torque - t.M * mean_acceleration.real()).cast<Complex>();
    std::vector<Eigen::VectorXcd> d_harmonic(nh);
    for (int h = 0; h < nh; ++h) {
      const Eigen::VectorXcd rhs =
          t.harmonics[h].torque - t.M.cast<Complex>() * harmonic_acceleration[h];
      d_harmonic[h].resize(n);
      d_harmonic[h].real() = mass.solve(Eigen::VectorXd(rhs.real()));
      d_harmonic[h].imag() = mass.solve(Eigen::VectorXd(rhs.imag()));
    }
    Eigen::RowVectorXcd d_row(ns);
    d_row << t.outputs[output].angle.cast<Complex>(), t.outputs[output].speed.cast<Complex>();
    const auto put = [&](int index, Complex value) {
      input_tangents(2 * index, j) = value.real();
      input_tangents(2 * index + 1, j) = value.imag();
    };
    for (int i = 0; i < r; ++i) {
      const int k = reps.modes[i];
      const Complex lambda = modes.lambda(k);
      const Eigen::VectorXcd g_col = w.rightCols(n) * dav.col(k);  // G(:, k)
      const Eigen::RowVectorXcd g_row = w.row(k).tail(n) * dav;    // G(k, :)
      Eigen::VectorXcd q_col(ns);
      Eigen::RowVectorXcd q_row(ns);
      for (int l = 0; l < ns; ++l) {
        q_col(l) = l == k ? Complex(0.0) : g_col(l) / (lambda - modes.lambda(l));
        q_row(l) = l == k ? Complex(0.0) : g_row(l) / (modes.lambda(l) - lambda);
      }
      const Eigen::VectorXcd dv = v * q_col;
      const Eigen::RowVectorXcd dw = -q_row * w;
      const Complex d_lambda = g_col(k);
      put(in.lambda(i), d_lambda);
      // c0 = β0/λ: dc0 = (dβ0 − c0·dλ)/λ.
      const Complex d_beta0 = (dw.tail(n) * mean_acceleration)(0) + (w.row(k).tail(n) * d_mean)(0);
      put(in.c0(i), (d_beta0 - in.values[in.c0(i)] * d_lambda) / lambda);
      put(in.gamma(i), (d_row * v.col(k))(0) + (row * dv)(0));
      for (int h = 0; h < nh; ++h) {
        const Eigen::VectorXcd& b = harmonic_acceleration[h];
        put(in.beta_plus(h, i), (dw.tail(n) * b)(0) + (w.row(k).tail(n) * d_harmonic[h])(0));
        put(in.beta_minus(h, i),
            (dw.tail(n) * b.conjugate())(0) + (w.row(k).tail(n) * d_harmonic[h].conjugate())(0));
      }
    }
  }

  return input_tangents;
}

// What depends on the design only: e^{λt0}, e^{λD}, ∫e^{λt} and the pair integrals
// G⁺_kl = ∫e^{(λ_k+λ_l)t}, G⁻_kl = ∫e^{(λ_k+λ̄_l)t}, each with its moment.
struct DesignWindows {
  std::vector<Complex> lambda, exp_t0, exp_d;
  std::vector<WindowValue> mean_window, pair_plus, pair_minus;
};
DesignWindows WindowsOf(const ModalInputs& in, double t0, double duration) {
  const int r = in.reps;
  DesignWindows dw{std::vector<Complex>(r),         std::vector<Complex>(r),
                   std::vector<Complex>(r),         std::vector<WindowValue>(r),
                   std::vector<WindowValue>(r * r), std::vector<WindowValue>(r * r)};
  std::vector<Complex>&lambda = dw.lambda, &exp_t0 = dw.exp_t0, &exp_d = dw.exp_d;
  for (int i = 0; i < r; ++i) {
    lambda[i] = in.values[in.lambda(i)];
    exp_t0[i] = std::exp(lambda[i] * t0);
    exp_d[i] = std::exp(lambda[i] * duration);
    dw.mean_window[i] = Window(lambda[i], exp_t0[i], exp_d[i], 1.0 / lambda[i], t0, duration);
  }
  for (int k = 0; k < r; ++k)
    for (int l = 0; l < r; ++l) {
      const Complex plus = lambda[k] + lambda[l], minus = lambda[k] + std::conj(lambda[l]);
      dw.pair_plus[k * r + l] =
          Window(plus, exp_t0[k] * exp_t0[l], exp_d[k] * exp_d[l], 1.0 / plus, t0, duration);
      dw.pair_minus[k * r + l] = Window(minus, exp_t0[k] * std::conj(exp_t0[l]),
                                        exp_d[k] * std::conj(exp_d[l]), 1.0 / minus, t0, duration);
    }
  return dw;
}

// The solver's sums at one speed (transient.cpp), kept for the way back.
struct SpeedTerms {
  SpeedTerms(int r, int nh)
      : d_plus(nh * r),
        d_minus(nh * r),
        c(r),
        u(r),
        y(nh),
        harmonic(nh),
        sum(nh * nh),
        difference(nh * nh),
        e_plus(nh * r),
        e_minus(nh * r) {}
  std::vector<Complex> d_plus, d_minus, c, u, y, harmonic, sum, difference;
  std::vector<WindowValue> e_plus, e_minus;
  double mean = 0, std = 0;  // of the dynamic part (the static output is added by the caller)
};

// Forward at speed s: the mean and std of the output's dynamic part, and the terms they sum.
void Forward(const ModalInputs& in, const DesignWindows& windows, const std::vector<double>& weight,
             const TransientSpeedTable& table, int s, double t0, double duration, SpeedTerms& t) {
  const int r = in.reps, nh = in.harmonics, np = table.padded;
  const std::vector<Complex>&lambda = windows.lambda, &exp_t0 = windows.exp_t0,
        &exp_d = windows.exp_d;
  const std::vector<WindowValue>&mean_window = windows.mean_window, &pair_plus = windows.pair_plus,
        &pair_minus = windows.pair_minus;
  std::vector<Complex>&d_plus = t.d_plus, &d_minus = t.d_minus, &c = t.c, &u = t.u, &y = t.y,
  &harmonic = t.harmonic, &sum = t.sum, &difference = t.difference;
  std::vector<WindowValue>&e_plus = t.e_plus, &e_minus = t.e_minus;
  const auto value = [&](int index) { return in.values[index]; };
  for (int i = 0; i < r; ++i) c[i] = value(in.c0(i));
  for (int h = 0; h < nh; ++h) {
    const std::size_t at = static_cast<std::size_t>(h) * np + s;
    const double big_omega = table.omega[at];
    const Complex rot_t0(table.rot_t0_re[at], table.rot_t0_im[at]);
    const Complex rot_d(table.rot_d_re[at], table.rot_d_im[at]);
    harmonic[h] = Complex(table.harmonic_re[at], table.harmonic_im[at]);
    for (int g = 0; g < nh; ++g) {
      const std::size_t hg = (static_cast<std::size_t>(h) * nh + g) * np + s;
      sum[h * nh + g] = Complex(table.sum_re[hg], table.sum_im[hg]);
      difference[h * nh + g] = Complex(table.difference_re[hg], table.difference_im[hg]);
    }
    for (int i = 0; i < r; ++i) {
      const int j = h * r + i;
      d_plus[j] = 1.0 / (Complex(0.0, big_omega) - lambda[i]);
      d_minus[j] = 1.0 / (Complex(0.0, -big_omega) - lambda[i]);
      c[i] -=
          0.5 * (value(in.beta_plus(h, i)) * d_plus[j] + value(in.beta_minus(h, i)) * d_minus[j]);
      // 1/(λ + iΩ) = −d⁻ and 1/(λ − iΩ) = −d⁺.
      e_plus[j] = Window(lambda[i] + Complex(0.0, big_omega), exp_t0[i] * rot_t0, exp_d[i] * rot_d,
                         -d_minus[j], t0, duration);
      e_minus[j] = Window(lambda[i] - Complex(0.0, big_omega), exp_t0[i] * std::conj(rot_t0),
                          exp_d[i] * std::conj(rot_d), -d_plus[j], t0, duration);
    }
  }
  double integral = 0, integral_sq = 0;
  for (int i = 0; i < r; ++i) {
    u[i] = value(in.gamma(i)) * c[i];
    integral += weight[i] * (u[i] * mean_window[i].integral).real();
  }
  for (int k = 0; k < r; ++k)
    for (int l = 0; l < r; ++l)
      integral_sq += 0.5 * weight[k] * weight[l] *
                     (u[k] * u[l] * pair_plus[k * r + l].integral +
                      u[k] * std::conj(u[l]) * pair_minus[k * r + l].integral)
                         .real();
  for (int h = 0; h < nh; ++h) {
    Complex yh = 0.0;
    for (int i = 0; i < r; ++i) {
      const int j = h * r + i;
      const Complex gamma = value(in.gamma(i));
      yh += gamma * value(in.beta_plus(h, i)) * d_plus[j];
      if (weight[i] == 2.0) yh += std::conj(gamma * value(in.beta_minus(h, i)) * d_minus[j]);
    }
    y[h] = yh;
    integral += (yh * harmonic[h]).real();
    for (int i = 0; i < r; ++i) {
      const int j = h * r + i;
      integral_sq +=
          weight[i] *
          (u[i] * (yh * e_plus[j].integral + std::conj(yh) * e_minus[j].integral)).real();
    }
  }
  for (int h = 0; h < nh; ++h)
    for (int g = 0; g < nh; ++g)
      integral_sq +=
          0.5 *
          (y[h] * y[g] * sum[h * nh + g] + y[h] * std::conj(y[g]) * difference[h * nh + g]).real();
  const double mean = integral / duration;
  const double std = std::sqrt(std::max(integral_sq / duration - mean * mean, 0.0));
  t.mean = mean;
  t.std = std;
}

// Back from the std at speed s to the modal inputs: adj with dF = Re(adj·dz). With F real
// and z complex, through w = f(z) analytic adj_z += adj_w·f′(z), through w = z̄
// adj_z += conj(adj_w). `adj` is the inputs' adjoint on return; the others are scratch.
struct Adjoints {
  Adjoints(int inputs, int r, int nh)
      : adj(inputs), adj_d_plus(nh * r), adj_d_minus(nh * r), adj_c(r), adj_u(r), adj_y(nh) {}
  std::vector<Complex> adj, adj_d_plus, adj_d_minus, adj_c, adj_u, adj_y;
};
void Backward(const ModalInputs& in, const DesignWindows& windows,
              const std::vector<double>& weight, double duration, const SpeedTerms& t,
              Adjoints& a) {
  const int r = in.reps, nh = in.harmonics;
  const std::vector<WindowValue>&mean_window = windows.mean_window, &pair_plus = windows.pair_plus,
        &pair_minus = windows.pair_minus;
  const std::vector<Complex>&d_plus = t.d_plus, &d_minus = t.d_minus, &c = t.c, &u = t.u, &y = t.y,
        &harmonic = t.harmonic, &sum = t.sum, &difference = t.difference;
  const std::vector<WindowValue>&e_plus = t.e_plus, &e_minus = t.e_minus;
  std::vector<Complex>&adj = a.adj, &adj_d_plus = a.adj_d_plus, &adj_d_minus = a.adj_d_minus,
  &adj_c = a.adj_c, &adj_u = a.adj_u, &adj_y = a.adj_y;
  const auto value = [&](int index) { return in.values[index]; };
  const double mean = t.mean, std = t.std;
  // std = √(I₂/D − (I/D)²): ∂std/∂I₂ = 1/(2·std·D), ∂std/∂I = −mean/(std·D).
  const double a2 = 0.5 / (std * duration), a1 = -mean / (std * duration);
  std::fill(adj.begin(), adj.end(), Complex(0.0));
  std::fill(adj_y.begin(), adj_y.end(), Complex(0.0));
  for (int i = 0; i < r; ++i) {
    adj_u[i] = a1 * weight[i] * mean_window[i].integral;
    adj[in.lambda(i)] += a1 * weight[i] * u[i] * mean_window[i].moment;
  }
  for (int h = 0; h < nh; ++h) adj_y[h] += a1 * harmonic[h];
  // Σ_kl ½w_k w_l Re[u_k u_l G⁺ + u_k ū_l G⁻]: G⁺ symmetric and G⁻ Hermitian, so the
  // derivative in u is 2·Re(du_k·S_k), S_k = Σ_l ½w_k w_l (u_l G⁺_kl + ū_l G⁻_kl); in λ,
  // dG⁺_kl = m⁺_kl(dλ_k + dλ_l) and dG⁻_kl = m⁻_kl(dλ_k + conj dλ_l).
  for (int k = 0; k < r; ++k)
    for (int l = 0; l < r; ++l) {
      const double f = 0.5 * weight[k] * weight[l] * a2;
      const WindowValue& gp = pair_plus[k * r + l];
      const WindowValue& gm = pair_minus[k * r + l];
      adj_u[k] += 2.0 * f * (u[l] * gp.integral + std::conj(u[l]) * gm.integral);
      const Complex plus = f * u[k] * u[l] * gp.moment;
      const Complex minus = f * u[k] * std::conj(u[l]) * gm.moment;
      adj[in.lambda(k)] += plus + minus;
      adj[in.lambda(l)] += plus + std::conj(minus);
    }
  for (int h = 0; h < nh; ++h) {
    const Complex yh = y[h];
    for (int i = 0; i < r; ++i) {
      const int j = h * r + i;
      const double f = a2 * weight[i];
      const WindowValue &ep = e_plus[j], &em = e_minus[j];
      adj_u[i] += f * (yh * ep.integral + std::conj(yh) * em.integral);
      adj_y[h] += f * (u[i] * ep.integral + std::conj(u[i] * em.integral));
      // e± = ∫e^{(λ ± iΩ)t}: de± = m±·dλ.
      adj[in.lambda(i)] += f * u[i] * (yh * ep.moment + std::conj(yh) * em.moment);
    }
  }
  for (int h = 0; h < nh; ++h)
    for (int g = 0; g < nh; ++g) {
      const Complex s_hg = sum[h * nh + g], d_hg = difference[h * nh + g];
      adj_y[h] += 0.5 * a2 * (y[g] * s_hg + std::conj(y[g]) * d_hg);
      adj_y[g] += 0.5 * a2 * (y[h] * s_hg + std::conj(y[h] * d_hg));
    }
  // y_h = Σ_i γ_i β⁺_hi d⁺_hi + conj(γ_i β⁻_hi d⁻_hi) (pairs only).
  for (int h = 0; h < nh; ++h)
    for (int i = 0; i < r; ++i) {
      const int j = h * r + i;
      const Complex gamma = value(in.gamma(i));
      const Complex bp = value(in.beta_plus(h, i)), bm = value(in.beta_minus(h, i));
      adj[in.gamma(i)] += adj_y[h] * bp * d_plus[j];
      adj[in.beta_plus(h, i)] += adj_y[h] * gamma * d_plus[j];
      adj_d_plus[j] = adj_y[h] * gamma * bp;
      adj_d_minus[j] = 0.0;
      if (weight[i] == 2.0) {
        const Complex back = std::conj(adj_y[h]);
        adj[in.gamma(i)] += back * bm * d_minus[j];
        adj[in.beta_minus(h, i)] += back * gamma * d_minus[j];
        adj_d_minus[j] = back * gamma * bm;
      }
    }
  // u = γc; c = c0 − ½Σ_h(β⁺d⁺ + β⁻d⁻); d± = 1/(±iΩ − λ), dd±/dλ = d±².
  for (int i = 0; i < r; ++i) {
    adj[in.gamma(i)] += adj_u[i] * c[i];
    adj_c[i] = adj_u[i] * value(in.gamma(i));
    adj[in.c0(i)] += adj_c[i];
  }
  for (int h = 0; h < nh; ++h)
    for (int i = 0; i < r; ++i) {
      const int j = h * r + i;
      adj[in.beta_plus(h, i)] -= 0.5 * adj_c[i] * d_plus[j];
      adj[in.beta_minus(h, i)] -= 0.5 * adj_c[i] * d_minus[j];
      const Complex adj_dp = adj_d_plus[j] - 0.5 * adj_c[i] * value(in.beta_plus(h, i));
      const Complex adj_dm = adj_d_minus[j] - 0.5 * adj_c[i] * value(in.beta_minus(h, i));
      adj[in.lambda(i)] += adj_dp * d_plus[j] * d_plus[j] + adj_dm * d_minus[j] * d_minus[j];
    }
}

}  // namespace

void ExactTransientDerivatives(const Network& net, const StateModes& modes, double t0,
                               double duration, int output, const std::vector<Network>& tangents,
                               const TransientSpeedTable& table, SignalStats* stats,
                               double* std_derivatives) {
  const Representatives reps = RepresentativesOf(modes, net.states());
  const Loads loads = LoadsOf(net, output);
  const ModalInputs in = InputValues(net, modes, reps, loads);
  const Eigen::MatrixXd input_tangents =
      InputTangents(net, modes, reps, loads, in, output, tangents);
  const DesignWindows windows = WindowsOf(in, t0, duration);
  const double static_output = net.StaticOutputs()(output);

  // Per speed: the solver's sums forward, then back from std to the modal inputs.
  const int speeds = table.speeds, inputs = in.count();
  Eigen::MatrixXd adjoints(2 * inputs, speeds);
  SpeedTerms terms(in.reps, in.harmonics);
  Adjoints a(inputs, in.reps, in.harmonics);
  for (int s = 0; s < speeds; ++s) {
    Forward(in, windows, reps.weight, table, s, t0, duration, terms);
    stats[s] = {static_output + terms.mean, terms.std};
    if (terms.std == 0.0) {
      adjoints.col(s).setZero();
      continue;
    }
    Backward(in, windows, reps.weight, duration, terms, a);
    // dF = Re(adj·dz) = [Re adj, −Im adj]·[Re dz; Im dz].
    for (int q = 0; q < inputs; ++q) {
      adjoints(2 * q, s) = a.adj[q].real();
      adjoints(2 * q + 1, s) = -a.adj[q].imag();
    }
  }
  // ∂std_s/∂p_j for every speed and direction at once.
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> out(
      std_derivatives, speeds, static_cast<int>(tangents.size()));
  out.noalias() = adjoints.transpose() * input_tangents;
}

}  // namespace torsion
