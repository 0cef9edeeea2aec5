#include "sobol/sobol.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/random/sobol.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace torsion {
namespace {

struct Estimates {
  std::vector<double> total, first;  // per parameter
};

// Jansen total and Saltelli first-order indices of one objective over the given rows.
Estimates Estimate(const std::vector<double>& fa, const std::vector<double>& fb,
                   const std::vector<std::vector<double>>& fab, const std::vector<int>& rows) {
  const int k = static_cast<int>(fab.size());
  const double n = static_cast<double>(rows.size());
  double mean = 0;
  for (int r : rows) mean += fa[r] + fb[r];
  mean /= 2 * n;
  double variance = 0;
  for (int r : rows) variance += (fa[r] - mean) * (fa[r] - mean) + (fb[r] - mean) * (fb[r] - mean);
  variance /= 2 * n - 1;
  Estimates e;
  for (int i = 0; i < k; ++i) {
    double total = 0, first = 0;
    for (int r : rows) {
      const double d = fa[r] - fab[i][r];
      total += d * d;
      first += fb[r] * (fab[i][r] - fa[r]);
    }
    e.total.push_back(variance > 0 ? total / (2 * n * variance) : std::nan(""));
    e.first.push_back(variance > 0 ? first / (n * variance) : std::nan(""));
  }
  return e;
}

double Percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const double position = p * (values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - below) * (values[above] - values[below]);
}

}  // namespace

SensitivityResult SobolIndices::Analyze(const Problem& problem,
                                        const SensitivityOptions& options) const {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const auto start = std::chrono::steady_clock::now();
  const int k = problem.dimension(), m = problem.objective_count(), n = options.samples;
  const std::vector<double> lo = problem.lower(), hi = problem.upper(), nominal = problem.nominal();
  const bool normal = options.distribution == SensitivityOptions::Distribution::kNormal;

  // A and B from one 2k-dimensional Sobol sequence (the first point, all zeros, skipped).
  boost::random::sobol sequence(2 * k);
  sequence.discard(2 * k);
  const double scale = 1.0 / (static_cast<double>(sequence.max()) + 1.0);
  const boost::math::normal standard;
  auto transform = [&](int i, double u) {
    u = std::clamp(u, 1e-12, 1.0 - 1e-12);
    if (normal)
      return nominal[i] + options.cov * std::abs(nominal[i]) * boost::math::quantile(standard, u);
    return lo[i] + u * (hi[i] - lo[i]);
  };
  std::vector<double> a(static_cast<std::size_t>(n) * k), b(static_cast<std::size_t>(n) * k);
  for (int r = 0; r < n; ++r) {
    for (int i = 0; i < k; ++i) a[r * k + i] = transform(i, sequence() * scale);
    for (int i = 0; i < k; ++i) b[r * k + i] = transform(i, sequence() * scale);
  }
  // Rows: A (n), B (n), then A_B^i for each i (n each).
  std::vector<double> designs = a;
  designs.insert(designs.end(), b.begin(), b.end());
  for (int i = 0; i < k; ++i)
    for (int r = 0; r < n; ++r) {
      std::vector<double> x(a.begin() + r * k, a.begin() + (r + 1) * k);
      x[i] = b[r * k + i];
      designs.insert(designs.end(), x.begin(), x.end());
    }
  std::vector<double> f;
  const auto ok = EvaluateBatch(problem, designs, f, options.threads, options.ranks);

  SensitivityResult result = SensitivityResult::Start(problem, ok);
  // A row of the scheme with any failed evaluation is left out of the estimates.
  std::vector<int> rows;
  for (int r = 0; r < n; ++r) {
    bool good = ok[r] && ok[n + r];
    for (int i = 0; i < k; ++i) good = good && ok[(2 + i) * n + r];
    if (good) rows.push_back(r);
  }
  if (static_cast<int>(rows.size()) < n)
    result.warnings.push_back(std::to_string(n - rows.size()) + " of " + std::to_string(n) +
                              " sample rows had a failed evaluation and were left out");
  result.total_low = result.total_high = result.first_low = result.first_high = result.total;
  if (rows.size() < 2) return result;
  std::mt19937_64 rng(options.seed);
  for (int o = 0; o < m; ++o) {
    std::vector<double> fa(n), fb(n);
    std::vector<std::vector<double>> fab(k, std::vector<double>(n));
    for (int r = 0; r < n; ++r) {
      fa[r] = f[r * m + o];
      fb[r] = f[(n + r) * m + o];
      for (int i = 0; i < k; ++i) fab[i][r] = f[((2 + i) * n + r) * m + o];
    }
    const Estimates e = Estimate(fa, fb, fab, rows);
    result.total[o] = e.total;
    result.first[o] = e.first;
    if (options.bootstrap == 0) continue;
    std::vector<std::vector<double>> totals(k), firsts(k);
    std::vector<int> resample(rows.size());
    for (int b_i = 0; b_i < options.bootstrap; ++b_i) {
      for (auto& r : resample) r = rows[rng() % rows.size()];
      const Estimates s = Estimate(fa, fb, fab, resample);
      for (int i = 0; i < k; ++i) totals[i].push_back(s.total[i]), firsts[i].push_back(s.first[i]);
    }
    for (int i = 0; i < k; ++i) {
      result.total_low[o][i] = Percentile(totals[i], 0.025);
      result.total_high[o][i] = Percentile(totals[i], 0.975);
      result.first_low[o][i] = Percentile(firsts[i], 0.025);
      result.first_high[o][i] = Percentile(firsts[i], 0.975);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void RegisterSobol(PluginRegistry& registry) {
  registry.AddSensitivity("sobol", [] { return std::make_unique<SobolIndices>(); });
}

}  // namespace torsion
