#include "solvers/linear/transient_grid.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/vector_variants.hpp"
#include "torsion/transient.hpp"

namespace torsion {

using Complex = std::complex<double>;

void TransientSpeedTable::Build(const std::vector<double>& speeds_rpm,
                                const std::vector<double>& harmonic_orders, double start,
                                double duration) {
  speeds = static_cast<int>(speeds_rpm.size());
  padded = (speeds + kSpeedBlock - 1) / kSpeedBlock * kSpeedBlock;
  harmonics = static_cast<int>(harmonic_orders.size());
  orders = harmonic_orders;
  const int nh = harmonics, np = padded;
  for (auto* v : {&omega, &rot_t0_re, &rot_t0_im, &rot_d_re, &rot_d_im, &harmonic_re, &harmonic_im})
    v->assign(static_cast<std::size_t>(nh) * np, 0.0);
  for (auto* v : {&sum_re, &sum_im, &difference_re, &difference_im})
    v->assign(static_cast<std::size_t>(nh) * nh * np, 0.0);
  for (int s = 0; s < np; ++s) {
    const double w = speeds == 0 ? 0.0 : AngularSpeed(speeds_rpm[std::min(s, speeds - 1)]);
    for (int h = 0; h < nh; ++h) {
      const std::size_t j = static_cast<std::size_t>(h) * np + s;
      const double big_omega = orders[h] * w;
      const Complex rot_t0 = std::polar(1.0, big_omega * start);
      const Complex rot_d = std::polar(1.0, big_omega * duration);
      const Complex harmonic = WindowIntegral(Complex(0.0, big_omega), start, duration);
      omega[j] = big_omega;
      rot_t0_re[j] = rot_t0.real(), rot_t0_im[j] = rot_t0.imag();
      rot_d_re[j] = rot_d.real(), rot_d_im[j] = rot_d.imag();
      harmonic_re[j] = harmonic.real(), harmonic_im[j] = harmonic.imag();
      for (int g = 0; g < nh; ++g) {
        const std::size_t k = (static_cast<std::size_t>(h) * nh + g) * np + s;
        const double other = orders[g] * w;
        const Complex sum = WindowIntegral(Complex(0.0, big_omega + other), start, duration);
        const Complex difference = WindowIntegral(Complex(0.0, big_omega - other), start, duration);
        sum_re[k] = sum.real(), sum_im[k] = sum.imag();
        difference_re[k] = difference.real(), difference_im[k] = difference.imag();
      }
    }
  }
}

namespace {

constexpr int B = kSpeedBlock;

// Each loop over a block's speeds is a function of its own: GCC trusts __restrict on
// parameters (also once inlined), not on local pointers, and vectorizes only what it can
// prove does not alias.

// d± = 1/(±iΩ − λ) for λ = −a + i·wd, and c −= ½(β⁺d⁺ + β⁻d⁻).
TORSION_INLINE void HarmonicFactors(const double* __restrict omega, double a, double wd, double bpr,
                                    double bpi, double bmr, double bmi, double* __restrict dpr,
                                    double* __restrict dpi, double* __restrict dmr,
                                    double* __restrict dmi, double* __restrict cr,
                                    double* __restrict ci) {
  for (int s = 0; s < B; ++s) {
    const double b1 = omega[s] - wd, b2 = -omega[s] - wd;
    const double n1 = 1.0 / (a * a + b1 * b1), n2 = 1.0 / (a * a + b2 * b2);
    const double pr = a * n1, pi = -b1 * n1, mr = a * n2, mi = -b2 * n2;
    dpr[s] = pr, dpi[s] = pi, dmr[s] = mr, dmi[s] = mi;
    cr[s] -= bpr * pr - bpi * pi + bmr * mr - bmi * mi;
    ci[s] -= bpr * pi + bpi * pr + bmr * mi + bmi * mr;
  }
}

struct ModeConstants {
  double xdr, xdi, x0r, x0i;  // e^{λD}, e^{λt0}
  double a, wd, w;            // λ = −a + i·wd, weight
};

// e± = ∫e^{(λ ± iΩ)t} = −e^{λt0}e^{±iΩt0}(e^{λD}e^{±iΩD} − 1)·d∓. Returns whether some speed
// needs the careful form instead (|λ ± iΩ|·D small, where e^{sD} − 1 cancels).
TORSION_INLINE bool WindowFactors(const ModeConstants& k, double d2, const double* __restrict omega,
                                  const double* __restrict t0r, const double* __restrict t0i,
                                  const double* __restrict rdr, const double* __restrict rdi,
                                  const double* __restrict dpr, const double* __restrict dpi,
                                  const double* __restrict dmr, const double* __restrict dmi,
                                  double* __restrict epr, double* __restrict epi,
                                  double* __restrict emr, double* __restrict emi) {
  int careful = 0;
  for (int s = 0; s < B; ++s) {
    const double s0r = k.x0r * t0r[s] - k.x0i * t0i[s], s0i = k.x0r * t0i[s] + k.x0i * t0r[s];
    const double qr = k.xdr * rdr[s] - k.xdi * rdi[s] - 1.0;
    const double qi = k.xdr * rdi[s] + k.xdi * rdr[s];
    const double pr = s0r * qr - s0i * qi, pi = s0r * qi + s0i * qr;
    epr[s] = -(pr * dmr[s] - pi * dmi[s]), epi[s] = -(pr * dmi[s] + pi * dmr[s]);
    const double m0r = k.x0r * t0r[s] + k.x0i * t0i[s], m0i = -k.x0r * t0i[s] + k.x0i * t0r[s];
    const double wr = k.xdr * rdr[s] + k.xdi * rdi[s] - 1.0;
    const double wi = -k.xdr * rdi[s] + k.xdi * rdr[s];
    const double mr = m0r * wr - m0i * wi, mi = m0r * wi + m0i * wr;
    emr[s] = -(mr * dpr[s] - mi * dpi[s]), emi[s] = -(mr * dpi[s] + mi * dpr[s]);
    const double b1 = omega[s] - k.wd, b2 = -omega[s] - k.wd;
    careful |= (d2 * (k.a * k.a + b2 * b2) <= 0.25) | (d2 * (k.a * k.a + b1 * b1) <= 0.25);
  }
  return careful != 0;
}

// F = w·c·e (complex, split).
TORSION_INLINE void Weighted(double w, const double* __restrict cr, const double* __restrict ci,
                             const double* __restrict er, const double* __restrict ei,
                             double* __restrict fr, double* __restrict fi) {
  for (int s = 0; s < B; ++s) {
    const double wcr = w * cr[s], wci = w * ci[s];
    fr[s] = wcr * er[s] - wci * ei[s], fi[s] = wcr * ei[s] + wci * er[s];
  }
}

TORSION_INLINE void Product(const double* __restrict x, const double* __restrict y,
                            double* __restrict out) {
  for (int s = 0; s < B; ++s) out[s] = x[s] * y[s];
}

TORSION_INLINE void Axpy(double c, const double* __restrict x, double* __restrict acc) {
  for (int s = 0; s < B; ++s) acc[s] += c * x[s];
}

// acc += p·d (complex, split).
TORSION_INLINE void ComplexAxpy(double pr, double pi, const double* __restrict dr,
                                const double* __restrict di, double* __restrict accr,
                                double* __restrict acci) {
  for (int s = 0; s < B; ++s) {
    accr[s] += pr * dr[s] - pi * di[s];
    acci[s] += pr * di[s] + pi * dr[s];
  }
}

// acc += conj(p·d) (complex, split).
TORSION_INLINE void ConjugateAxpy(double pr, double pi, const double* __restrict dr,
                                  const double* __restrict di, double* __restrict accr,
                                  double* __restrict acci) {
  for (int s = 0; s < B; ++s) {
    accr[s] += pr * dr[s] - pi * di[s];
    acci[s] -= pr * di[s] + pi * dr[s];
  }
}

// in += Re(Y H); sq += Re(Y A⁺ + Ȳ A⁻) (∫ 2·homogeneous·harmonic).
TORSION_INLINE void HarmonicMoments(const double* __restrict yr, const double* __restrict yi,
                                    const double* __restrict hr, const double* __restrict hi,
                                    const double* __restrict apr, const double* __restrict api,
                                    const double* __restrict amr, const double* __restrict ami,
                                    double* __restrict in, double* __restrict sq) {
  for (int s = 0; s < B; ++s) {
    in[s] += yr[s] * hr[s] - yi[s] * hi[s];
    sq[s] += yr[s] * apr[s] - yi[s] * api[s] + yr[s] * amr[s] + yi[s] * ami[s];
  }
}

// sq += ½Re[Y_h Y_g Σ + Y_h Ȳ_g Δ] (harmonic × harmonic).
TORSION_INLINE void HarmonicPair(const double* __restrict ahr, const double* __restrict ahi,
                                 const double* __restrict agr, const double* __restrict agi,
                                 const double* __restrict sr, const double* __restrict si,
                                 const double* __restrict dr, const double* __restrict di,
                                 double* __restrict sq) {
  for (int s = 0; s < B; ++s) {
    const double pr = ahr[s] * agr[s] - ahi[s] * agi[s];
    const double pi = ahr[s] * agi[s] + ahi[s] * agr[s];
    const double qr = ahr[s] * agr[s] + ahi[s] * agi[s];
    const double qi = ahi[s] * agr[s] - ahr[s] * agi[s];
    sq[s] += 0.5 * (pr * sr[s] - pi * si[s] + qr * dr[s] - qi * di[s]);
  }
}

// One block of speeds [first, first + B).
TORSION_INLINE void ComputeBlock(const TransientModalForm& f, const TransientSpeedTable& t,
                                 int first, double* scratch, SignalStats* stats) {
  const int r = f.reps, nh = f.harmonics, no = f.outputs, m = 2 * r, np = t.padded;
  const int pairs = r * (m + 1);  // entries of the packed quadratic form
  // Scratch: d± and F± = w·c·e± per [h][i], κ per [2r], κ_aκ_b per pair, y per [h].
  const int hr = nh * r;
  double* dp_re = scratch;
  double* dp_im = dp_re + hr * B;
  double* dm_re = dp_im + hr * B;
  double* dm_im = dm_re + hr * B;
  double* fp_re = dm_im + hr * B;
  double* fp_im = fp_re + hr * B;
  double* fm_re = fp_im + hr * B;
  double* fm_im = fm_re + hr * B;
  double* kappa = fm_im + hr * B;
  double* k2 = kappa + m * B;
  double* y_re = k2 + pairs * B;
  double* y_im = y_re + nh * B;
  double* in = y_im + nh * B;
  double* sq = in + B;

  // c_i = β0_i/λ_i − ½ Σ_h (β⁺ d⁺ + β⁻ d⁻) (x(0) = 0).
  for (int i = 0; i < r; ++i)
    for (int s = 0; s < B; ++s) kappa[i * B + s] = f.c0_re[i], kappa[(r + i) * B + s] = f.c0_im[i];
  for (int h = 0; h < nh; ++h)
    for (int i = 0; i < r; ++i) {
      const int j = (h * r + i) * B, k = h * r + i;
      HarmonicFactors(&t.omega[h * np + first], -f.sigma[i], f.omega_d[i], f.half_bp_re[k],
                      f.half_bp_im[k], f.half_bm_re[k], f.half_bm_im[k], dp_re + j, dp_im + j,
                      dm_re + j, dm_im + j, kappa + i * B, kappa + (r + i) * B);
    }

  // F± = w·c·e±.
  const double d2 = f.duration * f.duration;
  for (int h = 0; h < nh; ++h) {
    const int q = h * np + first;
    const double* omega = &t.omega[q];
    for (int i = 0; i < r; ++i) {
      const int j = (h * r + i) * B;
      const ModeConstants k{f.exp_d_re[i], f.exp_d_im[i], f.exp_t0_re[i], f.exp_t0_im[i],
                            -f.sigma[i],   f.omega_d[i],  f.weight[i]};
      double ep_re[B], ep_im[B], em_re[B], em_im[B];
      if (WindowFactors(k, d2, omega, &t.rot_t0_re[q], &t.rot_t0_im[q], &t.rot_d_re[q],
                        &t.rot_d_im[q], dp_re + j, dp_im + j, dm_re + j, dm_im + j, ep_re, ep_im,
                        em_re, em_im)) {
        for (int s = 0; s < B; ++s) {
          const double b1 = omega[s] - k.wd, b2 = -omega[s] - k.wd;
          if (d2 * (k.a * k.a + b2 * b2) <= 0.25) {
            const Complex e =
                WindowIntegral(f.lambda[i] + Complex(0.0, omega[s]), f.start, f.duration);
            ep_re[s] = e.real(), ep_im[s] = e.imag();
          }
          if (d2 * (k.a * k.a + b1 * b1) <= 0.25) {
            const Complex e =
                WindowIntegral(f.lambda[i] - Complex(0.0, omega[s]), f.start, f.duration);
            em_re[s] = e.real(), em_im[s] = e.imag();
          }
        }
      }
      Weighted(k.w, kappa + i * B, kappa + (r + i) * B, ep_re, ep_im, fp_re + j, fp_im + j);
      Weighted(k.w, kappa + i * B, kappa + (r + i) * B, em_re, em_im, fm_re + j, fm_im + j);
    }
  }

  // κ_a κ_b, a ≤ b: the homogeneous part's square of every output is a form in these.
  for (int a = 0, p = 0; a < m; ++a)
    for (int b = a; b < m; ++b, ++p) Product(kappa + a * B, kappa + b * B, k2 + p * B);

  for (int o = 0; o < no; ++o) {
    for (int s = 0; s < B; ++s) in[s] = 0.0, sq[s] = 0.0;
    for (int a = 0; a < m; ++a) Axpy(f.mean_form[o * m + a], kappa + a * B, in);
    for (int p = 0; p < pairs; ++p) Axpy(f.square_form[o * pairs + p], k2 + p * B, sq);
    for (int h = 0; h < nh; ++h) {
      double* yr = y_re + h * B;
      double* yi = y_im + h * B;
      double ap_re[B] = {}, ap_im[B] = {}, am_re[B] = {}, am_im[B] = {};
      for (int s = 0; s < B; ++s) yr[s] = 0.0, yi[s] = 0.0;
      for (int i = 0; i < r; ++i) {
        // Y = Σ P⁺d⁺ + conj(P⁻d⁻), A± = Σ γ F±.
        const int j = (h * r + i) * B, k = (o * nh + h) * r + i;
        ComplexAxpy(f.pp_re[k], f.pp_im[k], dp_re + j, dp_im + j, yr, yi);
        ConjugateAxpy(f.pm_re[k], f.pm_im[k], dm_re + j, dm_im + j, yr, yi);
        const double gr = f.gamma_re[o * r + i], gi = f.gamma_im[o * r + i];
        ComplexAxpy(gr, gi, fp_re + j, fp_im + j, ap_re, ap_im);
        ComplexAxpy(gr, gi, fm_re + j, fm_im + j, am_re, am_im);
      }
      const int q = h * np + first;
      HarmonicMoments(yr, yi, &t.harmonic_re[q], &t.harmonic_im[q], ap_re, ap_im, am_re, am_im, in,
                      sq);
    }
    for (int h = 0; h < nh; ++h)
      for (int g = 0; g < nh; ++g) {
        const std::size_t j = (static_cast<std::size_t>(h) * nh + g) * np + first;
        HarmonicPair(y_re + h * B, y_im + h * B, y_re + g * B, y_im + g * B, &t.sum_re[j],
                     &t.sum_im[j], &t.difference_re[j], &t.difference_im[j], sq);
      }
    const double inv_d = 1.0 / f.duration;
    const int count = std::min(B, t.speeds - first);
    for (int s = 0; s < count; ++s)
      stats[static_cast<std::size_t>(first + s) * no + o] =
          StatsFromMoments(f.static_output[o], in[s] * inv_d, sq[s] * inv_d);
  }
}

}  // namespace

TORSION_VECTOR_VARIANTS void ComputeTransientGrid(const TransientModalForm& form,
                                                  const TransientSpeedTable& table,
                                                  std::vector<double>& scratch,
                                                  SignalStats* stats) {
  const int r = form.reps, nh = form.harmonics;
  const std::size_t need =
      static_cast<std::size_t>(B) * (8 * nh * r + 2 * r + r * (2 * r + 1) + 2 * nh + 2);
  if (scratch.size() < need) scratch.resize(need);
  for (int first = 0; first < table.padded; first += B)
    ComputeBlock(form, table, first, scratch.data(), stats);
}

}  // namespace torsion
