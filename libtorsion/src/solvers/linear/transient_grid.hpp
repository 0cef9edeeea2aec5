// The hot loop of the exact transient solver: the window statistics of every output at every
// speed of a grid, from the modal form of one design (transient.cpp builds it once per design).
//
// Speeds are taken in blocks of kSpeedBlock; within a block every quantity is a short array
// over the speeds, so each loop is one vector instruction stream with a fixed trip count and
// the block's working set stays in the L1 cache. What every output shares (the harmonic factors
// d±, the homogeneous coefficients c, the products of c) is computed once per speed; an output
// then needs only dot products with coefficients fixed per design. The kernel is compiled for
// AVX-512, AVX2 + FMA and the x86-64 baseline and picks one at run time (GCC target_clones).
// Floating-point contraction is off (-std=c++17), so every variant gives the same bits.
#pragma once

#include <complex>
#include <vector>

#include "torsion/network.hpp"

namespace torsion {

constexpr int kSpeedBlock = 16;

// Everything of one design the grid needs, as plain doubles (r representatives of the
// eigenvalues, h harmonics, o outputs; conjugate pairs once, with weight 2).
struct TransientModalForm {
  int reps = 0, harmonics = 0, outputs = 0;
  double start = 0.0, duration = 0.0;
  std::vector<std::complex<double>> lambda;    // [i], for the careful window integral
  std::vector<double> sigma, omega_d, weight;  // [i]: λ = σ + iω_d
  std::vector<double> exp_d_re, exp_d_im, exp_t0_re, exp_t0_im;  // [i]: e^{λD}, e^{λ t0}
  std::vector<double> c0_re, c0_im;                              // [i]: (w_i·b0)/λ_i
  std::vector<double> half_bp_re, half_bp_im, half_bm_re,
      half_bm_im;  // [h][i]: ½ w_i·b_h, ½ w_i·b̄_h
  // Per output: the window integral of the homogeneous part as a linear form in
  // κ = [Re c; Im c] ([o][2r]) and its square as a quadratic form in κ, packed upper triangle
  // with doubled off-diagonal terms ([o][r(2r+1)]).
  std::vector<double> mean_form, square_form;
  std::vector<double> pp_re, pp_im, pm_re, pm_im;  // [o][h][i]: γ_oi·β±_hi (P⁻ = 0 for real λ)
  std::vector<double> gamma_re, gamma_im;          // [o][i]: c_o·v_i
  std::vector<double> static_output;               // [o]
};

// What depends on the speed grid and the window only, per harmonic, padded to whole blocks
// (the padding repeats the last speed; its results are dropped).
struct TransientSpeedTable {
  int speeds = 0, padded = 0, harmonics = 0;
  std::vector<double> orders;  // the harmonic orders the table was made for
  // [h][s]: Ω, e^{iΩt0}, e^{iΩD}, ∫e^{iΩt};  [h·H + g][s]: ∫e^{i(Ω_h+Ω_g)t}, ∫e^{i(Ω_h−Ω_g)t}.
  std::vector<double> omega, rot_t0_re, rot_t0_im, rot_d_re, rot_d_im, harmonic_re, harmonic_im;
  std::vector<double> sum_re, sum_im, difference_re, difference_im;

  void Build(const std::vector<double>& speeds_rpm, const std::vector<double>& harmonic_orders,
             double start, double duration);
};

// stats[s·outputs + o] for every speed s of the table. `scratch` is resized as needed.
void ComputeTransientGrid(const TransientModalForm& form, const TransientSpeedTable& table,
                          std::vector<double>& scratch, SignalStats* stats);

}  // namespace torsion
