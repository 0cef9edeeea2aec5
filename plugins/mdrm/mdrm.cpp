#include "mdrm/mdrm.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "torsion/quadrature.hpp"

namespace torsion {

SensitivityResult Mdrm::Analyze(const Problem& problem, const SensitivityOptions& options) const {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const auto start = std::chrono::steady_clock::now();
  const int k = problem.dimension(), m = problem.objective_count();
  const std::vector<double> lo = problem.lower(), hi = problem.upper(), nominal = problem.nominal();
  const bool normal = options.distribution == SensitivityOptions::Distribution::kNormal;

  // Quadrature points of each parameter, and the cut point (the means unless given).
  std::vector<QuadratureRule> rules(k);
  std::vector<double> cut(k);
  const QuadratureRule hermite = GaussHermite(options.points);
  for (int i = 0; i < k; ++i) {
    if (normal) {
      const double sd = options.cov * std::abs(nominal[i]);
      for (double z : hermite.nodes) rules[i].nodes.push_back(nominal[i] + sd * z);
      rules[i].weights = hermite.weights;
      cut[i] = nominal[i];
    } else {
      rules[i] = GaussLegendre(options.points, lo[i], hi[i], options.intervals);
      cut[i] = 0.5 * (lo[i] + hi[i]);
    }
  }
  if (!options.cut_point.empty()) {
    if (static_cast<int>(options.cut_point.size()) != k)
      throw std::invalid_argument("SensitivityOptions::cut_point needs one value per parameter");
    cut = options.cut_point;
  }

  // Designs: the cut point, then every quadrature point of every parameter on its cut.
  std::vector<double> designs(cut);
  for (int i = 0; i < k; ++i)
    for (double node : rules[i].nodes) {
      std::vector<double> x = cut;
      x[i] = node;
      designs.insert(designs.end(), x.begin(), x.end());
    }
  std::vector<double> f;
  const auto ok = EvaluateBatch(problem, designs, f, options.threads, options.ranks);

  SensitivityResult result = SensitivityResult::Start(problem, ok);
  if (result.failed_evaluations > 0)
    result.warnings.push_back(std::to_string(result.failed_evaluations) +
                              " of the designs could not be evaluated; indices are not computed");
  for (int o = 0; o < m && result.failed_evaluations == 0; ++o) {
    const double at_cut = f[o];
    std::vector<double> ratio(k);  // α²/β
    bool degenerate = !(std::abs(at_cut) > 1e-300) || !std::isfinite(at_cut);
    if (degenerate)
      result.warnings.push_back(
          result.objectives[o] + ": F(cut point) = " + std::to_string(at_cut) +
          ", the M-DRM product is degenerate there; choose another cut point");
    double product_ratio = 1.0, product_inverse = 1.0;
    for (int i = 0; i < k && !degenerate; ++i) {
      double alpha = 0, beta = 0, scale = 0;
      for (std::size_t l = 0; l < rules[i].nodes.size(); ++l) {
        const double v = f[(1 + i * rules[i].nodes.size() + l) * m + o];
        alpha += rules[i].weights[l] * v;
        beta += rules[i].weights[l] * v * v;
        scale = std::max(scale, std::abs(v));
      }
      if (!(std::abs(alpha) > 1e-12 * scale) || !(beta > 0)) {
        degenerate = true;
        result.warnings.push_back(result.objectives[o] + ": the mean along " +
                                  result.parameters[i] + " is ≈ 0 (α = " + std::to_string(alpha) +
                                  "), the M-DRM ratios are undefined; choose another cut point");
        break;
      }
      ratio[i] = alpha * alpha / beta;
      product_ratio *= ratio[i];
      product_inverse *= 1.0 / ratio[i];
    }
    if (degenerate) continue;
    if (!(1.0 - product_ratio > 1e-14)) {
      result.warnings.push_back(result.objectives[o] + ": no variance along any parameter");
      continue;
    }
    // A parameter the objective does not depend on has α²/β = 1 up to rounding; its index is
    // then ±1e-17 — shown as the zero it is.
    auto clean = [](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; };
    for (int i = 0; i < k; ++i) {
      result.total[o][i] = clean((1.0 - ratio[i]) / (1.0 - product_ratio));
      result.first[o][i] = clean((1.0 / ratio[i] - 1.0) / (product_inverse - 1.0));
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void RegisterMdrm(PluginRegistry& registry) {
  registry.AddSensitivity("mdrm", [] { return std::make_unique<Mdrm>(); });
}

}  // namespace torsion
