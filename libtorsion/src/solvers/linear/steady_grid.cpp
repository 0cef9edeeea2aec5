#include "solvers/linear/steady_grid.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/vector_variants.hpp"

namespace torsion {
namespace {

constexpr int B = 16;  // speeds per block

// The row-major n×n matrices and the network's vectors as plain doubles.
struct Plain {
  int n = 0, outputs = 0;
  std::vector<double> m, c, k;             // [i·n + j]
  std::vector<double> angle, speed;        // [o·n + j]
  std::vector<double> force_re, force_im;  // [h·n + i]
  std::vector<double> orders;              // [h]
};

Plain PlainOf(const Network& net) {
  Plain p;
  p.n = net.dofs(), p.outputs = static_cast<int>(net.outputs.size());
  const int n = p.n;
  auto row_major = [n](const Eigen::MatrixXd& x) {
    std::vector<double> to(n * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) to[i * n + j] = x(i, j);
    return to;
  };
  p.m = row_major(net.M), p.c = row_major(net.C), p.k = row_major(net.K);
  for (const auto& o : net.outputs)
    for (int j = 0; j < n; ++j) p.angle.push_back(o.angle(j)), p.speed.push_back(o.speed(j));
  for (const auto& h : net.harmonics) {
    p.orders.push_back(h.order);
    for (int i = 0; i < n; ++i) p.force_re.push_back(h.torque(i).real());
    for (int i = 0; i < n; ++i) p.force_im.push_back(h.torque(i).imag());
  }
  return p;
}

// z −= f·x (complex, split), over the block.
TORSION_INLINE void Eliminate(const double* __restrict fr, const double* __restrict fi,
                              const double* __restrict xr, const double* __restrict xi,
                              double* __restrict zr, double* __restrict zi) {
  for (int s = 0; s < B; ++s) {
    zr[s] -= fr[s] * xr[s] - fi[s] * xi[s];
    zi[s] -= fr[s] * xi[s] + fi[s] * xr[s];
  }
}

// Where row `r` is the pivot of a speed, swap its entry with row k's.
TORSION_INLINE void SwapWhere(const double* __restrict pivot, double r, double* __restrict a,
                              double* __restrict b) {
  for (int s = 0; s < B; ++s) {
    const bool swap = pivot[s] == r;
    const double x = a[s], y = b[s];
    a[s] = swap ? y : x, b[s] = swap ? x : y;
  }
}

// One block of speeds (ω per speed in `omega`): the std of every output into sq[o·B + s] (first
// the sum of |Y|² over the harmonics, then its square root).
TORSION_INLINE void SolveBlock(const Plain& p, const double* __restrict omega, double* scratch,
                               double* __restrict sq) {
  const int n = p.n, no = p.outputs, nh = static_cast<int>(p.orders.size());
  double* zr = scratch;  // [i·n + j][s]
  double* zi = zr + n * n * B;
  double* br = zi + n * n * B;  // [i][s], then X
  double* bi = br + n * B;
  for (int s = 0; s < no * B; ++s) sq[s] = 0.0;
  for (int h = 0; h < nh; ++h) {
    double w[B], w2[B];
    for (int s = 0; s < B; ++s) w[s] = p.orders[h] * omega[s], w2[s] = w[s] * w[s];
    for (int ij = 0; ij < n * n; ++ij) {
      const double k = p.k[ij], m = p.m[ij], c = p.c[ij];
      double* __restrict r = zr + ij * B;
      double* __restrict i = zi + ij * B;
      for (int s = 0; s < B; ++s) r[s] = k - w2[s] * m, i[s] = w[s] * c;
    }
    for (int i = 0; i < n; ++i)
      for (int s = 0; s < B; ++s)
        br[i * B + s] = p.force_re[h * n + i], bi[i * B + s] = p.force_im[h * n + i];

    for (int k = 0; k < n; ++k) {
      // The pivot of column k per speed: the row with the largest |z_rk|.
      double pivot[B], best[B];
      for (int s = 0; s < B; ++s) {
        const double a = zr[(k * n + k) * B + s], b = zi[(k * n + k) * B + s];
        best[s] = a * a + b * b, pivot[s] = k;
      }
      for (int r = k + 1; r < n; ++r)
        for (int s = 0; s < B; ++s) {
          const double a = zr[(r * n + k) * B + s], b = zi[(r * n + k) * B + s];
          const double size = a * a + b * b;
          const bool larger = size > best[s];
          best[s] = larger ? size : best[s], pivot[s] = larger ? r : pivot[s];
        }
      for (int r = k + 1; r < n; ++r) {
        for (int j = k; j < n; ++j) {
          SwapWhere(pivot, r, zr + (k * n + j) * B, zr + (r * n + j) * B);
          SwapWhere(pivot, r, zi + (k * n + j) * B, zi + (r * n + j) * B);
        }
        SwapWhere(pivot, r, br + k * B, br + r * B);
        SwapWhere(pivot, r, bi + k * B, bi + r * B);
      }
      double inv_re[B], inv_im[B];  // 1/z_kk
      for (int s = 0; s < B; ++s) {
        const double a = zr[(k * n + k) * B + s], b = zi[(k * n + k) * B + s];
        const double q = 1.0 / (a * a + b * b);
        inv_re[s] = a * q, inv_im[s] = -b * q;
      }
      for (int r = k + 1; r < n; ++r) {
        double fr[B], fi[B];  // z_rk / z_kk
        for (int s = 0; s < B; ++s) {
          const double a = zr[(r * n + k) * B + s], b = zi[(r * n + k) * B + s];
          fr[s] = a * inv_re[s] - b * inv_im[s], fi[s] = a * inv_im[s] + b * inv_re[s];
        }
        for (int j = k + 1; j < n; ++j)
          Eliminate(fr, fi, zr + (k * n + j) * B, zi + (k * n + j) * B, zr + (r * n + j) * B,
                    zi + (r * n + j) * B);
        Eliminate(fr, fi, br + k * B, bi + k * B, br + r * B, bi + r * B);
      }
    }
    // Back substitution: X overwrites the right-hand side.
    for (int i = n - 1; i >= 0; --i) {
      for (int j = i + 1; j < n; ++j)
        Eliminate(zr + (i * n + j) * B, zi + (i * n + j) * B, br + j * B, bi + j * B, br + i * B,
                  bi + i * B);
      for (int s = 0; s < B; ++s) {
        const double a = zr[(i * n + i) * B + s], b = zi[(i * n + i) * B + s];
        const double q = 1.0 / (a * a + b * b);
        const double xr = br[i * B + s], xi = bi[i * B + s];
        br[i * B + s] = (xr * a + xi * b) * q, bi[i * B + s] = (xi * a - xr * b) * q;
      }
    }
    // Y_o = Σ_j (angle_oj + iΩ·speed_oj) X_j.
    for (int o = 0; o < no; ++o) {
      double yr[B] = {}, yi[B] = {};
      for (int j = 0; j < n; ++j) {
        const double a = p.angle[o * n + j], v = p.speed[o * n + j];
        for (int s = 0; s < B; ++s) {
          const double xr = br[j * B + s], xi = bi[j * B + s];
          yr[s] += a * xr - w[s] * v * xi, yi[s] += a * xi + w[s] * v * xr;
        }
      }
      for (int s = 0; s < B; ++s) sq[o * B + s] += yr[s] * yr[s] + yi[s] * yi[s];
    }
  }
  // std = √(Σ|Y|²/2), vectorized here (the stats are stored speed by speed, strided).
  for (int s = 0; s < no * B; ++s) sq[s] = std::sqrt(0.5 * sq[s]);
}

}  // namespace

TORSION_VECTOR_VARIANTS void ComputeSteadyGrid(const Network& net,
                                               const Eigen::VectorXd& static_outputs,
                                               const std::vector<double>& speeds_rpm,
                                               std::vector<double>& scratch, SignalStats* stats) {
  const Plain p = PlainOf(net);
  const int n = p.n, no = p.outputs, count = static_cast<int>(speeds_rpm.size());
  scratch.resize(static_cast<std::size_t>(B) * (2 * n * n + 2 * n + no));
  double* sq = scratch.data() + static_cast<std::size_t>(B) * (2 * n * n + 2 * n);
  for (int first = 0; first < count; first += B) {
    double omega[B];  // past the end: the last speed again, its results dropped
    for (int s = 0; s < B; ++s) omega[s] = AngularSpeed(speeds_rpm[std::min(first + s, count - 1)]);
    SolveBlock(p, omega, scratch.data(), sq);
    for (int s = 0; s < std::min(B, count - first); ++s)
      for (int o = 0; o < no; ++o)
        stats[static_cast<std::size_t>(first + s) * no + o] = {static_outputs(o), sq[o * B + s]};
  }
}

}  // namespace torsion
